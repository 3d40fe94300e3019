"""The layer layout of a variant, derived from its configuration by the paper's parameter-matching rules.

Sec. 4.4: "we keep the same number of parameters between the single-view and multi-view experiments by
moving the additional convolutions from one view to another", and for one-shot fusion "the number of
parameters in each per-view network is the same as the total parameters in the corresponding sequential
temporal fusion". As rules:

- temporal views: a single-view fusion's per-sweep network gets the removed view's per-sweep convs
  (temporal=bev: each BEV per-sweep net has rv.convs + bev.convs convs; temporal=rv likewise in RV);
- strategy: a one-shot per-view network is one conv stack of S x (per-sweep convs) of the same width;
- backbone views: a single-view backbone's U-Net gets the removed U-Net's residual blocks added stage by
  stage (the two U-Nets have the same stages); the RV-only backbone also gets ``rv_only_convs`` BEV convs
  in front of the detector (Sec. 4.4.2). What the removed view had besides its encoder blocks (its
  decoder merges, the RV->BEV projection MLP) is then made up with further residual blocks, greedily:
  each time at the widest stage whose block still fits in the remaining difference, and one block of
  the narrowest stage at the end if that brings the count nearer. The backbone then has the both-view
  backbone's parameter count to within half a narrowest block.
"""

from __future__ import annotations

import dataclasses

import torch

from ..config import POINT_FEATURES, MVFuseNetConfig, UNetSpec
from .backbone import Backbone
from .layout import Architecture

__all__ = ["Architecture", "resolve"]


def _backbone_parameters(config: MVFuseNetConfig, arch: Architecture) -> int:
    v = config.variant
    rv_channels = config.fusion.rv.channels if v.temporal_rv else len(POINT_FEATURES)
    bev_channels = config.fusion.bev.channels if v.temporal_bev else 0
    with torch.device("meta"):  # counting only: no memory, no initialisation cost
        module = Backbone(config, arch, rv_channels, bev_channels)
    return sum(p.numel() for p in module.parameters())


def _make_up(unet: UNetSpec, deficit: int) -> UNetSpec:
    """``unet`` with residual blocks added to make up ``deficit`` parameters (greedy, widest first)."""
    # An added block is C -> C: two 3x3 convs without bias and two BNs (weight and bias).
    sizes = [18 * st.channels**2 + 4 * st.channels for st in unet.stages]
    extra = [0] * len(sizes)
    remaining = deficit
    while True:
        fitting = [k for k, size in enumerate(sizes) if size <= remaining]
        if not fitting:
            break
        k = max(fitting, key=lambda k: (sizes[k], k))
        extra[k] += 1
        remaining -= sizes[k]
    narrowest = min(range(len(sizes)), key=lambda k: (sizes[k], k))
    if remaining > sizes[narrowest] / 2:
        extra[narrowest] += 1
    stages = tuple(dataclasses.replace(st, blocks=st.blocks + e) for st, e in zip(unet.stages, extra, strict=True))
    return dataclasses.replace(unet, stages=stages)


def resolve(config: MVFuseNetConfig) -> Architecture:
    v = config.variant
    f = config.fusion
    rv_convs = (f.rv.convs + (0 if v.temporal_bev else f.bev.convs)) if v.temporal_rv else 0
    bev_convs = (f.bev.convs + (0 if v.temporal_rv else f.rv.convs)) if v.temporal_bev else 0
    if v.strategy == "one-shot":
        rv_convs *= config.num_sweeps
        bev_convs *= config.num_sweeps
    b = config.backbone
    if v.backbone == "both":
        rv_unet, bev_unet = b.rv_unet, b.bev_unet
    elif v.backbone == "rv":
        rv_unet, bev_unet = b.rv_unet.with_extra_blocks(b.bev_unet), None
    else:
        rv_unet, bev_unet = None, b.bev_unet.with_extra_blocks(b.rv_unet)
    arch = Architecture(
        rv_convs=rv_convs,
        bev_convs=bev_convs,
        rv_unet=rv_unet,
        bev_unet=bev_unet,
        bev_context_convs=0 if bev_unet is not None else b.rv_only_convs,
    )
    if v.backbone != "both":
        both = dataclasses.replace(arch, rv_unet=b.rv_unet, bev_unet=b.bev_unet, bev_context_convs=0)
        deficit = _backbone_parameters(config, both) - _backbone_parameters(config, arch)
        if v.backbone == "rv":
            arch = dataclasses.replace(arch, rv_unet=_make_up(rv_unet, deficit))
        else:
            arch = dataclasses.replace(arch, bev_unet=_make_up(bev_unet, deficit))
    return arch
