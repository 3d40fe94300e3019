"""`simlidar view`: one sequence of a dataset in the rerun 3D viewer, or in a .rrd file (docs/viewer.md).

rerun-sdk is the optional extra ``viewer``; nothing here imports it until a recording is made.
"""

from __future__ import annotations

from .stream import ENTITIES, TIMELINES, log_sequence, new_recording, require_rerun, saved_recording

__all__ = ["ENTITIES", "TIMELINES", "log_sequence", "new_recording", "require_rerun", "saved_recording"]
