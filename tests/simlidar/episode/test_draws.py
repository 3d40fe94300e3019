"""Swept event parameters: what the file's forms parse to, bad input named before anything runs,
the same seed drawing the same values, one stream per parameter, the grid's order, and the
truncated normal against its closed-form mean."""

import math
import tomllib
from statistics import NormalDist

import numpy as np
import pytest

from simlidar.episode import (
    Choice,
    CutIn,
    Grid,
    Normal,
    SweptParam,
    Uniform,
    ValidRange,
    draw_events,
    grid_shape,
    grid_size,
    swept_keys,
)
from simlidar.scenario import ScenarioError, parse

BASE = """\
name = "sweep"
duration = 15.0
[network]
generator = "grid"
[ego]
route = "random"
"""
CUT_IN = '[[events]]\nkind = "cut-in"\ntrigger = { time_s = 3.0 }\n'
STOPPED = '[[events]]\nkind = "stopped-vehicle"\ntrigger = { distance_m = 40.0 }\n'
POSITIVE, NON_NEGATIVE = ValidRange(low=0.0, low_open=True), ValidRange(low=0.0)


def events(text: str):
    return parse(tomllib.loads(BASE + text), known_sensors={"hdl32e"}, check_network=False).events


def test_each_form_parses_to_its_record_and_the_params_hold_the_nominal_value():
    (cut_in,) = events(CUT_IN + "gap_m = { uniform = [4, 12] }\nspeed_mps = { normal = [8, 1.5] }\n")
    assert cut_in.swept == (
        SweptParam("gap_m", Uniform(4.0, 12.0), POSITIVE),
        SweptParam("speed_mps", Normal(8.0, 1.5), POSITIVE),
    )
    assert cut_in.params == CutIn(gap_m=8.0, speed_mps=8.0)  # the middle of the range, the mean
    (stopped,) = events(
        '[[events]]\nkind = "stopped-vehicle"\ntrigger = { time_s = { choice = [1.0, 2.0, 3.0] } }\nat_m = [40, 60]\n'
    )
    assert stopped.swept == (
        SweptParam("trigger.time_s", Choice((1.0, 2.0, 3.0)), ValidRange(low=0.0, high=15.0, high_open=True)),
        SweptParam("at_m", Grid((40.0, 60.0)), NON_NEGATIVE),
    )
    assert (stopped.trigger.value, stopped.at_m) == (1.0, 40.0)
    # nothing swept: the record is what it always was
    (plain,) = events(CUT_IN + "gap_m = 6.0\n")
    assert plain.swept == () and plain.params.gap_m == 6.0


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            CUT_IN + "gap_m = { beta = [1, 2] }\n",
            "events[0].gap_m: expected a number, a list of numbers (a grid sweep)",
        ),
        (CUT_IN + "gap_m = { uniform = [4, 8], normal = [6, 1] }\n", "events[0].gap_m: expected a number, a list"),
        (CUT_IN + "gap_m = { uniform = [12, 4] }\n", "events[0].gap_m.uniform: expected [low, high] with low < high"),
        (CUT_IN + "gap_m = { uniform = [4] }\n", "events[0].gap_m.uniform: expected [low, high], two finite numbers"),
        (
            CUT_IN + "speed_mps = { normal = [8, -1.5] }\n",
            "events[0].speed_mps.normal: expected [mean, std] with std > 0",
        ),
        (
            CUT_IN + "gap_m = { uniform = [-2, 5] }\n",
            "events[0].gap_m.uniform: expected a range inside gap_m's valid values (> 0), got [-2, 5]",
        ),
        (CUT_IN + "gap_m = { normal = [-1, 2] }\n", "events[0].gap_m.normal: expected a mean > 0 (draws are truncated"),
        (CUT_IN + "gap_m = [4, 0, 8]\n", "events[0].gap_m[1]: expected a finite number > 0, got 0"),
        (CUT_IN + "gap_m = []\n", "events[0].gap_m: expected a non-empty list of numbers, got []"),
        (
            CUT_IN + "gap_m = { choice = [4, 'x'] }\n",
            "events[0].gap_m.choice[1]: expected a finite number > 0, got 'x'",
        ),
        (
            CUT_IN.replace("time_s = 3.0", "time_s = { uniform = [1, 20] }"),
            "events[0].trigger.time_s.uniform: expected a range inside time_s's valid values (>= 0 and < 15)",
        ),
        (STOPPED + "at_m = { uniform = [-5, 50] }\n", "events[0].at_m.uniform: expected a range inside at_m's valid"),
        (STOPPED + "at_m = 50\nvtype = ['car', 'bus']\n", "events[0].vtype: expected a string"),
    ],
)
def test_bad_sweeps_are_one_line_errors_naming_the_key_and_file(text, message):
    data = tomllib.loads(BASE + text)
    with pytest.raises(ScenarioError) as err:
        parse(data, source=None, known_sensors={"hdl32e"}, check_network=False)
    text = str(err.value)
    assert text.startswith("<scenario>: ") and message in text and "\n" not in text


def test_the_same_seed_draws_the_same_values_and_others_differ():
    evs = events(CUT_IN + "gap_m = { uniform = [4, 12] }\nspeed_mps = { normal = [8, 1.5] }\n")
    a, b = draw_events(evs, seed=7), draw_events(evs, seed=7)
    assert a == b and [k for k, _ in a.values] == ["events[0].gap_m", "events[0].speed_mps"]
    drawn = a.events[0]
    assert drawn.swept == () and (drawn.params.gap_m, drawn.params.speed_mps) == tuple(v for _, v in a.values)
    assert all(type(v) is float for _, v in a.values)
    gaps = {draw_events(evs, seed=s).values[0][1] for s in range(50)}
    assert len(gaps) == 50 and all(4.0 <= g < 12.0 for g in gaps)


def test_each_parameter_has_its_own_stream_so_adding_one_leaves_the_others_draws_alone():
    one = events(CUT_IN + "gap_m = { uniform = [4, 12] }\n")
    two = events(CUT_IN + "speed_mps = { normal = [8, 1.5] }\ngap_m = { uniform = [4, 12] }\n")
    for seed in range(5):
        assert (
            dict(draw_events(one, seed).values)["events[0].gap_m"]
            == dict(draw_events(two, seed).values)["events[0].gap_m"]
        )
    # the stream is numpy's generator seeded with (episode seed, crc32 of the key): a plain reference
    import zlib

    expected = np.random.default_rng([3, zlib.crc32(b"events[0].gap_m")]).uniform(4.0, 12.0)
    assert dict(draw_events(one, 3).values)["events[0].gap_m"] == expected


def test_a_grid_is_the_product_of_its_lists_in_file_order_the_last_fastest_and_points_wrap():
    evs = events(CUT_IN + "speed_mps = [3, 4]\ngap_m = [5, 8, 11]\n" + STOPPED + "at_m = { uniform = [50, 80] }\n")
    assert swept_keys(evs) == ("events[0].speed_mps", "events[0].gap_m", "events[1].at_m")
    assert grid_shape(evs) == (2, 3) and grid_size(evs) == 6
    points = [dict(draw_events(evs, seed=100 + k, point=k).values) for k in range(8)]
    pairs = [(p["events[0].speed_mps"], p["events[0].gap_m"]) for p in points]
    assert pairs == [(3, 5), (3, 8), (3, 11), (4, 5), (4, 8), (4, 11), (3, 5), (3, 8)]
    # the random parameter follows the seed, not the grid point
    assert points[2]["events[1].at_m"] == dict(draw_events(evs, seed=102, point=0).values)["events[1].at_m"]
    assert grid_size(events(CUT_IN)) == 1 and draw_events(events(CUT_IN), 3).values == ()


def test_choice_draws_only_its_values_each_about_as_often():
    (ev,) = events(CUT_IN + "gap_m = { choice = [4, 8, 12] }\n")
    counts = np.unique([draw_events((ev,), s).values[0][1] for s in range(600)], return_counts=True)
    assert list(counts[0]) == [4.0, 8.0, 12.0] and all(150 < n < 250 for n in counts[1])


def test_the_normal_is_truncated_to_the_valid_values_with_the_truncated_normals_mean():
    # mean 1, std 2, speeds > 0: 31 % of the untruncated normal lies at or below zero
    (ev,) = events(CUT_IN + "speed_mps = { normal = [1, 2] }\n")
    x = np.array([draw_events((ev,), s).values[0][1] for s in range(4000)])
    assert (x > 0).all()
    # E[X | X > 0] for X ~ N(1, 2): mu + sigma * phi(a) / (1 - Phi(a)), a = (0 - mu) / sigma
    a = -0.5
    expected = 1.0 + 2.0 * math.exp(-a * a / 2) / math.sqrt(2 * math.pi) / (1 - NormalDist().cdf(a))
    assert abs(x.mean() - expected) < 4 * x.std() / math.sqrt(len(x))
    # an interval (a time before the end of a 15 s episode) is respected at both ends
    (timed,) = events(CUT_IN.replace("time_s = 3.0", "time_s = { normal = [14, 3] }"))
    t = np.array([draw_events((timed,), s).values[0][1] for s in range(500)])
    assert (t >= 0).all() and (t < 15).all() and t.max() > 14.5


def test_a_negative_seed_is_refused():
    with pytest.raises(ValueError, match="seed must be an integer >= 0"):
        draw_events(events(CUT_IN + "gap_m = [4, 8]\n" + "speed_mps = { uniform = [3, 5] }\n"), seed=-1)
