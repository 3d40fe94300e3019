"""Generation on Ray (being built)."""

from __future__ import annotations


def generate_on_ray(out, plan, address=None, cache_dir=None, progress=None) -> dict:
    raise RuntimeError("--ray is not available yet")
