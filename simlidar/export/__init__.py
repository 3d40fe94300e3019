"""Export a dataset to other formats: a nuScenes-style release or KITTI's object layout (docs/export.md).

Both read through ``simlidar.dataset.open`` only and write their output beside the target, renaming
it into place when whole.
"""

from ._output import ExportResult
from .kitti import export_kitti
from .nuscenes import DEFAULT_VERSION, export_nuscenes

__all__ = ["DEFAULT_VERSION", "FORMATS", "ExportResult", "export_kitti", "export_nuscenes"]

FORMATS = ("nuscenes", "kitti")
