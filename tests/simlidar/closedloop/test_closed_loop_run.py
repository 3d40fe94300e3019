"""Closed-loop runs: the careless policy fails the suite's easy scenario and the oracle planner passes
it, and every suite scenario on seeds other than the one the suite was made on, each episode with its
swept parameters drawn; the command writes the documented report and refuses bad input before running
anything."""

import json
import re

import pytest

from simlidar.cli import main
from simlidar.closedloop.runner import run_scenario
from simlidar.episode import draw_events
from simlidar.policies import make_policy, policy_names
from simlidar.scenario import load, scenario_path, suite_scenarios


@pytest.mark.parametrize("policy, passes", [("constant-speed", False), ("idle", False), ("planner", True)])
def test_careless_policies_fail_and_the_oracle_planner_passes_the_easy_scenario(policy, passes):
    scenario = load("suite/stopped-vehicle")  # its car stands at_m = { uniform = [50, 80] } along the route
    (result,) = run_scenario(scenario, make_policy(policy), episodes=1, seed=0)
    assert result.passed is passes
    # the episode played the value its seed draws, and recorded it
    assert result.params == dict(draw_events(scenario.events, seed=0).values)
    at_m = result.params["events[0].at_m"]
    assert 50.0 <= at_m < 80.0 and at_m != 65.0  # not the range's middle, the nominal value
    if passes:
        assert not result.trace.collided.any() and result.end == "time"
        assert result.frames is None  # frames are kept only for failures
        assert result.trace.progress_m[-1] < at_m - 4.5  # stopped behind the car: its centre less a car length
    else:
        assert result.end == "collision" and not result.verdicts["no_collision"].passed
        assert result.frames is not None and result.frames.ndim == 4
        if policy == "constant-speed":  # hit where it stands: the two half lengths short of its centre
            assert abs(result.trace.progress_m[-1] - (at_m - 4.5)) < 1.5


# Seeds on which the planner used to strike the corner kerb of a tight right turn (signalised-traffic,
# stopped-past-junction, red-light-runner) or come within 0.5 s TTC of a car waiting beside the exit lane
ORACLE_SEEDS = (3, 12)


# The six scenarios of issue 18 §3 were made with the 20-seed benchmark in hand (BENCHMARKS.md: 20 of 20
# each); here one of those seeds each, to keep the suite's time.
NEW_SCENARIO_SEEDS = (3,)


@pytest.mark.parametrize("name", suite_scenarios())
def test_the_oracle_planner_passes_every_suite_scenario_on_other_seeds(name):
    scenario, planner = load(name), make_policy("planner")
    seeds = NEW_SCENARIO_SEEDS if name in CARELESS_ENDS else ORACLE_SEEDS
    results = [r for seed in seeds for r in run_scenario(scenario, planner, 1, seed, keep_frames=False)]
    for r in results:
        assert r.passed, (r.seed, r.end, {k: v.worst for k, v in r.verdicts.items() if not v.passed})


# The six scenarios of issue 18 §3 and what the careless policy does on seed 0 (its 20-seed figures are
# in BENCHMARKS.md): runs into the car, the pedestrian or the oncoming car, or strikes the corner kerb
# of a turn it takes at the speed limit
CARELESS_ENDS = {
    "suite/braking-lead": "collision",
    "suite/unprotected-left-turn": "collision",
    "suite/zebra-crossing": "collision",
    "suite/obstacle-oncoming": "collision",
    "suite/right-turn-pedestrian": "off_road",
    "suite/pull-out": "collision",
}


def test_the_suite_lists_the_twelve_scenarios():
    assert len(suite_scenarios()) == 12 and set(CARELESS_ENDS) <= set(suite_scenarios())


@pytest.mark.parametrize("name", sorted(CARELESS_ENDS))
def test_the_careless_policy_fails_the_new_scenarios(name):
    (r,) = run_scenario(load(name), make_policy("constant-speed"), 1, 0, keep_frames=False)
    assert not r.passed and r.end == CARELESS_ENDS[name] and not r.verdicts["no_collision"].passed


def test_rolling_straight_on_fails_a_turn_scenario_by_leaving_the_route():
    # idle covers the right turn's route_completion distance before the turn, hits no one, stays on the road
    (r,) = run_scenario(load("suite/right-turn-pedestrian"), make_policy("idle"), 1, 0, keep_frames=False)
    assert [k for k, v in r.verdicts.items() if not v.passed] == ["max_off_route_m"]


def test_closed_loop_writes_the_report_schema_and_a_failure_animation(tmp_path, capsys):
    out = tmp_path / "cl"
    assert main(["closed-loop", "suite/stopped-vehicle", "--policy", "constant-speed", "--out", str(out)]) == 0
    report = json.loads((out / "report.json").read_text())
    assert set(report) == {"policy", "checkpoint", "perception", "driving_score", "scenarios"}
    assert report["policy"] == "constant-speed" and report["checkpoint"] is None and report["perception"] is None
    (entry,) = report["scenarios"]
    assert set(entry) == {"scenario", "episodes", "passed", "pass_ci95", "criteria", "collision_rate", "min_ttc_s",
                          "mean_progress_m", "max_jerk", "driving_score", "route_completion", "infraction_penalty",
                          "infractions", "swept", "failing_draws", "plot", "runs"}  # fmt: skip
    # it drove into the stopped car: one vehicle collision, 0.6 times the share of the 35 m it covered
    (run,) = entry["runs"]
    assert set(run) == {"seed", "end", "passed", "driving_score", "route_completion", "infraction_penalty",
                        "infractions", "off_route_fraction", "params"}  # fmt: skip
    assert run["seed"] == 0 and run["end"] == "collision" and run["passed"] is False
    # the stopped car's distance is swept: the run's draw, the failing draw, a plot over it
    drawn = dict(draw_events(load("suite/stopped-vehicle").events, seed=0).values)
    assert run["params"] == drawn and entry["swept"] == ["events[0].at_m"]
    assert entry["failing_draws"] == [{"seed": 0, "params": drawn, "failed": ["no_collision", "min_ttc_s"]}]
    assert (out / entry["plot"]).read_bytes()[:4] == b"\x89PNG"
    assert run["infractions"] == {"collisions_pedestrian": 0, "collisions_vehicle": 1, "collisions_static": 0,
                                  "red_lights": 0, "stop_signs": 0}  # fmt: skip
    assert run["infraction_penalty"] == 0.6 and 0.0 < run["route_completion"] <= 1.0
    assert run["driving_score"] == pytest.approx(0.6 * run["route_completion"], abs=1e-4)
    assert entry["driving_score"] == report["driving_score"] == run["driving_score"]
    assert entry["infractions"] == run["infractions"]
    assert entry["scenario"] == "suite/stopped-vehicle" and entry["episodes"] == 1 and entry["passed"] == 0
    assert entry["pass_ci95"] == [0.0, 0.793]  # Wilson, 0 of 1
    assert entry["collision_rate"] == 1.0
    assert set(entry["criteria"]) == {
        "no_collision",
        "min_ttc_s",
        "stay_on_road",
        "route_completion",
        "max_lateral_accel",
    }
    for c in entry["criteria"].values():
        assert set(c) == {"threshold", "passed", "worst"}
    assert entry["criteria"]["no_collision"]["passed"] == 0
    gifs = list((out / "failures").glob("*.gif"))
    assert len(gifs) == 1 and gifs[0].read_bytes()[:6] == b"GIF89a"
    assert "report.md" in capsys.readouterr().out
    md = (out / "report.md").read_text()
    assert f"**{report['driving_score']:.2f}**" in md and "| 0 | collision | no |" in md and "vehicle 1" in md


@pytest.mark.parametrize(
    "args, message",
    [
        (["no-such-scenario"], "unknown scenario"),
        (["urban-grid"], "sets no [criteria]"),
        (["suite/stopped-vehicle", "--policy", "reckless"], "unknown policy"),
        (["suite/stopped-vehicle", "--policy", "idle", "--checkpoint", "x.pt"], "takes no --checkpoint"),
        (["suite/stopped-vehicle", "--compare"], "needs --checkpoint"),
        (["suite/stopped-vehicle", "--episodes", "0"], "--episodes"),
        (["suite/stopped-vehicle", "--checkpoint", "a.pt", "--checkpoint", "b.pt"], "with --compare"),
        (["suite/stopped-vehicle", "--perception", "no-such-dir"], "--perception no-such-dir: not a dataset"),
    ],
)
def test_bad_input_is_one_clear_error_and_nothing_written(tmp_path, capsys, args, message):
    out = tmp_path / "cl"
    assert main(["closed-loop", *args, "--out", str(out)]) == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


def test_perception_needs_a_policy_that_perceives(tmp_path, capsys, ideal_dataset):
    out = tmp_path / "cl"
    args = ["closed-loop", "suite/stopped-vehicle", "--perception", str(ideal_dataset), "--out", str(out)]
    assert main(args) == 2
    assert "policy planner perceives nothing of its own" in capsys.readouterr().err
    assert not out.exists()


def test_policy_names_include_the_model_from_its_entry_point():
    assert {"idle", "constant-speed", "planner", "planner-model"} <= set(policy_names())


def test_a_grid_sweep_of_more_than_the_maximum_of_episodes_needs_episodes(tmp_path, capsys):
    text = scenario_path("suite/cut-in").read_text()
    grid = f"gap_m = {[4.0 + 0.2 * k for k in range(40)]}\nspeed_mps = {[2.0 + 0.1 * k for k in range(30)]}\n"
    path = tmp_path / "big-grid.toml"
    path.write_text(re.sub(r"^gap_m = .*\n", grid, re.sub(r"^speed_mps = .*\n", "", text, flags=re.M), flags=re.M))
    out = tmp_path / "cl"
    assert main(["closed-loop", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"scenario {path} ({path.resolve()}): its grid sweep has 1,200 points" in err
    assert "(events[0].gap_m 40 x events[0].speed_mps 30), more than 1,000 episodes: give --episodes N" in err
    assert len(err.strip().splitlines()) == 1 and not out.exists()
