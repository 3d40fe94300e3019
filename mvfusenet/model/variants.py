"""The paper's three ablation studies as variants, and their parameter counts.

- "temporal" (Table 2): temporal views rv / bev / both, BEV backbone, sequential.
- "backbone" (Table 3): backbone views rv / bev / both, both-view temporal fusion, sequential.
- "strategy" (Table 4): sequential / one-shot, both views in temporal fusion and backbone.

Within a study the variants are built to the same parameter count (``architecture`` says how);
``parameter_counts`` reports them (built on the meta device: no memory, no time).
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from ..config import MVFuseNetConfig, Variant
from ..data.synthetic import uniform_elevation
from .mvfusenet import MVFuseNet

__all__ = ["STUDIES", "count_parameters", "parameter_counts", "study_variants"]

STUDIES: dict[str, tuple[Variant, ...]] = {
    "temporal": tuple(Variant(temporal=v, backbone="bev", strategy="sequential") for v in ("rv", "bev", "both")),
    "backbone": tuple(Variant(temporal="both", backbone=v, strategy="sequential") for v in ("rv", "bev", "both")),
    "strategy": tuple(Variant(temporal="both", backbone="both", strategy=s) for s in ("sequential", "one-shot")),
}


def study_variants() -> tuple[Variant, ...]:
    """Every variant of the three studies, once, in study order."""
    out: list[Variant] = []
    for variants in STUDIES.values():
        out.extend(v for v in variants if v not in out)
    return tuple(out)


def count_parameters(model: nn.Module) -> int:
    """Trainable parameters."""
    return sum(p.numel() for p in model.parameters() if p.requires_grad)


def parameter_counts(config: MVFuseNetConfig, variants: tuple[Variant, ...] | None = None) -> dict[Variant, int]:
    """Parameter count of each variant of ``config`` (default: every study variant, with the config's rroi)."""
    variants = variants if variants is not None else study_variants()
    elevation = np.asarray(uniform_elevation(config.rv.height))
    out = {}
    for v in variants:
        v = Variant(v.temporal, v.backbone, v.strategy, config.variant.rroi)
        with torch.device("meta"):
            model = MVFuseNet(config.with_variant(**v.__dict__), elevation)
        out[v] = count_parameters(model)
    return out
