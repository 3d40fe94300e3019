"""``DriveEnv``: the SUMO + LiDAR world as a Gymnasium environment, the ego driven by the agent."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, ClassVar, Literal

import gymnasium as gym
import libsumo
import numpy as np
from gymnasium import spaces

from ..classes import Semantic
from ..episode.draws import draw_events
from ..geometry import bev_box_corners, bev_boxes, bev_boxes_overlap, center_to_sumo, pose_from_xyz_yaw, wrap_angle
from ..scan import sensor_for
from ..scenario import FRAME_PERIOD, Scenario
from ..scenario import load as load_scenario
from ..traffic.signals import link_states
from ..world.areas import AreaBit
from .ego_control import BicycleLimits, BicycleState, KinematicBicycle, MetaAction
from .render import render_bev
from .safety import min_time_to_collision
from .scripted import EventPlayer
from .sumo_actors import SumoActors
from .world import ClosedLoopWorld, Snapshot

__all__ = ["DriveEnv", "EgoReadout", "Reward"]

# Observation bounds: generous physical ranges; values are clipped into them.
_MAX_SPEED = 70.0  # m/s
_MAX_YAW_RATE = 10.0  # rad/s
_MAX_ACCEL = 30.0  # m/s²
_MAX_PROGRESS = 1e5  # m
_OBJECT_COLUMNS = ("valid", "class", "x", "y", "yaw", "length", "width", "vx", "vy")
_MAX_SIZE = 30.0  # m
_WHEEL_INSET_M = 0.15  # tyre centre inside the body's side
_MAX_INSTANCE = 2**24  # float32 holds every integer up to this exactly
# A pose's rotation entries lie in [-1, 1], its translation within SUMO's coordinate range, the last row is fixed.
_POSE_BOUND = np.array([[1, 1, 1, 1e7], [1, 1, 1, 1e7], [1, 1, 1, 1e7], [0, 0, 0, 1]], np.float64)


@dataclass(frozen=True)
class Reward:
    """Weights of the reward (see :class:`DriveEnv`)."""

    progress: float = 1.0  # per metre along the route
    jerk: float = 0.02  # per m/s³ of |jerk|, times dt
    lateral: float = 0.05  # per m/s² of |lateral accel|, times dt
    collision: float = -100.0
    off_road: float = -50.0
    goal: float = 50.0


@dataclass(frozen=True)
class EgoReadout:
    """What the ego did over the last step (world frame; SI units)."""

    x: float
    y: float
    yaw: float
    speed: float
    accel: float
    yaw_rate: float
    jerk: float
    progress_m: float


_LIMITS, _REWARD = BicycleLimits(), Reward()


class DriveEnv(gym.Env):
    """Drive the ego through a scenario's SUMO traffic, seen by its spinning LiDAR.

    **Actions.** ``action="continuous"`` (default): ``Box([a_min, -δ_max], [a_max, δ_max])``, the
    commanded acceleration (m/s²) and front-wheel angle (rad) of a kinematic bicycle
    (:class:`~simlidar.envs.ego_control.KinematicBicycle`, limits from ``limits``: the wheel turns at
    a bounded rate, the speed stays in [0, max]). Actions outside the box are **clipped** to it;
    NaN or inf is **rejected** with ``ValueError``. The ego leaves SUMO's control: every step it is
    placed where the model put it with ``vehicle.moveToXY(..., keepRoute=2)`` (SUMO maps it onto the
    nearest lane when there is one, else places it freely, so it can leave the road) and SUMO's
    other road users react to it as to any vehicle. ``action="meta"``: ``Discrete(5)``
    (:class:`~simlidar.envs.ego_control.MetaAction`: keep lane, change left, change right, faster,
    slower by 2 m/s); SUMO's own driver models execute them (``changeLane``, ``setSpeed``), so SUMO's
    safety rules still apply to the ego.

    **Observation** (a ``Dict``; shapes and bounds exact, float32 unless said):

    - ``lidar`` (C, H, W): the sweep that ended at this step, channels range (m, 0 where no
      return), intensity [0, 1], valid {0, 1}, then with ``oracle_points`` class (Semantic id) and
      instance (track id). H x W is the sensor's (hdl32e: 32 x 2048 on the default scenario).
      Absent with ``lidar=False``: nothing is swept (a policy that reads ground truth alone, like
      the oracle planner, steps about twice as fast); everything else is the same, value for value.
    - ``points`` (H, W, 3), only with ``points=True``: each return in the sensor frame at the sweep's end.
    - ``ego`` (4,): speed (m/s), yaw rate (rad/s), longitudinal acceleration (m/s²), route progress (m).
    - ``pose`` (4, 4) float64: sensor -> world at the sweep's end (localisation).
    - ``map`` (5, n, n) {0, 1}: drivable area, lane centre lines, lane boundaries, crossings,
      sidewalks, ``map_size_m`` square around the ego at ``map_resolution_m``, docs/conventions.md's
      BEV grid in the ego's levelled frame (row 0 forward, column 0 left).
    - ``objects`` (K, 9), only with ``oracle_objects``: the K nearest actors within the ROI, columns
      valid, class (Semantic), x, y (m, ego frame), yaw (rad, ego frame), length, width (m), vx, vy
      (m/s, ego frame); unused rows zero.

    **Reward** per step (weights :class:`Reward`): ``progress · Δs - dt · (jerk · |j| + lateral · |a_lat|)``,
    plus ``collision`` on a collision, ``off_road`` on leaving the road, ``goal`` at the route's end.
    Δs is the metres gained along the route's centre line, j the jerk of the longitudinal
    acceleration, a_lat = v · yaw rate.

    **Termination.** ``terminated`` when the ego box overlaps an actor's box (``info["collision"]``),
    when a wheel (axles ``wheelbase`` apart, tyres just inside the body) mounts a kerb or leaves the road
    for a sidewalk, verge or building plot
    (``info["off_road"]``: the static world's kerbs and buildings lie only there), when SUMO removes
    the ego, or when the route's end is within 5 m (``info["goal"]``). ``truncated`` at the scenario's
    ``duration`` (or ``time_limit_s``). ``warmup_s`` replaces the scenario's warm-up (SUMO's traffic
    builds up that long before the first step): a shorter one resets faster, in thinner traffic.

    **Info** (every step): ``time`` (s into the episode), ``ego`` (:class:`EgoReadout`), ``collision``,
    ``off_road``, ``goal``, ``on_road`` (the footprint centre is on the road), ``ttc_s`` (constant-velocity
    time to collision with the traffic, inf beyond 5 s), ``next_signal`` ((distance m, SUMO signal
    state character) of the next traffic light on the ego's route, or None), ``route_length_m``;
    for the driving score: ``collision_with`` (what the box overlaps: "pedestrian", "vehicle" for
    vehicles and bicycles, or ""), ``off_route_m`` (how far the footprint reaches outside the lanes
    of the route, :class:`~simlidar.envs.route_lanes.RouteLanes`), ``link_states`` (SUMO's state
    character of the route's link across each junction, one per ``world.stop_line_m``,
    :mod:`simlidar.traffic.signals`).

    **Seeding.** ``reset(seed=s)`` draws the episode seed from ``self.np_random``: SUMO's traffic, the
    ego's random route and every sensor effect follow it, so the same seed and actions give the same
    episode, observation for observation. ``reset(options={"episode_seed": s})`` gives the episode seed
    itself. Every sweep is made as a dataset's frame is (:class:`simlidar.scan.Scanner`); with
    ``replay=True`` the env also reads every state of the warm-up, as ``simlidar generate`` does (track
    ids count actors in order of appearance, walking phases the distance walked), so that with the ego
    left to SUMO (meta actions, ``KEEP_LANE``) the episode of a scenario with seed ``s`` sweeps, step
    for step, exactly the frames of the dataset sequence generated with seed ``s`` (its manifest's
    ``sequences[i].seed``). Without it a reset skips reading the warm-up (a second on ``arterial``).

    **One simulation per process.** libsumo runs one SUMO per process: several ``DriveEnv`` may be
    made, but one episode runs at a time; resetting one ends the episode another was running, whose
    next ``step`` raises ``RuntimeError`` saying so. Run several at once with
    :func:`simlidar.envs.make_vector_env` (subprocesses).
    """

    metadata: ClassVar[dict] = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        scenario: str | Path | Scenario | None = None,
        *,
        action: Literal["continuous", "meta"] = "continuous",
        oracle_objects: bool = False,
        oracle_points: bool = False,
        points: bool = False,
        max_objects: int = 64,
        map_size_m: float = 64.0,
        map_resolution_m: float = 0.5,
        time_limit_s: float | None = None,
        warmup_s: float | None = None,
        limits: BicycleLimits = _LIMITS,
        reward: Reward = _REWARD,
        render_mode: str | None = None,
        ideal: bool = False,
        replay: bool = False,
        threads: int = 1,
        cache_dir: str | Path | None = None,
        lidar: bool = True,
    ) -> None:
        if action not in ("continuous", "meta"):
            raise ValueError(f"action must be 'continuous' or 'meta', got {action!r}")
        if not lidar and (points or oracle_points):
            raise ValueError("points and oracle_points are read from the sweep: they need lidar=True")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        self.scenario = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
        if warmup_s is not None:
            if not (isinstance(warmup_s, int | float) and math.isfinite(warmup_s) and warmup_s >= 0):
                raise ValueError(f"warmup_s must be a finite number of seconds >= 0, got {warmup_s!r}")
            self.scenario = replace(self.scenario, warmup=float(warmup_s))
        self.action_kind = action
        self.oracle_objects, self.oracle_points, self.points = oracle_objects, oracle_points, points
        self.max_objects = max_objects
        self.map_size_m, self.map_resolution_m = map_size_m, map_resolution_m
        self.time_limit_s = self.scenario.duration if time_limit_s is None else time_limit_s
        self.limits, self.weights = limits, reward
        self.render_mode = render_mode
        self.lidar = lidar
        self._world_args = {
            "threads": threads, "ideal": ideal, "cache_dir": cache_dir, "replay": replay, "lidar": lidar
        }  # fmt: skip
        self.world: ClosedLoopWorld | None = None

        self.sensor = spec = sensor_for(self.scenario)
        h, w = spec.shape
        channels = 5 if oracle_points else 3
        lo = np.zeros((channels, h, w), np.float32)
        hi = np.empty((channels, h, w), np.float32)
        hi[0], hi[1], hi[2] = spec.max_range, 1.0, 1.0
        if oracle_points:
            hi[3], hi[4] = max(Semantic), _MAX_INSTANCE
        n = round(map_size_m / map_resolution_m)
        obs = {
            **({"lidar": spaces.Box(lo, hi, dtype=np.float32)} if lidar else {}),
            "ego": spaces.Box(
                np.array([0.0, -_MAX_YAW_RATE, -_MAX_ACCEL, 0.0], np.float32),
                np.array([_MAX_SPEED, _MAX_YAW_RATE, _MAX_ACCEL, _MAX_PROGRESS], np.float32),
                dtype=np.float32,
            ),
            "pose": spaces.Box(-_POSE_BOUND, _POSE_BOUND, dtype=np.float64),
            "map": spaces.Box(0.0, 1.0, (5, n, n), np.float32),
        }
        if points:
            obs["points"] = spaces.Box(-spec.max_range, spec.max_range, (h, w, 3), np.float32)
        if oracle_objects:
            half = self.scenario.roi
            row_lo = np.array([0, 0, -half, -half, -np.pi, 0, 0, -_MAX_SPEED, -_MAX_SPEED], np.float32)
            row_hi = np.array(
                [1, max(Semantic), half, half, np.pi, _MAX_SIZE, _MAX_SIZE, _MAX_SPEED, _MAX_SPEED], np.float32
            )
            obs["objects"] = spaces.Box(
                np.tile(row_lo, (max_objects, 1)), np.tile(row_hi, (max_objects, 1)), dtype=np.float32
            )
        self.observation_space = spaces.Dict(obs)
        if action == "continuous":
            self.action_space = spaces.Box(
                np.array([limits.accel_mps2[0], -limits.steer_rad], np.float32),
                np.array([limits.accel_mps2[1], limits.steer_rad], np.float32),
                dtype=np.float32,
            )
        else:
            self.action_space = spaces.Discrete(len(MetaAction))
        self._snap: Snapshot | None = None
        self._bicycle: KinematicBicycle | None = None
        self._ego: BicycleState | None = None
        self._readout: EgoReadout | None = None
        self._target_speed = 0.0
        self._t0 = 0.0

    # -- Gymnasium API -------------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if self.world is None:
            self.world = ClosedLoopWorld(self.scenario, **self._world_args)
        episode_seed = int(self.np_random.integers(0, 2**31 - 1))
        if options:
            unknown = sorted(set(options) - {"episode_seed"})
            if unknown:
                raise ValueError(f"reset options: unknown key {unknown[0]!r} (known: 'episode_seed')")
            episode_seed = options["episode_seed"]
            if not isinstance(episode_seed, int | np.integer) or not 0 <= episode_seed < 2**31:
                raise ValueError(f"reset option episode_seed must be an integer in [0, 2**31), got {episode_seed!r}")
            episode_seed = int(episode_seed)
        snap = self.world.begin(episode_seed)
        ego = snap.state.ego
        self._t0 = snap.state.time
        speed = float(np.linalg.norm(ego.velocity[:2]))
        self._ego = BicycleState(float(ego.center[0]), float(ego.center[1]), ego.yaw, speed)
        self._bicycle = KinematicBicycle(float(ego.size[0]), self.limits)
        self._target_speed = speed
        if self.action_kind == "continuous":
            libsumo.vehicle.setSpeedMode(self.world.ego_id, 0)  # SUMO no longer brakes or yields for it
            libsumo.vehicle.setLaneChangeMode(self.world.ego_id, 0)
        self._readout = EgoReadout(self._ego.x, self._ego.y, ego.yaw, speed, 0.0, 0.0, 0.0, 0.0)
        # swept event parameters drawn from the episode's seed (a scenario whose draws are made already has none)
        self._drawn = draw_events(self.scenario.events, episode_seed)
        self._events = EventPlayer(self._drawn.events, self.world.route, self.scenario.vtypes)
        self._counterparts = SumoActors(self.world.sim)  # the scripted vehicles in SUMO, for its drivers to see
        self._snap = snap
        info = self._info(snap, collision=False, off_road=False, goal=False)
        info["event_params"] = dict(self._drawn.values)  # what this episode's swept parameters drew
        return self._observation(snap), info

    def step(self, action):
        if self._snap is None or self.world is None:
            raise RuntimeError("DriveEnv.step before reset (or after close)")
        self.world.check_running()  # before any libsumo command: another env's SUMO must not be touched
        if self.action_kind == "continuous":
            self._drive(self._continuous(action))
        else:
            self._meta(action)
        r = self._readout
        t_next = self._snap.state.time - self._t0 + FRAME_PERIOD
        self._events.step(t_next, r.progress_m, r.speed)
        self._counterparts.drive(self._events.actors, t_next)
        snap = self.world.advance(merge=lambda s: self._events.merge(self._counterparts.hide(s), t_next))
        state = snap.state
        if state.ego is None:  # SUMO took the ego off the network (route end, teleport)
            self._snap = snap
            info = self._info(snap, collision=False, off_road=False, goal=False)
            info["ego_removed"] = True
            return self._last_obs, 0.0, True, False, info
        prev = self._readout
        yaw_rate = float(wrap_angle(state.ego.yaw - prev.yaw)) / FRAME_PERIOD
        speed = float(np.linalg.norm(state.ego.velocity[:2])) if self.action_kind == "meta" else self._ego.speed
        accel = (speed - prev.speed) / FRAME_PERIOD
        progress, _ = self.world.route.project(state.ego.center[:2], prev.progress_m)
        progress = max(progress, prev.progress_m)
        self._readout = readout = EgoReadout(
            float(state.ego.center[0]), float(state.ego.center[1]), state.ego.yaw, speed, accel, yaw_rate,
            (accel - prev.accel) / FRAME_PERIOD, progress,
        )  # fmt: skip
        boxes = bev_boxes(state.boxes)  # (N, 5), for the collision check and the TTC alike
        collision_with = self._collision_with(state, boxes)
        collision = bool(collision_with)
        off_road = self._off_road(state.ego)
        goal = progress >= self.world.route.length - 5.0
        w = self.weights
        reward = w.progress * (progress - prev.progress_m) - FRAME_PERIOD * (
            w.jerk * abs(readout.jerk) + w.lateral * abs(speed * yaw_rate)
        )
        reward += w.collision * collision + w.off_road * off_road + w.goal * goal
        terminated = bool(collision or off_road or goal)
        truncated = not terminated and state.time - self._t0 >= self.time_limit_s - 1e-6
        self._snap = snap
        return (
            self._observation(snap),
            float(reward),
            terminated,
            bool(truncated),
            self._info(snap, collision, off_road, goal, boxes, collision_with),
        )

    @property
    def snapshot(self) -> Snapshot | None:
        """The world at the last step: traffic, track ids and the sweep the observation was made from."""
        return self._snap

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        if self._snap is None or self.world is None:
            raise RuntimeError("DriveEnv.render before reset")
        return render_bev(self._snap, self.world, self._readout)

    def close(self) -> None:
        if self.world is not None:
            self.world.close()
            self.world = None
        self._snap = None

    # -- control -------------------------------------------------------------------------------

    def _continuous(self, action) -> np.ndarray:
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (2,):
            raise ValueError(f"action must be [acceleration m/s², steering rad], got shape {np.shape(action)}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"action holds NaN or inf: {a.tolist()}")
        return np.clip(a, self.action_space.low, self.action_space.high)

    def _drive(self, action: np.ndarray) -> None:
        self._ego = ego = self._bicycle.step(self._ego, float(action[0]), float(action[1]), FRAME_PERIOD)
        x, y, angle = center_to_sumo(ego.x, ego.y, ego.yaw, self._bicycle.length / 2.0)
        vid = self.world.ego_id
        libsumo.vehicle.moveToXY(vid, "", -1, float(x), float(y), float(angle), keepRoute=2)
        libsumo.vehicle.setSpeed(vid, ego.speed)  # what SUMO's followers see as its speed

    def _meta(self, action) -> None:
        a = np.asarray(action)
        if a.size != 1 or not np.isfinite(a).all() or int(a) != a or not self.action_space.contains(int(a)):
            raise ValueError(f"meta action must be an integer in [0, {len(MetaAction)}), got {action!r}")
        act = MetaAction(int(a))
        vid = self.world.ego_id
        if act in (MetaAction.CHANGE_LEFT, MetaAction.CHANGE_RIGHT):
            lane = libsumo.vehicle.getLaneIndex(vid)
            target = lane + (1 if act == MetaAction.CHANGE_LEFT else -1)
            edge = libsumo.vehicle.getRoadID(vid)
            if not edge.startswith(":") and 0 <= target < libsumo.edge.getLaneNumber(edge):
                libsumo.vehicle.changeLane(vid, target, 3.0)
        elif act in (MetaAction.FASTER, MetaAction.SLOWER):
            step = 2.0 if act == MetaAction.FASTER else -2.0
            self._target_speed = float(np.clip(self._readout.speed + step, 0.0, self.limits.max_speed_mps))
            libsumo.vehicle.setSpeed(vid, self._target_speed)

    # -- checks --------------------------------------------------------------------------------

    def _ego_box(self, ego) -> np.ndarray:
        return np.array([ego.center[0], ego.center[1], ego.size[0], ego.size[1], ego.yaw])

    def _collision_with(self, state, boxes: np.ndarray) -> str:
        """What the ego's box overlaps of the actors' BEV ``boxes`` (N, 5): "pedestrian", "vehicle"
        (bicycles too, as in CARLA, whose bicycles are vehicles), or "" for nothing; a pedestrian
        first, the costlier collision."""
        if not len(boxes):
            return ""
        hit = bev_boxes_overlap(self._ego_box(state.ego), boxes)
        if not hit.any():
            return ""
        return "pedestrian" if np.any(state.semantic[hit] == Semantic.PEDESTRIAN) else "vehicle"

    def _off_road(self, ego) -> bool:
        """A wheel (not the body, which overhangs a kerb harmlessly) is off the carriageway."""
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        ax = 0.5 * self.limits.wheelbase_frac * ego.size[0]
        track = max(ego.size[1] / 2.0 - _WHEEL_INSET_M, 0.0)
        wheels = np.array([[ax, track], [ax, -track], [-ax, -track], [-ax, track]])
        bits = self.world.map.area_bits(ego.center[:2] + wheels @ np.array([[c, s], [-s, c]]))
        return bool(np.any((bits & (AreaBit.DRIVABLE | AreaBit.CROSSING)) == 0))

    # -- observation ---------------------------------------------------------------------------

    def _observation(self, snap: Snapshot) -> dict[str, np.ndarray]:
        state, sweep, r = snap.state, snap.sweep, self._readout
        space = self.observation_space
        obs = {}
        if sweep is not None:
            lidar = np.zeros(space["lidar"].shape, np.float32)
            lidar[0], lidar[1], lidar[2] = sweep.range, sweep.intensity, sweep.valid
            if self.oracle_points:
                lidar[3], lidar[4] = sweep.label, np.minimum(sweep.instance, _MAX_INSTANCE)
            obs["lidar"] = np.clip(lidar, space["lidar"].low, space["lidar"].high)
        ego_vec = np.array([r.speed, r.yaw_rate, r.accel, r.progress_m], np.float32)
        levelled = pose_from_xyz_yaw(state.ego.center[0], state.ego.center[1], 0.0, state.ego.yaw)
        # the sensor's pose at the sweep's end, as the sweep has it (Scanner.scan), swept or not
        pose = sweep.pose if sweep is not None else self.sensor.sensor_pose(state.ego.pose)
        obs |= {
            "ego": np.clip(ego_vec, space["ego"].low, space["ego"].high),
            "pose": np.clip(np.asarray(pose, np.float64), -_POSE_BOUND, _POSE_BOUND),
            "map": self.world.map.rasterize(levelled, self.map_size_m, self.map_resolution_m),
        }
        if self.points:
            obs["points"] = np.clip(sweep.xyz, -self.sensor.max_range, self.sensor.max_range).astype(np.float32)
        if self.oracle_objects:
            obs["objects"] = self._objects(state)
        self._last_obs = obs
        return obs

    def _objects(self, state) -> np.ndarray:
        out = np.zeros((self.max_objects, len(_OBJECT_COLUMNS)), np.float32)
        ego = state.ego
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        rel = state.center[:, :2] - ego.center[:2]
        local = rel @ np.array([[c, -s], [s, c]])  # world offsets -> ego frame
        half = self.scenario.roi
        inside = np.flatnonzero(np.all(np.abs(local) < half, axis=1))
        inside = inside[np.argsort(np.linalg.norm(local[inside], axis=1), kind="stable")][: self.max_objects]
        v = state.velocity[inside, :2] @ np.array([[c, -s], [s, c]])
        rows = np.column_stack([
            np.ones(len(inside)), state.semantic[inside], local[inside], wrap_angle(state.yaw[inside] - ego.yaw),
            np.minimum(state.size[inside, :2], _MAX_SIZE), np.clip(v, -_MAX_SPEED, _MAX_SPEED),
        ])  # fmt: skip
        out[: len(inside)] = rows
        return out

    def _info(
        self,
        snap: Snapshot,
        collision: bool,
        off_road: bool,
        goal: bool,
        boxes: np.ndarray | None = None,
        collision_with: str = "",
    ) -> dict[str, Any]:
        state, r = snap.state, self._readout
        ttc = math.inf
        if state.ego is not None and len(state):
            boxes = bev_boxes(state.boxes) if boxes is None else boxes
            heading = np.array([math.cos(state.ego.yaw), math.sin(state.ego.yaw)])
            ttc = min_time_to_collision(self._ego_box(state.ego), heading * r.speed, boxes, state.velocity[:, :2])
        on_road, signal, off_route = False, None, 0.0
        if state.ego is not None:
            on_road = bool(self.world.map.area_bits(state.ego.center[:2]) & (AreaBit.DRIVABLE | AreaBit.CROSSING))
            off_route = self.world.route_lanes.outside_m(bev_box_corners(self._ego_box(state.ego)))
            upcoming = libsumo.vehicle.getNextTLS(self.world.ego_id)
            if upcoming:
                signal = (float(upcoming[0][2]), str(upcoming[0][3]))
        return {
            "time": state.time - self._t0,
            "on_road": on_road,
            "next_signal": signal,
            "ego": r,
            "collision": bool(collision),
            "collision_with": collision_with,
            "off_route_m": off_route,
            "link_states": link_states(self.world.links),
            "off_road": bool(off_road),
            "goal": bool(goal),
            "ttc_s": float(ttc),
            "route_length_m": self.world.route.length if self.world.route is not None else 0.0,
        }
