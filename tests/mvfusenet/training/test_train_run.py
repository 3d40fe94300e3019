"""`mvfusenet train` end to end on the tiny config: logs, checkpoints, exact resume, DDP, bad input."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from mvfusenet.checkpoint import load_checkpoint
from mvfusenet.training import TrainOptions, read_metrics, train

THREADS = 1 if os.environ.get("PYTEST_XDIST_WORKER") else 2  # one per xdist worker: the workers share the cores
# the tests of the `straight` run: on one xdist worker (--dist loadgroup), which trains it once
STRAIGHT = pytest.mark.xdist_group("train-straight")


@pytest.fixture(scope="module")
def cache(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("frame-cache")


def _options(sensor_dataset, ideal_dataset, out, cache, **changes) -> TrainOptions:
    base = dict(
        data=(sensor_dataset,), val=ideal_dataset, out=out, config="tiny", steps=6, batch_size=2,
        val_frames=4, checkpoint_every=2, workers=1, cache=cache, quiet=True, threads=THREADS,
    )  # fmt: skip
    return TrainOptions(**(base | changes))


def _state(path: Path) -> dict:
    ckpt = load_checkpoint(path)
    return {"model": ckpt.state_dict, "optimizer": ckpt.extra["optimizer"], "step": ckpt.step}


def _assert_equal_states(a: dict, b: dict) -> None:
    assert a["step"] == b["step"]
    assert a["model"].keys() == b["model"].keys()
    for k in a["model"]:
        assert torch.equal(a["model"][k], b["model"][k]), k
    for pa, pb in zip(a["optimizer"]["state"].values(), b["optimizer"]["state"].values(), strict=True):
        for k in pa:
            assert torch.equal(torch.as_tensor(pa[k]), torch.as_tensor(pb[k])), k


@pytest.fixture(scope="module")
def straight(sensor_dataset, ideal_dataset, cache, tmp_path_factory):
    out = tmp_path_factory.mktemp("straight") / "run"
    summary = train(_options(sensor_dataset, ideal_dataset, out, cache, keep_every=3))
    return out, summary


@STRAIGHT
def test_a_run_writes_its_logs_and_checkpoints(straight):
    out, summary = straight
    assert summary.step == 6 and not summary.interrupted
    assert {"last.pt", "best.pt", "metrics.csv", "options.json", "tensorboard"} <= {p.name for p in out.iterdir()}
    assert any(p.name.startswith("events.out.tfevents") for p in (out / "tensorboard").iterdir())
    rows = read_metrics(out / "metrics.csv")
    names = {r["name"] for r in rows}
    for name in ("loss/total", "loss/classification", "loss/box", "loss/trajectory", "train/lr",
                 "train/grad_norm", "train/samples_per_s", "train/data_wait", "val/mean_ap"):  # fmt: skip
        assert name in names, name
    assert {r["phase"] for r in rows} == {"pretrain", "rroi"}
    # two phases: 20/26 of 6 steps without RROI, then the RROI model
    last = load_checkpoint(out / "last.pt")
    assert last.config.variant.rroi and last.extra["plan"]["total_steps"] == 6
    best = load_checkpoint(out / "best.pt")
    assert best.extra["best"]["metric"] == "val/mean_ap"
    torch.load(out / "last.pt", weights_only=True)
    # keep_every=3: the models of steps 3 and 6, the last one last.pt's
    kept = sorted(p.name for p in (out / "steps").iterdir())
    assert kept == ["step-000003.pt", "step-000006.pt"]
    six, three = load_checkpoint(out / "steps" / kept[1]), load_checkpoint(out / "steps" / kept[0])
    assert (three.step, six.step) == (3, 6) and not three.config.variant.rroi and six.config.variant.rroi
    assert all(torch.equal(six.state_dict[k], last.state_dict[k]) for k in last.state_dict)


@STRAIGHT
@pytest.mark.parametrize("stop", [2, 5])  # inside the first phase, and at the phase boundary
def test_interrupted_and_resumed_equals_uninterrupted(straight, sensor_dataset, ideal_dataset, cache, tmp_path, stop):
    out = tmp_path / "run"
    first = train(_options(sensor_dataset, ideal_dataset, out, cache, stop_after=stop))
    assert first.interrupted and first.step == stop
    again = train(_options(sensor_dataset, ideal_dataset, out, cache, resume=True))
    assert again.step == 6 and not again.interrupted
    _assert_equal_states(_state(out / "last.pt"), _state(straight[0] / "last.pt"))
    losses = [
        (r["step"], r["name"], r["value"]) for r in read_metrics(out / "metrics.csv") if r["name"].startswith("loss/")
    ]
    want = [
        (r["step"], r["name"], r["value"])
        for r in read_metrics(straight[0] / "metrics.csv")
        if r["name"].startswith("loss/")
    ]
    assert losses == want


def _cli(*args, env=None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mvfusenet.cli", *args], capture_output=True, text=True,
                          check=False, env=env)  # fmt: skip


def _train_args(sensor_dataset, ideal_dataset, out, cache, *more) -> list[str]:
    return [
        "train", "--data", str(sensor_dataset), "--val", str(ideal_dataset), "--out", str(out), "--config", "tiny",
        "--batch-size", "2", "--val-frames", "4", "--cache", str(cache), "--quiet", "--threads", "1", *more,
    ]  # fmt: skip


def test_ddp_on_two_cpu_processes_then_resumed_on_one(sensor_dataset, ideal_dataset, cache, tmp_path):
    out = tmp_path / "run"
    env = dict(os.environ, OMP_NUM_THREADS="1")
    args = _train_args(sensor_dataset, ideal_dataset, out, cache, "--steps", "6", "--workers", "0")
    cmd = [sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc-per-node", "2",
           "-m", "mvfusenet.cli", *args, "--stop-after", "3"]  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False, env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    rows = read_metrics(out / "metrics.csv")
    assert [r["name"] for r in rows if r["step"] == "1"].count("loss/total") == 1  # rank 0 alone writes
    assert load_checkpoint(out / "last.pt").step == 3
    proc = _cli(*args, "--resume", env=env)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert load_checkpoint(out / "last.pt").step == 6
    assert (out / "best.pt").is_file()


@pytest.fixture(scope="module")
def other_version(sensor_dataset, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("v2") / "ds"
    shutil.copytree(sensor_dataset, out)
    manifest = json.loads((out / "manifest.json").read_text())
    manifest["version"] = 99
    (out / "manifest.json").write_text(json.dumps(manifest))
    return out


@pytest.mark.parametrize(
    ("case", "message"),
    [
        ("version", "format version 99"),
        ("rows", "32 beams"),
        ("missing", "no such dataset"),
        ("empty", "manifest.json: missing"),
        ("exists", "--resume"),
        ("resume-nothing", "no last.pt"),
    ],
)
def test_bad_input_one_line_and_nothing_written(sensor_dataset, ideal_dataset, other_version, cache, tmp_path, case,
                                                message, mvf_cli):  # fmt: skip
    out = tmp_path / "run"
    data, more = sensor_dataset, ["--steps", "2"]
    if case == "version":
        data = other_version
    elif case == "rows":
        more += ["--config", "highres"]  # 64 rows, the dataset's sensor has 32
    elif case == "missing":
        data = tmp_path / "nope"
    elif case == "empty":
        data = tmp_path / "empty"
        data.mkdir()
    elif case == "exists":
        out.mkdir()
        (out / "metrics.csv").write_text("x")
    elif case == "resume-nothing":
        more += ["--resume"]
    args = _train_args(data, ideal_dataset, out, cache, *more)
    proc = mvf_cli(*args)
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("mvfusenet: error:") and message in lines[0], proc.stderr
    if case != "exists":
        assert not out.exists()


@STRAIGHT
def test_resume_with_other_options_is_refused(straight, sensor_dataset, ideal_dataset, cache, tmp_path, mvf_cli):
    out = tmp_path / "run"
    shutil.copytree(straight[0], out)
    proc = mvf_cli(*_train_args(sensor_dataset, ideal_dataset, out, cache, "--steps", "8", "--resume", "--lr", "0.01"))
    assert proc.returncode == 2
    assert "was started with other lr, steps" in proc.stderr and proc.stderr.count("\n") == 1
