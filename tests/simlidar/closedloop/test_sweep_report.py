"""The report of a sweep, from hand-made episodes: each run's drawn values, the failing draws with
their failed criteria, the markdown's columns and the pass/fail plot over one or two parameters."""

import json

import numpy as np

from simlidar.closedloop.report import scenario_summary, write_report
from simlidar.closedloop.runner import EpisodeResult
from simlidar.episode import Criteria, EpisodeTrace, evaluate_criteria, score_episode

CRITERIA = Criteria(no_collision=True)


def _episode(seed: int, params: dict[str, float], crash: bool) -> EpisodeResult:
    """A 1 s straight drive at 10 m/s; with ``crash`` its last step hits a vehicle."""
    steps = 11
    t = np.arange(steps) * 0.1
    collided = np.zeros(steps, bool)
    collided[-1] = crash
    trace = EpisodeTrace(
        time=t, ego_xy=np.stack([10 * t, np.zeros(steps)], -1), ego_yaw=np.zeros(steps), speed=np.full(steps, 10.0),
        accel=np.zeros(steps), yaw_rate=np.zeros(steps), progress_m=10 * t, min_ttc_s=np.full(steps, np.inf),
        collided=collided, on_road=np.ones(steps, bool), collision_kind=np.where(collided, "vehicle", ""),
    )  # fmt: skip
    verdicts = evaluate_criteria(CRITERIA, trace)
    end = "collision" if crash else "time"
    return EpisodeResult("suite/x", seed, end, trace, verdicts, None, score_episode(trace, 10.0), params)


def test_each_run_records_its_draw_and_the_scenario_its_failing_draws():
    results = [
        _episode(0, {"events[0].gap_m": 4.5, "events[0].speed_mps": 6.0}, crash=True),
        _episode(1, {"events[0].gap_m": 11.0, "events[0].speed_mps": 6.0}, crash=False),
        _episode(2, {"events[0].gap_m": 5.25, "events[0].speed_mps": 9.0}, crash=True),
    ]
    s = scenario_summary("suite/x", results)
    assert s["swept"] == ["events[0].gap_m", "events[0].speed_mps"]
    assert [r["params"] for r in s["runs"]] == [dict(r.params) for r in results]  # exactly as drawn
    assert s["failing_draws"] == [
        {"seed": 0, "params": {"events[0].gap_m": 4.5, "events[0].speed_mps": 6.0}, "failed": ["no_collision"]},
        {"seed": 2, "params": {"events[0].gap_m": 5.25, "events[0].speed_mps": 9.0}, "failed": ["no_collision"]},
    ]
    assert s["passed"] == 1 and s["pass_ci95"] == [0.061, 0.792]  # Wilson, 1 of 3
    # nothing swept: empty records, no plot
    plain = scenario_summary("suite/y", [_episode(0, {}, crash=False)])
    assert plain["swept"] == [] and plain["failing_draws"] == [] and plain["runs"][0]["params"] == {}


def test_the_written_report_has_the_drawn_columns_and_a_plot_over_one_or_two_parameters(tmp_path):
    one = [_episode(k, {"events[0].at_m": 50.0 + 10 * k}, crash=k == 2) for k in range(3)]
    two = [_episode(k, {"events[0].gap_m": 4.0 + k, "events[0].speed_mps": 3.0}, crash=k == 0) for k in range(2)]
    three = [_episode(0, {"events[0].a": 1.0, "events[0].b": 2.0, "events[1].c": 3.0}, crash=False)]
    report = write_report(tmp_path, "planner", {"suite/one": one, "suite/two": two, "suite/three": three})
    assert report == json.loads((tmp_path / "report.json").read_text())
    by_name = {s["scenario"]: s for s in report["scenarios"]}
    assert by_name["suite/one"]["plot"] == "plots/suite-one.png"
    assert by_name["suite/two"]["plot"] == "plots/suite-two.png"
    assert by_name["suite/three"]["plot"] is None  # three parameters: no plot
    for name in ("suite-one", "suite-two"):
        assert (tmp_path / "plots" / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in (tmp_path / "plots").iterdir()) == ["suite-one.png", "suite-two.png"]
    md = (tmp_path / "report.md").read_text()
    assert "| infractions | events[0].at_m |" in md and "| vehicle 1 | 70 |" in md
    assert "Failing draws: seed 2 (events[0].at_m 70: no_collision)." in md
    assert "![pass/fail over events[0].gap_m, events[0].speed_mps](plots/suite-two.png)" in md
