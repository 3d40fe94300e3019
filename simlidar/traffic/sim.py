"""One SUMO simulation through libsumo, read out every 0.1 s as :class:`TrafficState`.

State comes from subscriptions only: every actor is subscribed once when it departs, and each
0.1 s the whole traffic is read with one ``getAllSubscriptionResults`` per domain; the steps'
departures, arrivals, teleports and collisions come from one subscription to the simulation.
Traffic lights likewise: their controlled links are read once at the start
(:class:`~simlidar.traffic.signals.SignalLinks`), each light is subscribed to its state string,
and every state carries each link's signal. There is no per-actor getter call in the hot path.

Times: a state is labelled with the time SUMO's own outputs (fcd-output) give the same
positions. libsumo's ``simulation.getTime()`` after a step is one step *ahead* of that label
(it reports the start of the next step), so label = getTime() - step_length; states fall
exactly on 0.0, 0.1, 0.2, ... s.

The simulation only reads SUMO. Closed-loop environments will steer the ego between
:meth:`TrafficSim.step` calls through libsumo's vehicle commands on ``inputs.ego_id`` (their own
controller, outside this class), and add and move their scripted vehicles and persons the same way;
they take them out with :meth:`TrafficSim.remove_vehicle` and :meth:`TrafficSim.remove_person`, which
keep the subscriptions consistent. A run
steered that way is no longer replayed by the recorded inputs, which is why generation never does it.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import libsumo
import numpy as np

from ..geometry import sumo_to_center
from .classify import semantic_of_vclasses
from .events import EventKind, TrafficEvent
from .inputs import SumoInputs
from .signals import SignalLinks
from .state import EgoState, TrafficState

__all__ = ["TrafficSim"]

_V = libsumo
_MOTION_VARS = (_V.VAR_ANGLE, _V.VAR_SPEED, _V.VAR_SLOPE)  # after VAR_POSITION3D
_SIZE_VARS = (_V.VAR_LENGTH, _V.VAR_WIDTH, _V.VAR_HEIGHT)
# Vehicles: sizes per vehicle (a vehicle may have been given its own).
_VEHICLE_VARS = (_V.VAR_POSITION3D, *_MOTION_VARS, *_SIZE_VARS, _V.VAR_TYPE, _V.VAR_VEHICLECLASS)
# Persons: libsumo 1.28 silently leaves sizes and vClass out of person subscriptions (the getters
# have them), so those come from one subscription per person vType. A person riding in a
# vehicle is inside it, unseen by the LiDAR: VAR_VEHICLE tells.
_PERSON_VARS = (_V.VAR_POSITION3D, *_MOTION_VARS, _V.VAR_TYPE, _V.VAR_VEHICLE)
_VTYPE_VARS = (*_SIZE_VARS, _V.VAR_VEHICLECLASS)
_SIM_VARS = (
    _V.VAR_DEPARTED_VEHICLES_IDS,
    _V.VAR_ARRIVED_VEHICLES_IDS,
    _V.VAR_DEPARTED_PERSONS_IDS,
    _V.VAR_ARRIVED_PERSONS_IDS,
    _V.VAR_TELEPORT_STARTING_VEHICLES_IDS,
    _V.VAR_TELEPORT_ENDING_VEHICLES_IDS,
    _V.VAR_COLLIDING_VEHICLES_IDS,
)

_open = False  # libsumo holds one simulation per process


@dataclass
class _Track:
    segment: int = 0
    jumped: bool = False  # set at a teleport's end, cleared once a state has shown it


class TrafficSim:
    """Run the SUMO inputs of :func:`~simlidar.traffic.build_inputs` and read the traffic.

    ``include_ego`` says whether the ego is also one of the actors in each state's arrays (it
    is always in ``state.ego``). ``sumo_args`` are extra SUMO options: outputs and logging keep
    the run a replay of the inputs; anything else (tests use a few) makes it differ from
    ``sumo -c`` on them.

    Use as a context manager (or call :meth:`close`): libsumo runs one simulation per process,
    and opening a second one while this is open raises.

        with TrafficSim(inputs, include_ego=False) as sim:
            sim.advance_to(inputs.warmup)
            for state in sim.states():
                ...
            log = sim.events
    """

    def __init__(self, inputs: SumoInputs, *, include_ego: bool = False, sumo_args: Sequence[str] = ()) -> None:
        global _open
        if _open or libsumo.isLoaded():
            raise RuntimeError("libsumo runs one simulation per process: close the open TrafficSim first")
        self.inputs = inputs
        self.include_ego = include_ego
        self.events: list[TrafficEvent] = []
        self.ego_left = False
        self._dt = inputs.step_length
        self._substeps = inputs.substeps
        self._steps = 0  # SUMO steps done
        self._teleporting: set[str] = set()
        self._tracks: dict[str, _Track] = {}
        self._person_types: set[str] = set()
        # taken out by remove_vehicle or remove_person since the last step: SUMO does not list them as arrived
        self._removed: list[tuple[str, str]] = []  # (id, "vehicle" or "person")
        # --no-warnings: SUMO's warnings (teleports, emergency braking) are in the event log.
        libsumo.start(["sumo", "-c", str(inputs.config), "--no-warnings", "true", *sumo_args])
        _open = True
        libsumo.simulation.subscribe(_SIM_VARS)
        self._subscribe_signals()

    # -- traffic lights: the links once, their states by one subscription per light ----------------

    def _subscribe_signals(self) -> None:
        self.signals = SignalLinks.read()
        for tls in self.signals.lights:
            libsumo.trafficlight.subscribe(tls, (_V.TL_RED_YELLOW_GREEN_STATE,))

    def _signal_state(self) -> np.ndarray:
        """(S,) uint8 SignalState code of each of :attr:`signals`' links now."""
        results = libsumo.trafficlight.getAllSubscriptionResults()
        return self.signals.states({t: results[t][_V.TL_RED_YELLOW_GREEN_STATE] for t in self.signals.lights})

    # -- lifecycle -----------------------------------------------------------------------------

    def close(self) -> None:
        global _open
        if _open:
            libsumo.close()
            _open = False

    def __enter__(self) -> TrafficSim:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- time ----------------------------------------------------------------------------------

    @property
    def time(self) -> float | None:
        """Label of the latest state SUMO has computed (s), None before the first step."""
        return None if self._steps == 0 else self._label(self._steps)

    def _label(self, steps: int) -> float:
        return round((steps - 1) * self._dt, 6)

    def _steps_for(self, t: float) -> int:
        steps = t / self._dt + 1
        if abs(steps - round(steps)) > 1e-6:
            raise ValueError(f"time {t} is not on the simulation's {self._dt} s step grid")
        return round(steps)

    @property
    def end_time(self) -> float:
        """Label of the last state SUMO computes (the configured end)."""
        return self.inputs.sim_end

    def advance_to(self, t: float) -> None:
        """Run SUMO until the latest state is the one at ``t`` (s), building no states."""
        target = self._steps_for(t)
        if target < self._steps:
            raise ValueError(f"cannot go back from {self.time} s to {t} s")
        while self._steps < target:
            self._sumo_step()

    def step(self) -> TrafficState:
        """The state 0.1 s after the latest one (at 0.0 s on the first call)."""
        if self._steps == 0:
            self._sumo_step()
        else:
            self.advance_to(round(self._label(self._steps) + 0.1, 6))
        return self.state()

    def states(self, until: float | None = None) -> Iterator[TrafficState]:
        """States every 0.1 s up to ``until`` (default: the scenario's last frame time), ending
        early when the ego has left the network."""
        until = self.inputs.end_time if until is None else until
        while not self.ego_left:
            nxt = 0.0 if self._steps == 0 else round(self._label(self._steps) + 0.1, 6)
            if nxt > until + 1e-9:
                return
            yield self.step()

    # -- vehicles the caller adds and removes (closed-loop scripted actors) -----------------------

    def remove_vehicle(self, vid: str) -> None:
        """Take vehicle ``vid`` out of the simulation now; the next step logs its ARRIVE (detail "removed").

        Its subscription goes first: libsumo 1.28 still evaluates a vehicle's subscription in the
        step after ``vehicle.remove`` and raises "Vehicle 'vid' is not known" from ``simulationStep``.
        """
        libsumo.vehicle.unsubscribe(vid)
        libsumo.vehicle.remove(vid)
        self._removed.append((vid, "vehicle"))

    def remove_person(self, pid: str) -> None:
        """Take person ``pid`` out of the simulation now, as :meth:`remove_vehicle` does a vehicle (its
        subscription first); the next step logs its ARRIVE (detail "removed")."""
        libsumo.person.unsubscribe(pid)
        libsumo.person.remove(pid)
        self._removed.append((pid, "person"))

    # -- one SUMO step: events ------------------------------------------------------------------

    def _sumo_step(self) -> None:
        libsumo.simulationStep()
        self._steps += 1
        t = self._label(self._steps)
        r = libsumo.simulation.getSubscriptionResults()
        log = self.events
        for vid in r[_V.VAR_DEPARTED_VEHICLES_IDS]:
            libsumo.vehicle.subscribe(vid, _VEHICLE_VARS)
            self._tracks[vid] = _Track()
            log.append(TrafficEvent(t, EventKind.DEPART, vid))
        for pid in r[_V.VAR_DEPARTED_PERSONS_IDS]:
            libsumo.person.subscribe(pid, _PERSON_VARS)
            vtype = libsumo.person.getSubscriptionResults(pid)[_V.VAR_TYPE]  # once per person
            if vtype not in self._person_types:
                libsumo.vehicletype.subscribe(vtype, _VTYPE_VARS)
                self._person_types.add(vtype)
            self._tracks[pid] = _Track()
            log.append(TrafficEvent(t, EventKind.DEPART, pid, "person"))
        colliding = r[_V.VAR_COLLIDING_VEHICLES_IDS]
        if colliding:
            for c in libsumo.simulation.getCollisions():
                log.append(TrafficEvent(t, EventKind.COLLISION, c.collider, other_id=c.victim, detail=c.type))
        for vid in r[_V.VAR_TELEPORT_STARTING_VEHICLES_IDS]:
            self._teleporting.add(vid)
            log.append(TrafficEvent(t, EventKind.TELEPORT_START, vid))
        for vid in r[_V.VAR_TELEPORT_ENDING_VEHICLES_IDS]:
            self._teleporting.discard(vid)
            track = self._tracks[vid]
            track.segment += 1
            track.jumped = True
            log.append(TrafficEvent(t, EventKind.TELEPORT_END, vid))
        for vid in r[_V.VAR_ARRIVED_VEHICLES_IDS]:
            self._teleporting.discard(vid)
            self._tracks.pop(vid, None)
            log.append(TrafficEvent(t, EventKind.ARRIVE, vid))
            if vid == self.inputs.ego_id:
                self.ego_left = True
        removed = set()
        for aid, actor in self._removed:
            removed.add(aid)
            if self._tracks.pop(aid, None) is not None:
                log.append(TrafficEvent(t, EventKind.ARRIVE, aid, actor, detail="removed"))
        self._removed.clear()
        for pid in r[_V.VAR_ARRIVED_PERSONS_IDS]:
            if pid in removed:  # logged above, once
                continue
            self._tracks.pop(pid, None)
            log.append(TrafficEvent(t, EventKind.ARRIVE, pid, "person"))

    # -- the state -----------------------------------------------------------------------------

    def state(self) -> TrafficState:
        """The traffic at :attr:`time`, from the subscription results."""
        if self._steps == 0:
            raise RuntimeError("no state before the first step")
        # only actors that departed in this simulation: libsumo can keep a closed simulation's
        # subscriptions alive under the same ids, with invalid values until the id departs again
        tracked = self._tracks
        vehicles = {k: v for k, v in libsumo.vehicle.getAllSubscriptionResults().items() if k in tracked and _placed(v)}
        persons = {k: v for k, v in libsumo.person.getAllSubscriptionResults().items() if k in tracked}
        ego_id = self.inputs.ego_id
        ego_result = vehicles.get(ego_id) if ego_id not in self._teleporting else None
        v_ids = [i for i in vehicles if i not in self._teleporting and (self.include_ego or i != ego_id)]
        p_ids = [i for i in persons if not persons[i][_V.VAR_VEHICLE]]
        ids = v_ids + p_ids
        v_numbers, v_type, v_class = _vehicle_rows([vehicles[i] for i in v_ids])
        p_numbers, p_type, p_class = _person_rows(
            [persons[i] for i in p_ids], libsumo.vehicletype.getAllSubscriptionResults()
        )
        numbers = np.concatenate([v_numbers, p_numbers])
        vtype = np.array(v_type + p_type, dtype=str)
        vclass = np.array(v_class + p_class, dtype=str)
        center, yaw, size, velocity = _boxes(numbers)
        tracks = [self._tracks[i] for i in ids]
        segment = np.array([tr.segment for tr in tracks], dtype=np.int32)
        jumped = np.array([tr.jumped for tr in tracks], dtype=bool)
        ego = None
        if ego_result is not None:
            row, (ego_type,), (ego_class,) = _vehicle_rows([ego_result])
            c, y, s, v = _boxes(row)
            track = self._tracks[ego_id]
            ego = EgoState(
                id=ego_id,
                vtype=ego_type,
                vclass=ego_class,
                center=c[0],
                yaw=float(y[0]),
                size=s[0],
                velocity=v[0],
                segment=track.segment,
                jumped=track.jumped,
            )
        for tr in tracks:
            tr.jumped = False
        if ego is not None:
            self._tracks[ego_id].jumped = False
        return TrafficState(
            time=self._label(self._steps),
            ids=np.array(ids, dtype=str),
            semantic=semantic_of_vclasses(vclass),
            vtype=vtype,
            vclass=vclass,
            center=center,
            yaw=yaw,
            size=size,
            velocity=velocity,
            segment=segment,
            jumped=jumped,
            ego=ego,
            signals=self.signals,
            signal_state=self._signal_state(),
        )


def _placed(result: dict) -> bool:
    """The vehicle has a position (SUMO reports an invalid 2D one for a vehicle not on the road)."""
    return len(result[_V.VAR_POSITION3D]) == 3


def _vehicle_rows(results: list[dict]) -> tuple[np.ndarray, list[str], list[str]]:
    """Subscription results -> (N, 9) [x, y, z, angle, speed, slope, l, w, h], types, vClasses."""
    numbers = [r[_V.VAR_POSITION3D] + tuple(r[k] for k in _MOTION_VARS + _SIZE_VARS) for r in results]
    return (
        np.array(numbers, dtype=np.float64).reshape(-1, 9),
        [r[_V.VAR_TYPE] for r in results],
        [r[_V.VAR_VEHICLECLASS] for r in results],
    )


def _person_rows(results: list[dict], vtypes: dict[str, dict]) -> tuple[np.ndarray, list[str], list[str]]:
    """Like :func:`_vehicle_rows`, with sizes and vClass from the persons' vType subscriptions."""
    types = [r[_V.VAR_TYPE] for r in results]
    size = {t: tuple(v[k] for k in _SIZE_VARS) for t, v in vtypes.items()}
    numbers = [
        r[_V.VAR_POSITION3D] + tuple(r[k] for k in _MOTION_VARS) + size[t] for r, t in zip(results, types, strict=True)
    ]
    return (
        np.array(numbers, dtype=np.float64).reshape(-1, 9),
        types,
        [vtypes[t][_V.VAR_VEHICLECLASS] for t in types],
    )


def _boxes(numbers: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(N, 9) [x, y, z, angle, speed, slope, l, w, h] as SUMO reports them -> box centres (N, 3),
    yaw (N,), sizes (N, 3), velocities (N, 3).

    SUMO reports the front of vehicles and of persons alike (for persons this is pinned by a
    test: a queue of walkers keeps the leader's full length behind its reported point), so the
    centre lies half a length behind along the heading, (l/2)·cos(slope) horizontally and
    (l/2)·sin(slope) lower (uphill).
    """
    x, y, z, angle, speed, slope_deg, length, width, height = numbers.T
    # SUMO gives the slope in degrees (positive uphill along the heading); only this module
    # reads it, so the conversion lives here beside the geometry core's angle conversion.
    slope = np.radians(slope_deg)
    cx, cy, yaw = sumo_to_center(x, y, angle, (length / 2.0) * np.cos(slope))
    ground = z - (length / 2.0) * np.sin(slope)
    center = np.stack([cx, cy, ground + height / 2.0], axis=1)
    horizontal = speed * np.cos(slope)
    velocity = np.stack([horizontal * np.cos(yaw), horizontal * np.sin(yaw), speed * np.sin(slope)], axis=1)
    return center, yaw, np.stack([length, width, height], axis=1), velocity
