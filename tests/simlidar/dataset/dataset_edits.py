"""Datasets changed on purpose for the tests: format-v1 and -v2 copies, a shard rewritten with its checksum."""

from __future__ import annotations

import hashlib
import json
import shutil
from collections.abc import Callable
from pathlib import Path

import numpy as np

import simlidar.dataset as dataset
from simlidar.dataset.format import STORED_ARRAYS, frame_member, shard_name
from simlidar.dataset.shardfile import ShardReader, ShardWriter
from simlidar.io import sha256_file
from simlidar.npzfile import NpzWriter


def rewrite_shard(root: Path, rel: str, change: Callable[[list[dict[str, np.ndarray]]], None]) -> Path:
    """Rewrite v2 shard ``rel`` of dataset ``root`` after ``change(frames)``, its manifest checksum updated."""
    shard = root / rel
    with ShardReader(shard) as reader:
        frames = [reader.read(i, reader.names(i)) for i in range(len(reader))]
    change(frames)
    with shard.open("wb") as f:
        writer = ShardWriter(f)
        for arrays in frames:
            writer.add_frame(arrays)
        writer.close()
    manifest = json.loads((root / "manifest.json").read_text())
    manifest["files"][rel] = hashlib.sha256(shard.read_bytes()).hexdigest()
    (root / "manifest.json").write_text(json.dumps(manifest))
    return shard


def write_v1(src: Path, out: Path) -> Path:
    """A v1 copy of dataset ``src`` at ``out``, as simlidar 0.1's generate wrote it (a zip of .npy per shard)."""
    ds = dataset.open(src)
    shutil.copytree(src, out, ignore=shutil.ignore_patterns("*.blosc"))
    manifest = json.loads((out / "manifest.json").read_text())
    per_shard = manifest["frames_per_shard"]
    files = {k: v for k, v in manifest["files"].items() if not k.endswith(".blosc")}
    names = [spec.name for spec in STORED_ARRAYS[1]]  # v1 stored what its reader gave: no signals
    for s in range(ds.num_sequences):
        frames = ds.sequence_frames(s)
        for shard, a in enumerate(range(frames.start, frames.stop, per_shard)):
            rel = f"seq-{s:04d}/{shard_name(shard, 1)}"
            with (out / rel).open("wb") as f, NpzWriter(f) as npz:
                for slot, i in enumerate(range(a, min(a + per_shard, frames.stop))):
                    for name, value in ds.read(i, names).items():
                        npz.add(frame_member(slot, name), value)
            files[rel] = sha256_file(out / rel)
    manifest["version"] = 1
    manifest["sensor"].pop("ego_body", None)  # 0.1 had no ego body (nor shards with its mask)
    manifest["files"] = dict(sorted(files.items()))
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return out


def write_v2(src: Path, out: Path) -> Path:
    """A v2 copy of dataset ``src`` (v3) at ``out``, as generate wrote it before the signal labels: each
    shard without them, the manifest saying version 2."""
    shutil.copytree(src, out)
    v2 = {spec.name for spec in STORED_ARRAYS[2]}
    for shard in sorted(out.rglob("shard-*.blosc")):
        rewrite_shard(out, shard.relative_to(out).as_posix(), lambda frames: [_keep(f, v2) for f in frames])
    manifest = json.loads((out / "manifest.json").read_text())
    manifest["version"] = 2
    manifest["sensor"].pop("ego_body", None)  # v2 had no ego body (nor shards with its mask)
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")
    return out


def _keep(arrays: dict[str, np.ndarray], names: set[str]) -> None:
    for name in set(arrays) - names:
        del arrays[name]
