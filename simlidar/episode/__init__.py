"""What a closed-loop episode is made of and judged by, as records and pure functions: the scripted
events a scenario plays, the trace of an episode, the criteria and their verdicts, time to collision.

trace = EpisodeTrace(time=..., ego_xy=..., ...)          # per-step arrays of one episode
results = evaluate_criteria(scenario.criteria, trace)    # {"no_collision": CriterionResult, ...}
ttc = time_to_collision(ego_bev, ego_v, actor_bevs, actor_vs)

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
    check_min_ttc,
    check_no_collision,
    check_route_completion,
    check_stay_on_road,
    evaluate_criteria,
)
from .events import (
    EVENT_KINDS,
    CutIn,
    EventParams,
    PedestrianCrossing,
    RedLightRunner,
    ScriptedEvent,
    ScriptedEventKind,
    Side,
    StoppedVehicle,
    Trigger,
)
from .trace import EpisodeTrace
from .ttc import time_to_collision, times_to_collision

__all__ = [
    "CRITERIA_KEYS",
    "EVENT_KINDS",
    "Criteria",
    "CriterionResult",
    "CutIn",
    "EpisodeTrace",
    "EventParams",
    "PedestrianCrossing",
    "RedLightRunner",
    "RouteCompletion",
    "ScriptedEvent",
    "ScriptedEventKind",
    "Side",
    "StoppedVehicle",
    "Trigger",
    "check_max_jerk",
    "check_max_lateral_accel",
    "check_min_ttc",
    "check_no_collision",
    "check_route_completion",
    "check_stay_on_road",
    "evaluate_criteria",
    "time_to_collision",
    "times_to_collision",
]
