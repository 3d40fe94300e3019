"""On-disk cache of built worlds and map layers: plain ``.npz`` files, written atomically, never pickled.

A cache entry is keyed by everything that decides its content: the network file's bytes (sha256),
the builder's version and the build parameters (seed included). Any other change misses. A file
that cannot be read back (truncated, foreign, from a crashed writer) is a miss too, and is rebuilt.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Mapping
from pathlib import Path

from ..io import read_npz, write_npz_atomic  # kept here for the cache's users

__all__ = ["cache_key", "default_cache_dir", "read_npz", "write_npz_atomic"]


def default_cache_dir() -> Path:
    """``$SIMLIDAR_CACHE`` if set, else ``~/.cache/simlidar``."""
    env = os.environ.get("SIMLIDAR_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "simlidar"


def cache_key(kind: str, net_sha256: str, version: str, params: Mapping) -> str:
    """A hex key over the entry's kind, the network's sha256, the builder version and the parameters (JSON)."""
    blob = json.dumps({"kind": kind, "net": net_sha256, "version": version, "params": params}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()
