"""The Wilson interval against hand-worked values."""

import math

import pytest

from simlidar.episode.pass_rate import wilson_interval


def test_hand_worked_intervals():
    # 20 of 20: centre (1 + 1.96²/40) / (1 + 1.96²/20) = 0.9161, half 1.96 * sqrt(1.96²/1600) / 1.19208 = 0.0805
    lo, hi = wilson_interval(20, 20)
    assert lo == pytest.approx(0.8389, abs=1e-4) and hi == 1.0
    lo, hi = wilson_interval(19, 20)
    assert (lo, hi) == (pytest.approx(0.7639, abs=1e-4), pytest.approx(0.9911, abs=1e-4))
    lo, hi = wilson_interval(0, 1)
    assert lo == 0.0 and hi == pytest.approx(1.96**2 / (1 + 1.96**2), abs=1e-9)  # 0.7934
    assert wilson_interval(0, 0) == (0.0, 1.0)


def test_symmetric_and_inside_the_unit_interval():
    for n in (1, 5, 20, 137):
        for k in range(n + 1):
            lo, hi = wilson_interval(k, n)
            lo2, hi2 = wilson_interval(n - k, n)
            assert 0.0 <= lo <= k / n <= hi <= 1.0
            assert math.isclose(lo, 1 - hi2, abs_tol=1e-12) and math.isclose(hi, 1 - lo2, abs_tol=1e-12)


def test_a_count_outside_the_episodes_is_refused():
    with pytest.raises(ValueError, match="passed must be in"):
        wilson_interval(3, 2)
