"""``simlidar export --format nuscenes``: a nuScenes-style release the official devkit opens (docs/export.md).

    NDIR/<version>/*.json                 the 13 tables (scene, sample, sample_data, ego_pose, ...)
    NDIR/samples/LIDAR_TOP/*.pcd.bin      float32 x, y, z, intensity (0..255), ring per return
    NDIR/maps/<token>.png                 the semantic prior (drivable area and sidewalks), 0.1 m/px
    NDIR/simlidar-export.json             which dataset frame each sample is

Every frame is a key-frame sample; a sequence is a scene (with its own log); a track within a
sequence is an instance. Tokens hash the dataset's identity with what the record is, so the
same dataset always exports to the same bytes.
"""

from __future__ import annotations

import hashlib
import itertools
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from ..classes import Semantic
from ..dataset import Dataset
from ..errors import InputError
from ..geometry import invert, transform_boxes, transform_vectors, wrap_angle
from ..world.areas import AreaBit
from ._frames import ExportFrame, dataset_identity, frame_locations, map_types, read_frames
from ._geometry import quaternions_from_rotations, yaw_quaternions
from ._output import ExportResult, output_dir, write_json
from ._tokens import token

__all__ = ["CATEGORY_BY_CLASS", "CATEGORY_BY_TYPE", "DEFAULT_VERSION", "SENSOR_FROM_LIDAR_TOP", "export_nuscenes"]

DEFAULT_VERSION = "v1.0-simlidar"
CHANNEL = "LIDAR_TOP"

# nuScenes' 23 object categories (names as the devkit and its detection eval know them).
CATEGORIES: tuple[tuple[str, str], ...] = (
    ("human.pedestrian.adult", "Adult pedestrian."),
    ("human.pedestrian.child", "Child pedestrian."),
    ("human.pedestrian.wheelchair", "Person in a wheelchair."),
    ("human.pedestrian.stroller", "Stroller."),
    ("human.pedestrian.personal_mobility", "Person on a small personal mobility device."),
    ("human.pedestrian.police_officer", "Police officer."),
    ("human.pedestrian.construction_worker", "Construction worker."),
    ("animal", "Animal."),
    ("vehicle.car", "Passenger car, van, SUV."),
    ("vehicle.motorcycle", "Motorcycle, moped or scooter."),
    ("vehicle.bicycle", "Bicycle."),
    ("vehicle.bus.bendy", "Articulated bus."),
    ("vehicle.bus.rigid", "Rigid bus."),
    ("vehicle.truck", "Truck."),
    ("vehicle.construction", "Construction vehicle."),
    ("vehicle.emergency.ambulance", "Ambulance."),
    ("vehicle.emergency.police", "Police vehicle."),
    ("vehicle.trailer", "Trailer."),
    ("movable_object.barrier", "Barrier."),
    ("movable_object.trafficcone", "Traffic cone."),
    ("movable_object.pushable_pullable", "Pushable or pullable object."),
    ("movable_object.debris", "Debris."),
    ("static_object.bicycle_rack", "Bicycle rack."),
)

# SUMO vType name -> category; other vTypes fall back on their class.
CATEGORY_BY_TYPE: dict[str, str] = {
    "car": "vehicle.car",
    "passenger": "vehicle.car",
    "taxi": "vehicle.car",
    "van": "vehicle.car",  # nuScenes counts vans as cars
    "delivery": "vehicle.car",
    "truck": "vehicle.truck",
    "trailer": "vehicle.trailer",
    "bus": "vehicle.bus.rigid",
    "coach": "vehicle.bus.rigid",
    "emergency": "vehicle.emergency.ambulance",
    "police": "vehicle.emergency.police",
    "motorcycle": "vehicle.motorcycle",
    "moped": "vehicle.motorcycle",
    "scooter": "vehicle.motorcycle",
    "bicycle": "vehicle.bicycle",
    "pedestrian": "human.pedestrian.adult",
    "child": "human.pedestrian.child",
    "wheelchair": "human.pedestrian.wheelchair",
}
CATEGORY_BY_CLASS: dict[int, str] = {
    Semantic.VEHICLE: "vehicle.car",
    Semantic.PEDESTRIAN: "human.pedestrian.adult",
    Semantic.BICYCLE: "vehicle.bicycle",
}

ATTRIBUTES: tuple[tuple[str, str], ...] = (
    ("vehicle.moving", "Vehicle is moving."),
    ("vehicle.stopped", "Vehicle is stationary for now; it moves elsewhere in its scene."),
    ("vehicle.parked", "Vehicle is stationary throughout its scene."),
    ("cycle.with_rider", "There is a rider on the bicycle or motorcycle."),
    ("cycle.without_rider", "There is no rider on the bicycle or motorcycle."),
    ("pedestrian.moving", "The pedestrian is moving."),
    ("pedestrian.standing", "The pedestrian is standing."),
    ("pedestrian.sitting_lying_down", "The pedestrian is sitting or lying down."),
)
VEHICLE_MOVING_SPEED = 0.5  # m/s over ground: slower is stopped (or parked, if the whole track is)
PEDESTRIAN_MOVING_SPEED = 0.3

# nuScenes' own visibility tokens "1".."4" (code filters on them), here from the LiDAR estimate.
VISIBILITY: tuple[tuple[str, str, str, float], ...] = (
    ("1", "v0-40", "visibility of whole object is between 0 and 40%", 0.0),
    ("2", "v40-60", "visibility of whole object is between 40 and 60%", 0.4),
    ("3", "v60-80", "visibility of whole object is between 60 and 80%", 0.6),
    ("4", "v80-100", "visibility of whole object is between 80 and 100%", 0.8),
)

# nuScenes' LIDAR_TOP axes (x right, y forward, z up) -> this package's sensor axes (x forward, y left).
SENSOR_FROM_LIDAR_TOP = np.array([[0.0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])

MAP_RESOLUTION = 0.1  # m per pixel: the devkit reads every mask at this native resolution
MAP_MARGIN = 60.0  # m beyond the network, so the devkit's ego-centric crop never runs off the top or right
MAP_MAX_PIXELS = 400_000_000  # 2 x 2 km


def _pose_record(tok: str, pose: np.ndarray, timestamp: int | None = None) -> dict:
    rec = {
        "token": tok,
        "translation": pose[:3, 3].tolist(),
        "rotation": quaternions_from_rotations(pose[:3, :3]).tolist(),
    }
    if timestamp is not None:
        rec["timestamp"] = timestamp
    return rec


def _point_file(frame: ExportFrame) -> np.ndarray:
    """(M, 5) float32 x, y, z (LIDAR_TOP axes), intensity 0..255 (whole numbers, as nuScenes), ring."""
    out = np.empty((len(frame.points), 5), np.float32)
    out[:, :3] = frame.points @ SENSOR_FROM_LIDAR_TOP[:3, :3].astype(np.float32)  # p_top = R^T p, row-wise; exact
    out[:, 3] = np.rint(np.clip(frame.intensity, 0.0, 1.0) * 255.0)
    out[:, 4] = frame.ring
    return out


def _visibility_tokens(visibility: np.ndarray) -> np.ndarray:
    lower = np.array([v[3] for v in VISIBILITY])
    return np.array([v[0] for v in VISIBILITY])[np.searchsorted(lower, visibility, side="right") - 1]


def _semantic_prior(layers) -> np.ndarray:
    """(H, W) uint8 mask, 255 on drivable area, crossings and sidewalks; pixel (row, col) is global
    (col + 0.5, H - row - 0.5) * 0.1 m, as the devkit's MapMask reads it (origin at the bottom left)."""
    g = layers.grid
    ny, nx = layers.areas.shape
    x_max = g.origin[0] + nx * g.resolution + MAP_MARGIN
    y_max = g.origin[1] + ny * g.resolution + MAP_MARGIN
    w = max(1, int(np.ceil(x_max / MAP_RESOLUTION)))
    h = max(1, int(np.ceil(y_max / MAP_RESOLUTION)))
    if w * h > MAP_MAX_PIXELS:  # a huge network: keep its corner nearest the origin (docs/export.md)
        side = int(np.sqrt(MAP_MAX_PIXELS))
        w, h = min(w, side), min(h, side)
    ix = np.floor(((np.arange(w) + 0.5) * MAP_RESOLUTION - g.origin[0]) / g.resolution).astype(np.int64)
    iy = np.floor(((h - np.arange(h) - 0.5) * MAP_RESOLUTION - g.origin[1]) / g.resolution).astype(np.int64)
    # A lookup on the source raster with one extra empty row and column for "off the raster", so the
    # (H, W) mask is the only full-size array made.
    bits = int(AreaBit.DRIVABLE | AreaBit.SIDEWALK | AreaBit.CROSSING)
    lut = np.zeros((ny + 1, nx + 1), np.uint8)
    lut[:ny, :nx] = np.where((layers.areas & bits) != 0, 255, 0)
    ix = np.where((ix >= 0) & (ix < nx), ix, nx)
    iy = np.where((iy >= 0) & (iy < ny), iy, ny)
    return lut[iy[:, None], ix[None, :]]


def _write_png(path: Path, mask: np.ndarray) -> None:
    from PIL import Image

    Image.fromarray(mask).save(path, format="PNG", compress_level=6)  # no time chunk: same bytes


class _Writer:
    """The tables, filled frame by frame, linked once every frame is in."""

    def __init__(self, dataset: Dataset, root: Path, version: str):
        self.ds = dataset
        self.root = root
        self.version = version
        self.id = dataset_identity(dataset.manifest)
        m = dataset.manifest
        self.scenario = str(m.get("scenario", {}).get("name", "simlidar"))
        self.seed = m.get("seed")
        self.sensor_from_ego = {}  # per sequence: a mixture may draw each one's mount height
        self.samples: dict[int, list[dict]] = {}  # per sequence, in order
        self.sample_data: dict[int, list[dict]] = {}
        self.ego_poses: list[dict] = []
        self.ann_parts: list[dict[str, np.ndarray]] = []
        self.frames_index: list[dict] = []
        (root / "samples" / CHANNEL).mkdir(parents=True)
        self.sensor_token = token("nuscenes", "sensor", CHANNEL)
        self.calib_token = token(self.id, "calibrated_sensor", CHANNEL)

    def tok(self, *parts: object) -> str:
        return token(self.id, *parts)

    def calib_token_of(self, seq: int) -> str:
        """One calibrated_sensor for the dataset, or one per sequence where their mounts differ."""
        return token(self.id, "calibrated_sensor", CHANNEL, seq) if self.ds.mounts_vary else self.calib_token

    def scene_name(self, seq: int) -> str:
        return f"scene-{seq:04d}"

    def add(self, f: ExportFrame) -> None:
        ts = round(f.timestamp * 1e6)  # us from the scenario's start (docs/export.md)
        sample_tok = self.tok("sample", f.sequence, f.index_in_sequence)
        sd_tok = self.tok("sample_data", CHANNEL, f.sequence, f.index_in_sequence)
        filename = f"samples/{CHANNEL}/{self.scene_name(f.sequence)}__{CHANNEL}__{ts}.pcd.bin"
        (self.root / filename).write_bytes(_point_file(f).tobytes())
        self.samples.setdefault(f.sequence, []).append(
            {"token": sample_tok, "timestamp": ts, "scene_token": self.tok("scene", f.sequence), "prev": "", "next": ""}
        )
        self.sample_data.setdefault(f.sequence, []).append(
            {
                "token": sd_tok,
                "sample_token": sample_tok,
                "ego_pose_token": sd_tok,  # nuScenes shares the token between a sample_data and its pose
                "calibrated_sensor_token": self.calib_token_of(f.sequence),
                "filename": filename,
                "fileformat": "pcd",
                "width": 0,
                "height": 0,
                "timestamp": ts,
                "is_key_frame": True,
                "prev": "",
                "next": "",
            }
        )
        if f.sequence not in self.sensor_from_ego:
            self.sensor_from_ego[f.sequence] = invert(self.ds.mount(f.sequence))
        self.ego_poses.append(_pose_record(sd_tok, f.ego_pose @ self.sensor_from_ego[f.sequence], ts))
        world = transform_boxes(f.label_pose, f.boxes)  # upright in the world (docs/export.md)
        n = len(f.boxes)
        self.ann_parts.append(
            {
                "sequence": np.full(n, f.sequence),
                "frame": np.full(n, f.index_in_sequence),
                "track": np.asarray(f.track_ids, np.int64),
                "category": map_types(f.types, f.classes, CATEGORY_BY_TYPE, CATEGORY_BY_CLASS, "vehicle.car"),
                "translation": world[:, :3],
                "size": world[:, [4, 3, 5]],  # nuScenes: width, length, height
                "rotation": yaw_quaternions(wrap_angle(world[:, 6])),
                "velocity": transform_vectors(f.label_pose, f.velocities),
                "num_lidar_pts": np.asarray(f.num_points, np.int64),
                "visibility": _visibility_tokens(f.visibility),
            }
        )
        self.frames_index.append(
            {"index": f.index, "sequence": f.sequence, "frame": f.index_in_sequence, "sample_token": sample_tok}
        )

    # -- linking and writing -------------------------------------------------------------------------------------

    def _annotations(self) -> tuple[list[dict], list[dict], dict[str, str]]:
        if not self.ann_parts:
            return [], [], {name: token("nuscenes", "category", name) for name, _ in CATEGORIES}
        a = {k: np.concatenate([p[k] for p in self.ann_parts]) for k in self.ann_parts[0]}
        count = len(a["track"])
        keys = zip(a["sequence"], a["frame"], a["track"], strict=True)
        toks = [self.tok("sample_annotation", s, k, t) for s, k, t in keys]
        # Links along each instance: sort by (sequence, track, frame) and pair neighbours.
        order = np.lexsort((a["frame"], a["track"], a["sequence"]))
        seq_sorted, track_sorted = a["sequence"][order], a["track"][order]
        same = (seq_sorted[1:] == seq_sorted[:-1]) & (track_sorted[1:] == track_sorted[:-1])
        prev = np.full(count, -1)
        nxt = np.full(count, -1)
        prev[order[1:][same]] = order[:-1][same]
        nxt[order[:-1][same]] = order[1:][same]
        # Instances: one per (sequence, track); the group ids follow the sort order.
        group_sorted = np.concatenate([[0], np.cumsum(~same)])
        group = np.empty(count, np.int64)
        group[order] = group_sorted
        speed = np.hypot(a["velocity"][:, 0], a["velocity"][:, 1])
        track_max_speed = np.zeros(group_sorted[-1] + 1)
        np.maximum.at(track_max_speed, group, speed)
        attrs = self._attributes(a["category"], speed, track_max_speed[group])
        categories: dict[str, str] = {name: token("nuscenes", "category", name) for name, _ in CATEGORIES}
        inst_tok = [self.tok("instance", s, t) for s, t in zip(a["sequence"], a["track"], strict=True)]
        records = []
        for i in range(count):
            records.append(
                {
                    "token": toks[i],
                    "sample_token": self.tok("sample", a["sequence"][i], a["frame"][i]),
                    "instance_token": inst_tok[i],
                    "visibility_token": str(a["visibility"][i]),
                    "attribute_tokens": attrs[i],
                    "translation": a["translation"][i].tolist(),
                    "size": a["size"][i].tolist(),
                    "rotation": a["rotation"][i].tolist(),
                    "velocity": a["velocity"][i].tolist(),  # extra: the exact ground truth, m/s, global axes
                    "num_lidar_pts": int(a["num_lidar_pts"][i]),
                    "num_radar_pts": 0,
                    "prev": toks[prev[i]] if prev[i] >= 0 else "",
                    "next": toks[nxt[i]] if nxt[i] >= 0 else "",
                }
            )
        starts = order[np.concatenate([[True], ~same])]
        ends = order[np.concatenate([~same, [True]])]
        sizes = np.diff(np.concatenate([np.flatnonzero(np.concatenate([[True], ~same])), [count]]))
        instances = [
            {
                "token": inst_tok[s],
                "category_token": categories[str(a["category"][s])],
                "nbr_annotations": int(n),
                "first_annotation_token": toks[s],
                "last_annotation_token": toks[e],
            }
            for s, e, n in zip(starts, ends, sizes, strict=True)
        ]
        return records, instances, categories

    def _attributes(self, category: np.ndarray, speed: np.ndarray, track_max: np.ndarray) -> list[list[str]]:
        t = {name: [token("nuscenes", "attribute", name)] for name, _ in ATTRIBUTES}
        cycle = np.isin(category, ["vehicle.bicycle", "vehicle.motorcycle"])
        vehicle = np.char.startswith(category, "vehicle.") & ~cycle
        person = np.char.startswith(category, "human.pedestrian.")
        out: list[list[str]] = [[] for _ in range(len(category))]
        for i in np.flatnonzero(cycle):
            out[i] = t["cycle.with_rider"]  # SUMO's bicycles and motorcycles always carry their rider
        for i in np.flatnonzero(vehicle):
            if speed[i] >= VEHICLE_MOVING_SPEED:
                out[i] = t["vehicle.moving"]
            else:
                out[i] = t["vehicle.parked" if track_max[i] < VEHICLE_MOVING_SPEED else "vehicle.stopped"]
        for i in np.flatnonzero(person):
            out[i] = t["pedestrian.moving" if speed[i] >= PEDESTRIAN_MOVING_SPEED else "pedestrian.standing"]
        return out

    def _maps_and_logs(self, sequences: list[int]) -> tuple[list[dict], list[dict]]:
        (self.root / "maps").mkdir()
        logs, maps, by_key = [], [], {}
        for seq in sequences:
            log_tok = self.tok("log", seq)
            logs.append(
                {
                    "token": log_tok,
                    "logfile": f"{self.scenario}-seed{self.seed}-seq{seq:04d}",
                    "vehicle": "simlidar-ego",
                    "date_captured": "1970-01-01",  # timestamps count from the scenario's start
                    "location": self.scenario,
                }
            )
            layers = self.ds.map(seq)
            g = layers.grid
            # Sequences of one network share one mask file.
            key = token("map", *g.origin, g.resolution, *layers.areas.shape, _digest(layers.areas))
            if key not in by_key:
                map_tok = self.tok("map", key)
                filename = f"maps/{map_tok}.png"
                _write_png(self.root / filename, _semantic_prior(layers))
                by_key[key] = {"token": map_tok, "log_tokens": [], "category": "semantic_prior", "filename": filename}
                maps.append(by_key[key])
            by_key[key]["log_tokens"].append(log_tok)
        return maps, logs

    def finish(self) -> tuple[int, int]:
        sequences = sorted(self.samples)
        scenes = []
        for seq in sequences:
            for rows in (self.samples[seq], self.sample_data[seq]):
                for a, b in itertools.pairwise(rows):
                    a["next"], b["prev"] = b["token"], a["token"]
            samples = self.samples[seq]
            desc = f"simlidar {self.scenario}, seed {self.seed}, sequence {seq}"
            scenes.append(
                {
                    "token": self.tok("scene", seq),
                    "log_token": self.tok("log", seq),
                    "nbr_samples": len(samples),
                    "first_sample_token": samples[0]["token"],
                    "last_sample_token": samples[-1]["token"],
                    "name": self.scene_name(seq),
                    "description": desc,
                }
            )
        annotations, instances, categories = self._annotations()
        maps, logs = self._maps_and_logs(sequences)
        calibrated = []
        mounts = [(self.calib_token, self.ds.sensor.mount)]
        if self.ds.mounts_vary:
            mounts = [(self.calib_token_of(seq), self.ds.mount(seq)) for seq in sequences]
        for tok, mount in mounts:
            record = _pose_record(tok, mount @ SENSOR_FROM_LIDAR_TOP)
            record.update({"sensor_token": self.sensor_token, "camera_intrinsic": []})
            calibrated.append(record)
        tables = {
            "category": [{"token": categories[n], "name": n, "description": d} for n, d in CATEGORIES],
            "attribute": [
                {"token": token("nuscenes", "attribute", n), "name": n, "description": d} for n, d in ATTRIBUTES
            ],
            "visibility": [{"token": t, "level": level, "description": d} for t, level, d, _ in VISIBILITY],
            "sensor": [{"token": self.sensor_token, "channel": CHANNEL, "modality": "lidar"}],
            "calibrated_sensor": calibrated,
            "ego_pose": self.ego_poses,
            "log": logs,
            "scene": scenes,
            "sample": [r for seq in sequences for r in self.samples[seq]],
            "sample_data": [r for seq in sequences for r in self.sample_data[seq]],
            "sample_annotation": annotations,
            "instance": instances,
            "map": maps,
        }
        table_dir = self.root / self.version
        table_dir.mkdir()
        for name, records in tables.items():
            write_json(table_dir / f"{name}.json", records)
        write_json(
            self.root / "simlidar-export.json",
            {
                "format": "nuscenes",
                "version": self.version,
                "dataset": self.id,
                "scenario": self.scenario,
                "seed": self.seed,
                "frames": self.frames_index,
            },
        )
        return len(annotations), len(scenes)


def _digest(array: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(array).tobytes()).hexdigest()


def check_version(version: str) -> None:
    if not version or version in (".", "..", "maps", "samples", "sweeps") or "/" in version or "\\" in version:
        raise InputError(f"--version {version!r}: expected a plain directory name such as {DEFAULT_VERSION}")


def export_nuscenes(
    dataset: Dataset,
    out: str | Path,
    version: str = DEFAULT_VERSION,
    force: bool = False,
    frames: Sequence[int] | None = None,
    progress: Callable[[int], None] | None = None,
) -> ExportResult:
    """Write ``dataset`` (all frames, or the dataset indices ``frames``) as a nuScenes release in ``out``.

    ``out`` must not exist unless ``force``; it is written beside and renamed into place when whole.
    """
    check_version(version)
    locations = frame_locations(dataset, frames)
    with output_dir(out, dataset.path, force) as root:
        writer = _Writer(dataset, root, version)
        for frame in read_frames(dataset, locations):
            writer.add(frame)
            if progress is not None:
                progress(1)
        boxes, scenes = writer.finish()
    return ExportResult(Path(out), len(locations), boxes, scenes)
