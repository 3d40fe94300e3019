"""`mvfusenet robustness`: every model on every dataset, the condition read from each manifest, the
figures of a model with several runs as their mean and range, and what it refuses before any compute."""

from __future__ import annotations

import dataclasses
import json
import math
from types import SimpleNamespace

import pytest
import torch

from mvfusenet.checkpoint import save_checkpoint
from mvfusenet.config import RVSpec, get_config
from mvfusenet.data import uniform_elevation
from mvfusenet.model import MVFuseNet
from mvfusenet.studies.robustness import (
    Condition,
    Result,
    condition_of,
    parse_model,
    robustness_markdown,
    robustness_plot,
    run_robustness,
    summarise,
)
from simlidar.classes import Semantic
from simlidar.errors import UsageError

TINY = get_config("tiny")
HDL = {"name": "hdl32e"}


@pytest.fixture(scope="module")
def checkpoints(sensor_dataset, tmp_path_factory):
    """Three tiny models, untrained: initialisation seeds 0, 1, 2."""
    import simlidar.dataset

    elevation = simlidar.dataset.open(sensor_dataset).sensor.elevation
    root = tmp_path_factory.mktemp("robust")
    paths = []
    for seed in range(3):
        torch.manual_seed(seed)
        paths.append(root / f"model-{seed}.pt")
        save_checkpoint(paths[-1], MVFuseNet(TINY, elevation), step=seed)
    return paths


def test_condition_read_from_the_manifest():
    fog = condition_of({"weather": {"kind": "fog", "visibility_m": 100.0}, "weather_from": "--weather",
                        "effects": "sensor", "sensor": HDL})  # fmt: skip
    assert fog == Condition("fog", 100.0, "sensor", "hdl32e", "strongest", "off")
    assert fog.label == "fog, MOR 100 m"
    rain = condition_of({"weather": {"kind": "rain", "rate_mm_h": 25.0}, "sensor": HDL})
    assert rain.label == "rain, 25 mm/h"
    assert condition_of({"effects": "ideal", "sensor": HDL}).label == "clear; ideal"
    dual = {"name": "x", "returns": "dual", "footprint": "adaptive"}
    drawn = condition_of({"weather_from": "mixture", "sensor": dual})
    assert drawn.label == "weather drawn per sequence; dual returns; adaptive footprint"
    # clear first, fog from thin to thick, then rain and snow by rate
    conds = [condition_of({"weather": w, "sensor": HDL}) for w in (
        {"kind": "snow", "rate_mm_h": 1.0}, {"kind": "fog", "visibility_m": 50.0}, {"kind": "rain", "rate_mm_h": 5.0},
        {"kind": "fog", "visibility_m": 200.0}, {"kind": "clear"})]  # fmt: skip
    ordered = sorted(conds, key=Condition.sort_key)
    assert [c.label for c in ordered] == ["clear", "fog, MOR 200 m", "fog, MOR 50 m", "rain, 5 mm/h", "snow, 1 mm/h"]


def _evaluation(vehicle: float, pedestrian: float):
    """Just what ``headline`` reads of an Evaluation: each class's AP by threshold."""
    return SimpleNamespace(classes={Semantic.VEHICLE: SimpleNamespace(ap={0.5: vehicle}),
                                    Semantic.PEDESTRIAN: SimpleNamespace(ap={0.1: pedestrian})})  # fmt: skip


def test_summary_is_mean_and_range_over_runs_without_the_undefined():
    clear = Condition("clear", None, "sensor", "hdl32e", "strongest", "off")
    results = [Result("a", "a0.pt", "d", clear, _evaluation(10.0, math.nan)),
               Result("a", "a1.pt", "d", clear, _evaluation(30.0, 40.0)),
               Result("a", "a2.pt", "d", clear, _evaluation(20.0, math.nan)),
               Result("b", "b0.pt", "d", clear, _evaluation(5.0, math.nan))]  # fmt: skip
    s = summarise(results)
    assert s[("a", "d")]["vehicle AP@0.5"] == (20.0, 10.0, 30.0)
    assert s[("a", "d")]["pedestrian AP@0.1"] == (40.0, 40.0, 40.0)  # the runs with a value only
    assert all(math.isnan(v) for v in s[("b", "d")]["pedestrian AP@0.1"])
    table = robustness_markdown(results)
    assert "| clear (`d`) | 20.0 (10.0 to 30.0) | 5.0 |" in table  # vehicles: a's three runs, b's one
    assert "| clear (`d`) | 40.0 (40.0 to 40.0) | - |" in table  # pedestrians: b has no value


def test_every_model_on_every_dataset_agrees_with_eval(checkpoints, sensor_dataset, ideal_dataset, tmp_path, mvf_cli):
    out = tmp_path / "robust"
    a0, a1, b = (str(p) for p in checkpoints)
    proc = mvf_cli("robustness", "--model", f"a={a0}", "--model", f"a={a1}", "--model", f"b={b}",
                   "--data", str(ideal_dataset), "--data", str(sensor_dataset), "--out", str(out),
                   "--workers", "0", "--quiet")  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-2000:]
    payload = json.loads((out / "robustness.json").read_text())
    assert [m["name"] for m in payload["models"]] == ["a", "b"]
    assert payload["models"][0]["checkpoints"] == [a0, a1]
    # ordered by condition: exact geometry before the preset's effects
    assert [d["label"] for d in payload["datasets"]] == ["clear; ideal", "clear"]
    assert payload["datasets"][0]["condition"]["effects"] == "ideal"
    assert len(payload["results"]) == 6 and len(payload["summary"]) == 4
    assert (out / "robustness.png").stat().st_size > 0 and "**vehicle**" in (out / "robustness.md").read_text()
    # each result is what `mvfusenet eval` reports for the same checkpoint and dataset
    json_path = tmp_path / "eval.json"
    proc = mvf_cli("eval", "--data", str(sensor_dataset), "--checkpoint", a1, "--json", str(json_path),
                   "--workers", "0", "--quiet")  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-2000:]
    mine = next(r for r in payload["results"] if r["checkpoint"] == a1 and r["data"] == str(sensor_dataset))
    reference = json.loads(json_path.read_text())
    assert mine["metrics"]["classes"] == reference["classes"] and mine["metrics"]["frames"] == reference["frames"]
    summary = next(s for s in payload["summary"] if s["model"] == "a" and s["data"] == str(sensor_dataset))
    runs = [r["metrics"]["classes"]["vehicle"]["ap"]["0.5"] for r in payload["results"]
            if r["model"] == "a" and r["data"] == str(sensor_dataset)]  # fmt: skip
    stat = summary["ap"]["vehicle AP@0.5"]
    if stat is not None:  # untrained models may find nothing: then every run is null
        assert stat["min"] == pytest.approx(min(runs), abs=1e-3) and stat["max"] == pytest.approx(max(runs), abs=1e-3)


def test_a_weather_sweep_is_ordered_and_plotted(checkpoints, sensor_dataset, tmp_path):
    results = run_robustness([("a", str(checkpoints[0]))], [str(sensor_dataset)], tmp_path / "one", workers=0,
                             quiet=True)  # fmt: skip
    ev = results[0].evaluation
    swept = [Result("a", "a.pt", f"fog-{v}", Condition("fog", v, "sensor", "hdl32e", "strongest", "off"), ev)
             for v in (50.0, 200.0, 100.0)]  # fmt: skip
    swept += [Result("a", "a.pt", "rain-5", Condition("rain", 5.0, "sensor", "hdl32e", "strongest", "off"), ev),
              dataclasses.replace(results[0], data="clear")]  # fmt: skip
    table = robustness_markdown(swept)
    rows = [line.split(" (`")[0] for line in table.splitlines() if line.startswith("| ") and "(`" in line]
    assert rows[:5] == ["| clear", "| fog, MOR 200 m", "| fog, MOR 100 m", "| fog, MOR 50 m", "| rain, 5 mm/h"]
    robustness_plot(swept, tmp_path / "sweep.png")
    assert (tmp_path / "sweep.png").stat().st_size > 0


def test_bad_input_is_refused_before_any_compute(checkpoints, sensor_dataset, tmp_path, mvf_cli):
    garbage = tmp_path / "garbage.pt"
    garbage.write_bytes(b"not a checkpoint")
    rows64 = tmp_path / "rows64.pt"
    save_checkpoint(rows64, MVFuseNet(dataclasses.replace(TINY, rv=RVSpec(64, 256)), uniform_elevation(64)))
    good = f"a={checkpoints[0]}"
    data = ["--data", str(sensor_dataset)]
    cases = [
        (["--model", str(checkpoints[0]), *data], "expected NAME=CHECKPOINT"),
        (["--model", good, "--model", f"b={garbage}", *data], "not a readable checkpoint"),
        (["--model", good, "--model", f"b={rows64}", *data], "64 rows"),
        (["--model", good, "--model", f"b={checkpoints[0]}", *data], "given twice"),
        (["--model", good, *data, *data], "given twice"),
        (["--model", good, "--data", str(tmp_path / "nope")], "no such dataset"),
    ]
    for extra, message in cases:
        out = tmp_path / "out"
        proc = mvf_cli("robustness", *extra, "--out", str(out), "--quiet")
        lines = proc.stderr.strip().splitlines()
        assert proc.returncode == 2 and len(lines) == 1 and message in lines[0], (extra, proc.stderr)
        assert not out.exists()  # nothing written
    with pytest.raises(UsageError, match="NAME=CHECKPOINT"):
        parse_model("=x.pt")
