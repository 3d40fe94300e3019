"""The comparison of several policies' reports: pooled pass rates, perception columns, the plot."""

import json

import pytest

from simlidar.closedloop.compare import checkpoint_labels, compare_markdown, compare_rows, write_compare
from simlidar.episode.pass_rate import wilson_interval


def _scenario(name: str, episodes: int, passed: int) -> dict:
    return {"scenario": name, "episodes": episodes, "passed": passed, "driving_score": passed / episodes,
            "collision_rate": 1 - passed / episodes, "min_ttc_s": 2.0}  # fmt: skip


def _report(policy: str, passes: tuple[int, int], score: float, checkpoint=None, perception=None) -> dict:
    return {"policy": policy, "checkpoint": checkpoint, "perception": perception, "driving_score": score,
            "scenarios": [_scenario("a", 5, passes[0]), _scenario("b", 3, passes[1])]}  # fmt: skip


REPORTS = [
    _report("planner", (5, 3), 0.97),
    _report("planner-model-early", (1, 0), 0.2, "runs/early.pt", {"vehicle AP@0.5": 12.5, "bicycle AP@0.1": 30.0}),
    _report("planner-model-late", (4, 2), 0.71, "runs/late.pt", {"vehicle AP@0.5": 61.0, "bicycle AP@0.1": None}),
]


def test_checkpoint_labels_are_the_fewest_trailing_parts_that_tell_them_apart():
    assert checkpoint_labels(["out/a/best.pt", "out/b/best.pt"]) == ["a/best", "b/best"]
    assert checkpoint_labels(["runs/one.pt", "runs/two"]) == ["one", "two"]
    assert checkpoint_labels(["x/run", "y/run", "y/other"]) == ["x/run", "y/run", "y/other"]
    assert checkpoint_labels(["same.pt", "same.pt"]) == ["1", "2"]


def test_rows_pool_the_scenarios_of_each_report():
    rows = compare_rows(REPORTS)
    assert [r["policy"] for r in rows] == ["planner", "planner-model-early", "planner-model-late"]
    late = rows[2]
    assert (late["episodes"], late["passed"], late["pass_rate"]) == (8, 6, 0.75)
    assert late["pass_ci95"] == pytest.approx(wilson_interval(6, 8), abs=1e-3)
    assert late["driving_score"] == 0.71 and late["checkpoint"] == "runs/late.pt"
    assert rows[0]["perception"] is None and late["perception"] == {"vehicle AP@0.5": 61.0, "bicycle AP@0.1": None}


def test_the_markdown_has_a_pooled_row_per_policy_with_its_perception_and_a_row_per_scenario():
    md = compare_markdown(REPORTS)
    assert "| policy | checkpoint | vehicle AP@0.5 | bicycle AP@0.1 | passed |" in md
    assert "| planner | ground truth | — | — | 8 / 8 |" in md
    assert "| planner-model-early | runs/early.pt | 12.50 | 30.00 | 1 / 8 |" in md
    assert "| planner-model-late | runs/late.pt | 61.00 | — | 6 / 8 |" in md
    assert "| a | 5 / 5 |" in md and "| b | 3 / 3 |" in md


def test_write_compare_plots_the_first_figure_a_model_has(tmp_path):
    payload = write_compare(tmp_path, REPORTS, "data/suite")
    assert payload["headline"] == "vehicle AP@0.5" and payload["plot"] == "compare.png"
    assert json.loads((tmp_path / "compare.json").read_text()) == payload
    assert (tmp_path / "compare.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "![vehicle AP@0.5 against pass rate and driving score](compare.png)" in (tmp_path / "report.md").read_text()


def test_without_a_figure_any_model_has_there_is_no_plot(tmp_path):
    no_vehicles = [REPORTS[0], _report("m", (1, 1), 0.5, "m.pt", {"vehicle AP@0.5": None})]
    payload = write_compare(tmp_path, no_vehicles)
    assert payload["headline"] is None and payload["plot"] is None and not (tmp_path / "compare.png").exists()
    assert payload["perception_data"] is None
