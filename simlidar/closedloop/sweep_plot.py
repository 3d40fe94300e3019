"""Pass/fail over a scenario's swept event parameters, as a PNG: one parameter on the x axis (passes
above, failures below), or two as a scatter (passes green circles, failures red crosses)."""

from __future__ import annotations

import io

import numpy as np

__all__ = ["pass_fail_png"]


def pass_fail_png(title: str, keys: tuple[str, ...], values: np.ndarray, passed: np.ndarray) -> bytes:
    """The PNG bytes of ``passed`` (N,) bool over ``values`` (N, len(keys)) of one or two parameters."""
    if len(keys) not in (1, 2) or values.shape != (len(passed), len(keys)):
        raise ValueError(f"expected values of shape ({len(passed)}, 1 or 2) for keys {keys}, got {values.shape}")
    import matplotlib  # heavy: only a report with a sweep draws

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    passed = np.asarray(passed, bool)
    fig, ax = plt.subplots(figsize=(6.0, 4.0 if len(keys) == 2 else 2.6), dpi=100)
    if len(keys) == 1:
        # a grid sweep repeats its points: a small fixed spread (golden-ratio steps) keeps them apart
        y = passed.astype(float) + 0.16 * ((np.arange(len(passed)) * 0.618034) % 1.0 - 0.5)
        x = values[:, 0]
        ax.set_yticks([0, 1], ["fail", "pass"])
        ax.set_ylim(-0.5, 1.5)
    else:
        x, y = values[:, 0], values[:, 1]
        ax.set_ylabel(keys[1])
    ax.scatter(x[passed], y[passed], marker="o", s=36, facecolors="none", edgecolors="tab:green", label="pass")
    ax.scatter(x[~passed], y[~passed], marker="x", s=36, color="tab:red", label="fail")
    ax.set_xlabel(keys[0])
    ax.set_title(f"{title}: {int(passed.sum())} of {len(passed)} passed", fontsize=10)
    if len(keys) == 2:
        ax.legend(loc="best", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()
