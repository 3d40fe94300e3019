"""Sequences as Ray tasks on a local Ray of 2 CPUs: the same bytes as a local run, killed workers,
failed sequences, resumption, and a file:// URL through the object-store path."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from simlidar.generate import GenerationError

pytest.importorskip("ray")

pytestmark = pytest.mark.xdist_group("ray")  # one xdist worker runs them all, on the module's one local Ray


def contents(root: Path) -> dict[str, bytes]:
    """Every file under ``root``, by relative path: what byte-identity compares."""
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_directory_output_is_byte_identical_to_a_local_run(local_ray, tmp_path, tiny_plan, world_cache, sensor_dataset):
    from simlidar.distributed import generate_on_ray

    out = tmp_path / "ds"
    frames: list[int] = []
    manifest = generate_on_ray(out, tiny_plan(), cache_dir=world_cache, progress=frames.append)
    assert contents(out) == contents(sensor_dataset)
    assert manifest == json.loads((out / "manifest.json").read_text())
    assert sum(frames) == 30  # each frame once
    again: list[int] = []
    assert generate_on_ray(out, tiny_plan(), cache_dir=world_cache, progress=again.append) == manifest
    assert sum(again) == 30


def test_url_output_keeps_finished_sequences_after_a_failure_and_resumes_to_the_same_bytes(
    local_ray, tmp_path, tiny_scenario, tiny_plan, world_cache, sensor_dataset, monkeypatch
):
    from simlidar import cli
    from simlidar.distributed import SequencesFailed, _driver, generate_on_ray
    from simlidar.distributed._output import open_output

    MAX_ATTEMPTS = 2  # of the driver's 3: every run is a fresh worker process (some 4 s), the logic is the same
    monkeypatch.setattr(_driver, "MAX_ATTEMPTS", MAX_ATTEMPTS)

    out = tmp_path / "bucket" / "ds"
    url = out.as_uri()  # file://: the object-store path (staging on the worker, then upload)
    fail = local_ray / "seq-0001.fail"
    fail.touch()  # every run of sequence 1 raises
    with pytest.raises(SequencesFailed, match=f"sequence 1: failed {MAX_ATTEMPTS} times; last: InjectedFault") as err:
        generate_on_ray(url, tiny_plan(), cache_dir=world_cache)
    assert set(err.value.failures) == {1}
    assert (out / "seq-0000" / "sequence.json").is_file() and not (out / "seq-0001").exists()
    assert not (out / "manifest.json").exists() and (out / "plan.json").exists()
    kept = {p: p.stat().st_mtime_ns for p in (out / "seq-0000").rglob("*") if p.name != "sequence.json"}

    fail.unlink()
    kill = local_ray / "seq-0001.kill"
    kill.touch()  # and this time its worker is SIGKILLed once, after its first shard: Ray re-runs the task,
    # which resumes from the shard in the worker's staging directory
    code = cli.main(
        ["generate", str(tiny_scenario), "--out", url, "--frames", "30", "--frames-per-sequence", "15",
         "--frames-per-shard", "10", "--cache", str(world_cache), "--ray", "--quiet"]
    )  # fmt: skip
    assert code == 0
    assert not kill.exists() and kill.with_suffix(".killed").exists(), "the fault should have fired"
    assert contents(out) == contents(sensor_dataset)
    assert {p: p.stat().st_mtime_ns for p in kept} == kept, "the finished sequence should not be written again"
    assert not open_output(url, tiny_plan()).staging().exists(), "the worker's staging should be cleaned up"


def test_url_holding_something_else_is_refused(local_ray, tmp_path, tiny_plan, sensor_dataset):
    import shutil

    from simlidar.distributed import generate_on_ray

    other = tmp_path / "other"
    shutil.copytree(sensor_dataset, other)
    with pytest.raises(GenerationError, match=r"holds a different dataset \(differs in: seed, sequences\)"):
        generate_on_ray(other.as_uri(), tiny_plan(seed=99))
    junk = tmp_path / "junk"
    junk.mkdir()
    (junk / "notes.txt").write_text("not a dataset")
    with pytest.raises(GenerationError, match=f"{junk.as_uri()} is not empty and holds no simlidar dataset"):
        generate_on_ray(junk.as_uri(), tiny_plan())
    assert contents(other) == contents(sensor_dataset)
    assert [p.name for p in junk.iterdir()] == ["notes.txt"]
    # A finished dataset at a URL is returned as it is, without any task.
    assert generate_on_ray(other.as_uri(), tiny_plan()) == json.loads((other / "manifest.json").read_text())
