"""What a closed-loop episode is made of and judged by, as records and pure functions: the scripted
events a scenario plays (and the draws of their swept parameters), the trace of an episode, the
criteria and their verdicts, the infractions and the driving score, time to collision.

trace = EpisodeTrace(time=..., ego_xy=..., ...)          # per-step arrays of one episode
results = evaluate_criteria(scenario.criteria, trace)    # {"no_collision": CriterionResult, ...}
ttc = time_to_collision(ego_bev, ego_v, actor_bevs, actor_vs)
score = score_episode(trace, route_m=120.0)               # CARLA's driving score: R x P
drawn = draw_events(scenario.events, seed=3, point=0)     # swept parameters -> plain numbers

Only numpy, and nothing of simlidar above :mod:`simlidar.geometry`: the scenario records, the
environments and the runner (:mod:`simlidar.closedloop`) all build on it.
"""

from .criteria import (
    CRITERIA_KEYS,
    Criteria,
    CriterionResult,
    RouteCompletion,
    check_max_jerk,
    check_max_lateral_accel,
    check_max_off_route,
    check_min_ttc,
    check_no_collision,
    check_no_red_light,
    check_route_completion,
    check_stay_on_road,
    evaluate_criteria,
)
from .distributions import Choice, Grid, Normal, Sweep, SweptParam, Uniform, ValidRange
from .draws import DrawnEvents, draw_events, grid_shape, grid_size, param_stream, swept_keys
from .events import (
    EVENT_KINDS,
    BrakingLead,
    CutIn,
    EventParams,
    OncomingVehicle,
    PedestrianCrossing,
    RedLightRunner,
    ScriptedEvent,
    ScriptedEventKind,
    Side,
    StoppedVehicle,
    Trigger,
)
from .infractions import collision_counts, off_route_fraction, red_lights_run, stop_line_crossings, stop_signs_run
from .score import (
    OFF_ROUTE_TOLERANCE_M,
    PENALTIES,
    DrivingScore,
    Infractions,
    driving_score,
    infractions_of,
    route_completion,
    score_episode,
    time_completion,
)
from .trace import COLLISION_KINDS, EpisodeTrace
from .ttc import time_to_collision, times_to_collision

__all__ = [
    "COLLISION_KINDS",
    "CRITERIA_KEYS",
    "EVENT_KINDS",
    "OFF_ROUTE_TOLERANCE_M",
    "PENALTIES",
    "BrakingLead",
    "Choice",
    "Criteria",
    "CriterionResult",
    "CutIn",
    "DrawnEvents",
    "DrivingScore",
    "EpisodeTrace",
    "EventParams",
    "Grid",
    "Infractions",
    "Normal",
    "OncomingVehicle",
    "PedestrianCrossing",
    "RedLightRunner",
    "RouteCompletion",
    "ScriptedEvent",
    "ScriptedEventKind",
    "Side",
    "StoppedVehicle",
    "Sweep",
    "SweptParam",
    "Trigger",
    "Uniform",
    "ValidRange",
    "check_max_jerk",
    "check_max_lateral_accel",
    "check_max_off_route",
    "check_min_ttc",
    "check_no_collision",
    "check_no_red_light",
    "check_route_completion",
    "check_stay_on_road",
    "collision_counts",
    "draw_events",
    "driving_score",
    "evaluate_criteria",
    "grid_shape",
    "grid_size",
    "infractions_of",
    "off_route_fraction",
    "param_stream",
    "red_lights_run",
    "route_completion",
    "score_episode",
    "stop_line_crossings",
    "stop_signs_run",
    "swept_keys",
    "time_completion",
    "time_to_collision",
    "times_to_collision",
]
