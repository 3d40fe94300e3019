"""One frame's schema: every per-frame array, declared once (docs/dataset-format.md).

Each :class:`FrameArray` names an array of a frame: its dtype, its shape in symbols (H x W the
sensor's rows x columns, N the frame's labelled actors, S its signalised links, or numbers), its
unit, the stage that makes it, and how each format version's shard holds it (stored, derived from
other arrays, or absent).
Everything else is derived from or checked against :data:`ARRAYS`: the writer's checks and what it
stores, the reader's arrays and its ``Frame``, ``validate``, ``upgrade``, the exports, the model's
input contract, and :class:`FrameLabels`, the per-actor labels of one frame.

Stages:

    frame   one per frame: timestamp, ego pose, the sensor's motion over the sweep
    sweep   the per-pixel arrays the LiDAR engine makes (simlidar.sweep.Sweep)
    labels  the label arrays (simlidar.labels.frame_labels; FrameLabels): per actor (N) or per
            signalised link (S)
    codec   what only a shard holds: an encoding of other arrays (v2's ``points`` codes of ``xyz``)

This module is the bottom layer: it imports numpy only.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from operator import attrgetter
from types import MappingProxyType

import numpy as np

__all__ = [
    "ABSENT",
    "ARRAYS",
    "BY_NAME",
    "CODEC",
    "EGO_BODY",
    "FRAME",
    "FUTURE_STEPS",
    "LABELS",
    "LABEL_NAMES",
    "PAST_STEPS",
    "READER_ARRAYS",
    "SECOND_RETURN",
    "SECOND_RETURN_READ",
    "SECOND_RETURN_WRITTEN",
    "SIGNAL_NAMES",
    "STAGES",
    "STORED",
    "SWEEP",
    "SWEEP_NAMES",
    "WRITER_ARRAYS",
    "FrameArray",
    "FrameLabels",
    "LabelAccess",
    "Storage",
    "derived",
    "derived_from",
    "frame_size",
    "signal_count",
    "spec",
    "stored",
]

FUTURE_STEPS = 30  # 3 s at 10 Hz
PAST_STEPS = 5  # 0.5 s at 10 Hz
STAGES = ("frame", "sweep", "labels", "codec")
_SYMBOLS = ("H", "W", "N", "S")


@dataclass(frozen=True)
class Storage:
    """How one format version's shard holds an array: ``stored``, ``derived`` (from ``sources``) or ``absent``.

    The reader gives a derived array computed from its sources (simlidar.dataset.reader), an absent
    one as zeros of its dtype and shape: so a dataset written before an array existed still reads.
    """

    kind: str
    sources: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in ("stored", "derived", "absent"):
            raise ValueError(f"storage kind {self.kind!r}: expected stored, derived or absent")
        if (self.kind == "derived") != bool(self.sources):
            raise ValueError("a derived array names its sources, and only a derived one")


STORED = Storage("stored")
ABSENT = Storage("absent")


def derived_from(*sources: str) -> Storage:
    return Storage("derived", tuple(sources))


@dataclass(frozen=True)
class FrameArray:
    """One array of a frame.

    name:     its name in a frame's arrays, in a shard and as an attribute (``frame.boxes``).
    dtype:    a numpy dtype string (``"<f4"``), or ``"U"``: unicode strings of any width.
    shape:    symbols ``"H"``, ``"W"``, ``"N"``, ``"S"`` and numbers, e.g. ``("N", FUTURE_STEPS, 2)``.
    unit:     physical unit (``""``: none, e.g. a class id, a count or a flag).
    stage:    what makes it (``STAGES``).
    doc:      what it means, briefly.
    storage:  format version -> ``Storage``, from that version on (until the next key); before the
              first key the array is absent. Default: stored in every version.
    returned: the reader gives it (False for what only serves decoding: ``sensor_motion``, ``points``).
    """

    name: str
    dtype: str
    shape: tuple
    unit: str
    stage: str
    doc: str
    storage: Mapping[int, Storage] | tuple = ((1, STORED),)
    returned: bool = True

    def __post_init__(self) -> None:
        items = self.storage.items() if isinstance(self.storage, Mapping) else self.storage
        object.__setattr__(self, "storage", tuple(sorted(items)))  # hashable, in version order
        if self.stage not in STAGES:
            raise ValueError(f"{self.name}: stage {self.stage!r}, expected one of {STAGES}")
        if self.dtype != "U":
            np.dtype(self.dtype)  # a TypeError for a dtype numpy does not know
        if not all(d in _SYMBOLS or (isinstance(d, int) and d >= 0) for d in self.shape):
            raise ValueError(f"{self.name}: shape {self.shape}: each entry is one of {_SYMBOLS} or a size")

    def storage_in(self, version: int) -> Storage:
        """How format ``version`` holds this array."""
        rule = ABSENT
        for since, storage in self.storage:
            if since <= version:
                rule = storage
        return rule

    def expected_shape(self, h: int | None, w: int | None, n: int | None, s: int | None = None) -> tuple[int, ...]:
        sizes = {"H": h, "W": w, "N": n, "S": s}
        return tuple(sizes.get(d, d) for d in self.shape)

    def check(self, array: np.ndarray, h: int | None, w: int | None, n: int | None, s: int | None = None) -> str | None:
        """None if ``array`` has this dtype and shape (for H x W pixels, N actors and S signalised links),
        else what is wrong."""
        array = np.asarray(array)
        want = self.expected_shape(h, w, n, s)
        if array.shape != want:
            return f"shape {array.shape}, expected {want}"
        if self.dtype == "U":
            if array.dtype.kind != "U":
                return f"dtype {array.dtype}, expected a unicode string"
        elif array.dtype != np.dtype(self.dtype):
            return f"dtype {array.dtype}, expected {np.dtype(self.dtype)}"
        return None

    def zeros(self, h: int | None, w: int | None, n: int | None, s: int | None = None) -> np.ndarray:
        """Zeros (False, empty strings) of this dtype and shape: what the reader gives where a version lacks it."""
        return np.zeros(self.expected_shape(h, w, n, s), str if self.dtype == "U" else self.dtype)

    def describe(self) -> str:
        """One line: name, shape, dtype, unit, meaning (for the generated docstrings)."""
        shape = "(" + ", ".join(str(d) for d in self.shape) + ("," if len(self.shape) == 1 else "") + ")"
        dtype = "str" if self.dtype == "U" else np.dtype(self.dtype).name
        return f"{self.name:<13} {shape:<10} {dtype:<8} {self.unit or '-':<7} {self.doc}"


# fmt: off
ARRAYS: tuple[FrameArray, ...] = (
    # name, dtype, shape, unit, stage, doc; storage by format version (default: stored in every one)
    FrameArray("timestamp", "<f8", (), "s", "frame", "sweep end time, from the scenario's start"),
    FrameArray("ego_pose", "<f8", (4, 4), "m", "frame", "sensor -> world at the sweep's end"),
    FrameArray("sensor_motion", "<f8", (6,), "m, rad", "frame",
               "sensor shift and rotation vector over the sweep, end frame (the points codes' predictor)",
               storage={2: STORED}, returned=False),
    FrameArray("range", "<f4", ("H", "W"), "m", "sweep", "measured range (0: no return)"),
    FrameArray("intensity", "<f4", ("H", "W"), "", "sweep", "return intensity (0: no return)"),
    FrameArray("xyz", "<f4", ("H", "W", 3), "m", "sweep", "the point in the sensor frame at the sweep's end",
               storage={1: STORED, 2: derived_from("range", "points", "sensor_motion")}),
    FrameArray("valid", "|b1", ("H", "W"), "", "sweep", "a return was measured (range > 0)",
               storage={1: STORED, 2: derived_from("range")}),
    FrameArray("label", "|u1", ("H", "W"), "", "sweep", "Semantic class of the surface hit"),
    FrameArray("instance", "<i4", ("H", "W"), "", "sweep", "track id of the actor hit (0: static or none)"),
    FrameArray("velocity", "<f4", ("H", "W", 3), "m/s", "sweep",
               "velocity over ground of the surface hit, sensor axes"),
    FrameArray("boxes", "<f8", ("N", 7), "m, rad", "labels", "[x, y, z, l, w, h, yaw] in the sensor frame"),
    FrameArray("classes", "|u1", ("N",), "", "labels", "Semantic.VEHICLE / PEDESTRIAN / BICYCLE"),
    FrameArray("types", "U", ("N",), "", "labels", "fine type: the SUMO vType (car, truck, bus, ...)"),
    FrameArray("track_ids", "<i4", ("N",), "", "labels", "track id, unique within the sequence (> 0)"),
    FrameArray("actor_ids", "U", ("N",), "", "labels", "SUMO id"),
    FrameArray("velocities", "<f4", ("N", 3), "m/s", "labels", "velocity over ground in the sensor frame's axes"),
    FrameArray("num_points", "<i4", ("N",), "", "labels", "LiDAR returns on the actor"),
    FrameArray("future", "<f4", ("N", FUTURE_STEPS, 2), "m", "labels",
               "centre x, y at t + 0.1 ... 3.0 s, sensor frame at t"),
    FrameArray("future_valid", "|b1", ("N", FUTURE_STEPS), "", "labels", "False once the actor has left or jumped"),
    FrameArray("past", "<f4", ("N", PAST_STEPS, 2), "m", "labels",
               "centre x, y at t - 0.5 ... 0.1 s, sensor frame at t"),
    FrameArray("past_valid", "|b1", ("N", PAST_STEPS), "", "labels", "False before the actor appeared or jumped"),
    FrameArray("points", "<u4", ("H", "W", 3), "", "codec",
               "xyz as zig-zagged float32 differences from its prediction (simlidar.dataset.points)",
               storage={2: STORED}, returned=False),
)
# Signal states (issue 16 §2): one row per signalised link whose stop line lies in the ROI, as Waymo's
# dynamic map states; the codes are simlidar.signal_states.SignalState.
ARRAYS += (
    FrameArray("signal_xyz", "<f4", ("S", 3), "m", "labels",
               "stop line: the end of the link's incoming lane, sensor frame", storage={3: STORED}),
    FrameArray("signal_yaw", "<f4", ("S",), "rad", "labels",
               "heading of the incoming lane at its stop line, sensor frame", storage={3: STORED}),
    FrameArray("signal_state", "|u1", ("S",), "", "labels",
               "the link's signal: a SignalState code (1 red, 2 amber, 3 green, ...)", storage={3: STORED}),
    FrameArray("signal_lane", "U", ("S",), "", "labels", "incoming lane: SUMO lane id", storage={3: STORED}),
    FrameArray("signal_to_lane", "U", ("S",), "", "labels", "the lane the link leads into: SUMO lane id",
               storage={3: STORED}),
)
# fmt: on

# A second return per pixel: only in the frames of a dual-return sensor (``LidarSpec.returns == "dual"``,
# docs/returns.md), whose shards store them beside the arrays above; every other dataset's shards hold
# none (and read as they did), so these are not in ARRAYS, and a frame without them is whole.
# fmt: off
SECOND_RETURN: tuple[FrameArray, ...] = (
    FrameArray("range2", "<f4", ("H", "W"), "m", "sweep", "second return's range (0: none)", storage={2: STORED}),
    FrameArray("intensity2", "<f4", ("H", "W"), "", "sweep", "second return's intensity (0: none)",
               storage={2: STORED}),
    FrameArray("xyz2", "<f4", ("H", "W", 3), "m", "sweep", "second return's point, sensor frame at the sweep's end",
               storage={2: derived_from("range2", "points2", "sensor_motion")}),
    FrameArray("valid2", "|b1", ("H", "W"), "", "sweep", "a second return was measured (range2 > 0)",
               storage={2: derived_from("range2")}),
    FrameArray("label2", "|u1", ("H", "W"), "", "sweep", "Semantic class of the second return's surface",
               storage={2: STORED}),
    FrameArray("instance2", "<i4", ("H", "W"), "", "sweep", "track id of the actor the second return hit",
               storage={2: STORED}),
    FrameArray("points2", "<u4", ("H", "W", 3), "", "codec", "xyz2 coded as xyz is (simlidar.dataset.points)",
               storage={2: STORED}, returned=False),
)
# fmt: on
SECOND_RETURN_READ = tuple(a for a in SECOND_RETURN if a.returned)  # what the reader gives of it
SECOND_RETURN_WRITTEN = tuple(a for a in SECOND_RETURN if a.stage != "codec")  # what a writer takes

# The ego's self-returns: only in the frames of a sensor whose ``ego_body`` is on ("drop" or "keep",
# docs/lidar.md); every other dataset's shards hold none (and read as they did), as SECOND_RETURN.
EGO_BODY: tuple[FrameArray, ...] = (
    FrameArray("self_return", "|b1", ("H", "W"), "", "sweep",
               "the ego's own body blocked the beam (its return removed, or kept as Semantic.EGO)",
               storage={3: STORED}),
)  # fmt: skip

BY_NAME: Mapping[str, FrameArray] = MappingProxyType({a.name: a for a in (*ARRAYS, *SECOND_RETURN, *EGO_BODY)})
FRAME = tuple(a for a in ARRAYS if a.stage == "frame")
SWEEP = tuple(a for a in ARRAYS if a.stage == "sweep")
LABELS = tuple(a for a in ARRAYS if a.stage == "labels")
CODEC = tuple(a for a in ARRAYS if a.stage == "codec")
SWEEP_NAMES = tuple(a.name for a in SWEEP)
LABEL_NAMES = tuple(a.name for a in LABELS)
SIGNAL_NAMES = tuple(a.name for a in LABELS if a.shape[0] == "S")  # the per-link labels (S rows)
READER_ARRAYS = tuple(a for a in ARRAYS if a.returned)  # what the reader gives, whatever the version
WRITER_ARRAYS = tuple(a for a in ARRAYS if a.stage != "codec")  # what a writer takes (codecs it makes itself)


def spec(name: str) -> FrameArray:
    """The entry of ``name``; a KeyError naming the known ones otherwise."""
    try:
        return BY_NAME[name]
    except KeyError:
        raise KeyError(f"{name!r} is not a frame array; known: {', '.join(BY_NAME)}") from None


def stored(version: int) -> tuple[FrameArray, ...]:
    """The arrays format ``version``'s shards store for every frame."""
    return tuple(a for a in ARRAYS if a.storage_in(version).kind == "stored")


def derived(version: int) -> dict[str, tuple[str, ...]]:
    """name -> the stored arrays it is computed from, for the arrays format ``version`` derives."""
    return {a.name: a.storage_in(version).sources for a in ARRAYS if a.storage_in(version).kind == "derived"}


def _lead_size(arrays: Mapping[str, np.ndarray], symbol: str) -> int | None:
    for a in LABELS:
        if a.shape[0] == symbol and a.name in arrays:
            array = np.asarray(arrays[a.name])
            return len(array) if array.ndim else -1
    return None


def frame_size(arrays: Mapping[str, np.ndarray]) -> int | None:
    """N of a frame's arrays: the length of its first per-actor label present (None without one, -1 if 0-d)."""
    return _lead_size(arrays, "N")


def signal_count(arrays: Mapping[str, np.ndarray]) -> int | None:
    """S of a frame's arrays: the length of its first per-link label present (None without one, -1 if 0-d)."""
    return _lead_size(arrays, "S")


def _check_schema() -> None:
    """What every entry must keep to (run at import: a wrong new entry fails at once)."""
    if len(BY_NAME) != len(ARRAYS) + len(SECOND_RETURN) + len(EGO_BODY):
        raise ValueError("frame array names must be distinct")
    versions = sorted({v for a in ARRAYS for v, _ in a.storage})
    for a in (*ARRAYS, *SECOND_RETURN, *EGO_BODY):
        lead = {"sweep": ("H", "W"), "labels": ("N",), "codec": ("H", "W")}.get(a.stage, ())
        if a.stage == "labels" and a.shape[:1] == ("S",):
            lead = ("S",)  # a per-link label (signal states), not a per-actor one
        if tuple(a.shape[: len(lead)]) != lead or (a.stage == "frame" and {"H", "W", "N", "S"} & set(a.shape)):
            raise ValueError(f"{a.name}: a {a.stage} array's shape starts with {lead or 'no symbol'}: {a.shape}")
        if a.stage == "codec" and a.returned:
            raise ValueError(f"{a.name}: a codec array is never returned by the reader")
        for v in versions:
            for source in a.storage_in(v).sources:
                if source not in BY_NAME or BY_NAME[source].storage_in(v).kind != "stored":
                    raise ValueError(f"{a.name}: v{v} derives it from {source}, which v{v} does not store")


_check_schema()


# -- the labels of one frame ---------------------------------------------------------------------------------

_LABELS_DOC = """The labels of one frame, in the sensor frame at the sweep's end: N labelled actors and S
signalised links (``len()`` is N).

One field per ``labels`` entry of simlidar.schema (name, shape, dtype, unit, meaning):

{fields}

The class is generated from those entries (``dataclasses.make_dataclass``), not written out: a new
label is then one schema entry plus the code that computes it, and this class, the writer's
checks, the reader, ``validate`` and the model's contract cannot disagree about it. The price: static
type checkers do not see the fields (the project runs none; this docstring and ``help()`` list them).

Arrays are held as given, never converted: the dtypes above are what a dataset stores and what the
writer checks (the model's augmentation, say, carries float64 trajectories); ``problems()`` names
any array that differs. ``arrays()``: name -> array in schema order; ``empty()``: N = 0.
"""


def _arrays(self) -> dict[str, np.ndarray]:
    """The label arrays by schema name, in schema order (what a frame's arrays hold of the labels)."""
    return {name: getattr(self, name) for name in LABEL_NAMES}


def _empty(cls):
    """No actor and no signal: every label with N = S = 0, the schema's dtypes and shapes."""
    return cls(**{a.name: a.zeros(None, None, 0, 0) for a in LABELS})


def _from_arrays(cls, arrays: Mapping[str, np.ndarray]):
    """The labels among a frame's arrays (other names are ignored); a KeyError names a missing one."""
    missing = [name for name in LABEL_NAMES if name not in arrays]
    if missing:
        raise KeyError(f"no label array {', '.join(missing)}")
    return cls(**{name: arrays[name] for name in LABEL_NAMES})


def _problems(self) -> list[str]:
    """'name: what is wrong' for each label whose dtype or shape is not the schema's (for this N and S)."""
    arrays = self.arrays()
    n, s = frame_size(arrays), signal_count(arrays)
    return [f"{a.name}: {why}" for a in LABELS if (why := a.check(getattr(self, a.name), None, None, n, s))]


def _len(self) -> int:
    return len(getattr(self, LABEL_NAMES[0]))


def _make_frame_labels() -> type:
    namespace = {
        "arrays": _arrays,
        "empty": classmethod(_empty),
        "from_arrays": classmethod(_from_arrays),
        "problems": _problems,
        "__len__": _len,
    }
    fields = [(a.name, np.ndarray) for a in LABELS]
    cls = dataclasses.make_dataclass("FrameLabels", fields, namespace=namespace, frozen=True, eq=False)
    cls.__module__ = __name__  # so that pickle finds it here (DataLoader workers)
    cls.__doc__ = _LABELS_DOC.format(fields="\n".join("    " + a.describe() for a in LABELS))
    return cls


FrameLabels = _make_frame_labels()


class LabelAccess:
    """For a frame record with a ``labels`` field (a FrameLabels): each label as a read-only attribute of
    the frame (``frame.boxes`` is ``frame.labels.boxes``), and ``len(frame)`` = N.

    The properties are made from the schema's label names, so a new label reads as ``frame.<name>`` too.
    """

    __slots__ = ()

    def __len__(self) -> int:
        return len(self.labels)


for _a in LABELS:
    setattr(LabelAccess, _a.name, property(attrgetter(f"labels.{_a.name}"), doc=_a.describe()))
del _a
