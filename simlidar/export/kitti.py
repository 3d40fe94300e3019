"""``simlidar export --format kitti``: the KITTI 3D-object layout (docs/export.md).

    NDIR/training/velodyne/%06d.bin     float32 x, y, z, reflectance (0..1) per return, sensor frame
    NDIR/training/label_2/%06d.txt      one line per box, KITTI's 15 fields, boxes in the (level) camera frame
    NDIR/training/calib/%06d.txt        P0..P3, R0_rect, Tr_velo_to_cam, Tr_imu_to_velo
    NDIR/ImageSets/train.txt            every frame id
    NDIR/simlidar-export.json           which dataset frame each id is

There is no camera: a virtual one sits at the LiDAR's origin looking forward (KITTI's image size
and intrinsics), so labels follow KITTI's geometry exactly and the 2D boxes are the 3D boxes'
projections. image_2 is not written. The camera is level, as KITTI's rectified camera is: a sensor
mounted off level has its roll and pitch in Tr_velo_to_cam, and the boxes (upright in the level
frame, docs/conventions.md) are upright in the camera frame.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from ..classes import Semantic
from ..dataset import Dataset
from ..geometry import box_corners, invert, wrap_angle
from ._frames import ExportFrame, dataset_identity, frame_locations, map_types, read_frames
from ._output import ExportResult, output_dir, write_json

__all__ = [
    "CAM_FROM_VELO",
    "IMAGE_SIZE",
    "KITTI_TYPES",
    "P2",
    "TYPE_BY_CLASS",
    "TYPE_BY_TYPE",
    "export_kitti",
    "labels_from_boxes",
]

KITTI_TYPES = ("Car", "Van", "Truck", "Pedestrian", "Person_sitting", "Cyclist", "Tram", "Misc")

TYPE_BY_TYPE: dict[str, str] = {
    "car": "Car",
    "passenger": "Car",
    "taxi": "Car",
    "van": "Van",
    "delivery": "Van",
    "truck": "Truck",
    "trailer": "Truck",
    "bus": "Truck",  # KITTI has no bus; Truck is its large road vehicle (Tram runs on rails)
    "coach": "Truck",
    "tram": "Tram",
    "bicycle": "Cyclist",
    "motorcycle": "Cyclist",
    "moped": "Cyclist",
    "scooter": "Cyclist",
    "pedestrian": "Pedestrian",
}
TYPE_BY_CLASS: dict[int, str] = {
    Semantic.VEHICLE: "Car",
    Semantic.PEDESTRIAN: "Pedestrian",
    Semantic.BICYCLE: "Cyclist",
}

# The virtual camera: KITTI's image size and P2 intrinsics (focal length, principal point), at the
# LiDAR's origin: camera x = -velo y (right), y = -velo z (down), z = velo x (forward).
IMAGE_SIZE = (1242, 375)  # width, height
_K = np.array([[721.5377, 0.0, 609.5593], [0.0, 721.5377, 172.854], [0.0, 0.0, 1.0]])
P2 = np.hstack([_K, np.zeros((3, 1))])
R0_RECT = np.eye(3)
CAM_FROM_VELO = np.array([[0.0, -1, 0, 0], [0, 0, -1, 0], [1, 0, 0, 0], [0, 0, 0, 1]])
_NEAR = 0.1  # m: corners nearer the camera plane than this are clipped away before projecting

# KITTI's occlusion states from the LiDAR visibility estimate: 0 fully visible, 1 partly, 2 largely.
_OCCLUDED_BELOW = (0.8, 0.4)

# Box edges as corner pairs (box_corners' order: bottom face, then top face).
_EDGES = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4], [0, 4], [1, 5], [2, 6], [3, 7]])


def calib_text(mount: np.ndarray, level: np.ndarray | None = None) -> str:
    """A KITTI calib file. The "IMU" is the vehicle frame: Tr_imu_to_velo = inverse of the sensor mount;
    Tr_velo_to_cam = the camera axes times ``level`` (level <- sensor; None or the identity: a level mount)."""

    def row(name: str, m: np.ndarray) -> str:
        return f"{name}: " + " ".join(f"{v:.12e}" for v in np.asarray(m, np.float64).ravel() + 0.0) + "\n"

    lines = [row(f"P{i}", P2) for i in range(4)]  # one virtual camera: P0..P3 alike
    lines.append(row("R0_rect", R0_RECT))
    tilted = level is not None and not np.array_equal(level, np.eye(4))
    lines.append(row("Tr_velo_to_cam", (CAM_FROM_VELO @ level if tilted else CAM_FROM_VELO)[:3]))
    lines.append(row("Tr_imu_to_velo", invert(mount)[:3]))
    return "".join(lines)


def _image_boxes(corners_cam: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(N, 4) left, top, right, bottom clipped to the image, and (N,) truncation, of boxes (N, 8, 3).

    The box is first cut by the plane z = _NEAR (its corners in front plus where its edges cross),
    so a box beside or partly behind the camera still projects to the right extent. Truncation is
    the fraction of that projection outside the image; a box wholly outside gets 0s and 1.
    """
    n = len(corners_cam)
    if n == 0:
        return np.zeros((0, 4)), np.zeros(0)
    a, b = corners_cam[:, _EDGES[:, 0]], corners_cam[:, _EDGES[:, 1]]  # (N, 12, 3)
    za, zb = a[..., 2], b[..., 2]
    crosses = (za - _NEAR) * (zb - _NEAR) < 0
    t = np.where(crosses, (_NEAR - za) / np.where(crosses, zb - za, 1.0), 0.0)
    cut = a + t[..., None] * (b - a)
    pts = np.concatenate([corners_cam, cut], axis=1)  # (N, 20, 3)
    keep = np.concatenate([corners_cam[..., 2] >= _NEAR, crosses], axis=1)
    uvw = pts @ P2[:, :3].T + P2[:, 3]
    z = np.where(keep, uvw[..., 2], 1.0)
    u, v = uvw[..., 0] / z, uvw[..., 1] / z
    lo_u, hi_u = np.where(keep, u, np.inf).min(1), np.where(keep, u, -np.inf).max(1)
    lo_v, hi_v = np.where(keep, v, np.inf).min(1), np.where(keep, v, -np.inf).max(1)
    w, h = IMAGE_SIZE
    full = np.stack([lo_u, lo_v, hi_u, hi_v], axis=1)
    clipped = np.clip(full, 0.0, [w - 1, h - 1, w - 1, h - 1])
    with np.errstate(invalid="ignore"):
        area_full = (full[:, 2] - full[:, 0]) * (full[:, 3] - full[:, 1])
        area_in = np.maximum(clipped[:, 2] - clipped[:, 0], 0) * np.maximum(clipped[:, 3] - clipped[:, 1], 0)
        seen = keep.any(1) & (area_in > 0) & (lo_u < w - 1) & (hi_u > 0) & (lo_v < h - 1) & (hi_v > 0)
        truncated = np.where(seen, 1.0 - area_in / np.where(seen, area_full, 1.0), 1.0)
    clipped[~seen] = 0.0
    return clipped, np.clip(truncated, 0.0, 1.0)


def labels_from_boxes(
    boxes: np.ndarray, kitti_types: np.ndarray, visibility: np.ndarray, num_points: np.ndarray
) -> list[str]:
    """KITTI label lines of label-frame boxes (N, 7): type truncated occluded alpha bbox(4) h w l x y z rotation_y.

    location is the bottom centre in the (rectified) camera frame; rotation_y is the heading about the
    camera's y (down) axis, 0 along camera x; alpha = rotation_y minus the viewing ray's angle.
    """
    if len(boxes) == 0:
        return []
    cam = R0_RECT @ CAM_FROM_VELO[:3, :3]
    bottom = boxes[:, :3] - np.array([0.0, 0.0, 1.0]) * boxes[:, 5:6] / 2.0
    loc = bottom @ cam.T + R0_RECT @ CAM_FROM_VELO[:3, 3]
    heading = np.stack([np.cos(boxes[:, 6]), np.sin(boxes[:, 6]), np.zeros(len(boxes))], axis=1) @ cam.T
    rotation_y = wrap_angle(np.arctan2(-heading[:, 2], heading[:, 0]))
    centre = boxes[:, :3] @ cam.T + R0_RECT @ CAM_FROM_VELO[:3, 3]
    alpha = wrap_angle(rotation_y - np.arctan2(centre[:, 0], centre[:, 2]))
    corners = box_corners(boxes) @ cam.T + R0_RECT @ CAM_FROM_VELO[:3, 3]
    bbox, truncated = _image_boxes(corners)
    occluded = np.where(visibility >= _OCCLUDED_BELOW[0], 0, np.where(visibility >= _OCCLUDED_BELOW[1], 1, 2))
    occluded[num_points == 0] = 2
    lines = []
    for i in range(len(boxes)):
        l, w, h = boxes[i, 3:6]
        lines.append(
            f"{kitti_types[i]} {truncated[i]:.2f} {occluded[i]:d} {alpha[i]:.4f} "
            f"{bbox[i, 0]:.2f} {bbox[i, 1]:.2f} {bbox[i, 2]:.2f} {bbox[i, 3]:.2f} "
            f"{h:.4f} {w:.4f} {l:.4f} {loc[i, 0]:.4f} {loc[i, 1]:.4f} {loc[i, 2]:.4f} {rotation_y[i]:.4f}\n"
        )
    return lines


def _velodyne(frame: ExportFrame) -> np.ndarray:
    out = np.empty((len(frame.points), 4), np.float32)
    out[:, :3] = frame.points
    out[:, 3] = np.clip(frame.intensity, 0.0, 1.0)
    return out


def export_kitti(
    dataset: Dataset,
    out: str | Path,
    force: bool = False,
    frames: Sequence[int] | None = None,
    progress: Callable[[int], None] | None = None,
) -> ExportResult:
    """Write ``dataset`` (all frames, or the dataset indices ``frames``) in KITTI's object layout in ``out``.

    Frame ids count 000000, 000001, ... in dataset order. ``out`` must not exist unless ``force``.
    """
    locations = frame_locations(dataset, frames)
    calibs: dict[int, str] = {}  # per sequence: a mixture may draw each one's mount height
    with output_dir(out, dataset.path, force) as root:
        dirs = {name: root / "training" / name for name in ("velodyne", "label_2", "calib")}
        for d in dirs.values():
            d.mkdir(parents=True)
        index, ids, boxes = [], [], 0
        for n, frame in enumerate(read_frames(dataset, locations)):
            fid = f"{n:06d}"
            (dirs["velodyne"] / f"{fid}.bin").write_bytes(_velodyne(frame).tobytes())
            types = map_types(frame.types, frame.classes, TYPE_BY_TYPE, TYPE_BY_CLASS, "Misc")
            lines = labels_from_boxes(frame.boxes, types, frame.visibility, np.asarray(frame.num_points))
            (dirs["label_2"] / f"{fid}.txt").write_text("".join(lines), encoding="ascii")
            calib = calibs.get(frame.sequence)
            if calib is None:
                calib = calibs[frame.sequence] = calib_text(dataset.mount(frame.sequence), dataset.level)
            (dirs["calib"] / f"{fid}.txt").write_text(calib, encoding="ascii")
            ids.append(fid)
            index.append(
                {
                    "id": fid,
                    "index": frame.index,
                    "sequence": frame.sequence,
                    "frame": frame.index_in_sequence,
                    "timestamp": frame.timestamp,
                    "track_ids": np.asarray(frame.track_ids).tolist(),  # one per label line, in order
                }
            )
            boxes += len(lines)
            if progress is not None:
                progress(1)
        (root / "ImageSets").mkdir()
        (root / "ImageSets" / "train.txt").write_text("".join(f"{i}\n" for i in ids), encoding="ascii")
        m = dataset.manifest
        write_json(
            root / "simlidar-export.json",
            {
                "format": "kitti",
                "dataset": dataset_identity(m),
                "scenario": m.get("scenario", {}).get("name"),
                "seed": m.get("seed"),
                "frames": index,
            },
        )
    scenes = len({loc[1] for loc in locations})
    return ExportResult(Path(out), len(locations), boxes, scenes)
