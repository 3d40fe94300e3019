"""How sure a pass count is: the Wilson score interval of a pass rate over episodes.

Twenty episodes that all pass say the rate is at least 0.84 (95 %), not that it is 1; the normal
approximation p ± z·sqrt(p(1-p)/n) would say [1, 1]. Wilson (1927) stays inside [0, 1] and is not
zero-width at 0 or n passes, so it is what a suite's report quotes beside each pass count.
"""

from __future__ import annotations

import math

__all__ = ["wilson_interval"]


def wilson_interval(passed: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """(low, high) of the Wilson score interval of ``passed`` of ``n`` (z = 1.96: 95 %); (0, 1) for n = 0."""
    if not 0 <= passed <= n:
        raise ValueError(f"passed must be in [0, n], got {passed} of {n}")
    if n == 0:
        return 0.0, 1.0
    p = passed / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)
