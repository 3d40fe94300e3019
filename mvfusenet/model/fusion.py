"""Multi-view temporal fusion (Sec. 3.2, Fig. 2a) and the one-shot baseline (Sec. 4.4.3).

Sequential, at each sweep s = 0 .. S-1 (oldest first; the last is the reference):

    RV:  x_s = [f_s, warp(R_{s-1} -> view s)]      R_s = RVNet_s(x_s)
    BEV: b_s = [project(R_s -> reference BEV), B_{s-1}]  B_s = BEVNet_s(b_s)

with f_s the sweep's raw per-point features in its own capture view, ``warp`` the RV->RV feature warping
(each point of sweep s-1 carries its learned feature to its pixel in view s; the closest wins), and
``project`` the RV->BEV point-MLP projection into the reference frame's BEV input grid. The networks of
each sweep and view are separate modules: no weight is shared across time or view. Without RV temporal
fusion (temporal="bev") the raw features f_s are projected; without BEV temporal fusion (temporal="rv")
there is no BEV stream.

One-shot: the raw features of every sweep are warped straight into the reference RV and projected
straight into the reference BEV; each view concatenates its S warped images along channels and learns
its features with one network (as many parameters as that view's S sequential networks together).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from ..config import POINT_FEATURES, MVFuseNetConfig
from ..data.sample import ModelInputs
from ..projection import RVToBEV, warp_rv
from .layers import conv_stack
from .layout import Architecture

__all__ = ["FusionOutput", "OneShotFusion", "SequentialFusion", "rigid_inverse"]

F_IN = len(POINT_FEATURES)


def rigid_inverse(pose: torch.Tensor) -> torch.Tensor:
    """Inverse of rigid transforms (..., 4, 4): (R^T, -R^T t)."""
    r = pose[..., :3, :3].transpose(-1, -2)
    t = -(r @ pose[..., :3, 3:])
    out = torch.zeros_like(pose)
    out[..., :3, :3] = r
    out[..., :3, 3:] = t
    out[..., 3, 3] = 1.0
    return out


@dataclass(frozen=True)
class FusionOutput:
    """Spatio-temporal features handed to the backbone.

    rv:      (B, C_rv, H, W) RV features in the reference view; the raw reference features (C_rv = 7)
             when the variant has no RV temporal fusion.
    rv_valid: (B, H, W) pixels of the reference sweep's points (whose features the backbone projects).
    xyz_ref: (B, 3, H, W) those points in the reference frame.
    bev:     (B, C_bev, n_in, n_in) BEV features, or None without BEV temporal fusion.
    """

    rv: torch.Tensor
    rv_valid: torch.Tensor
    xyz_ref: torch.Tensor
    bev: torch.Tensor | None


class SequentialFusion(nn.Module):
    """Fig. 2a. ``forward(inputs, elevation) -> FusionOutput``."""

    def __init__(self, config: MVFuseNetConfig, arch: Architecture) -> None:
        super().__init__()
        s = config.num_sweeps
        c_rv, c_bev = config.fusion.rv.channels, config.fusion.bev.channels
        c_p = config.fusion.projection_channels
        roi, cell = config.bev.roi_m, config.bev.in_cell_m
        self.rv_nets = nn.ModuleList()
        if arch.rv_convs:
            self.rv_nets.extend(conv_stack(F_IN + (c_rv if k else 0), c_rv, arch.rv_convs) for k in range(s))
        self.projections = nn.ModuleList()
        self.bev_nets = nn.ModuleList()
        if arch.bev_convs:
            c_in = c_rv if arch.rv_convs else F_IN
            self.projections.extend(RVToBEV(c_in, c_p, roi, cell) for _ in range(s))
            self.bev_nets.extend(conv_stack(c_p + (c_bev if k else 0), c_bev, arch.bev_convs) for k in range(s))
        self.rv_channels = c_rv if arch.rv_convs else F_IN
        self.bev_channels = c_bev if arch.bev_convs else 0

    def forward(self, inputs: ModelInputs, elevation: torch.Tensor) -> FusionOutput:
        feats, valid, to_ref = inputs.rv_features, inputs.rv_valid, inputs.sweep_to_ref
        rv_prev: torch.Tensor | None = None
        bev_prev: torch.Tensor | None = None
        for k in range(feats.shape[1]):
            x = feats[:, k]
            if self.rv_nets:
                if rv_prev is not None:
                    prev_to_cur = rigid_inverse(to_ref[:, k]) @ to_ref[:, k - 1]
                    warped, _ = warp_rv(rv_prev, feats[:, k - 1, 0:3], valid[:, k - 1], prev_to_cur, elevation)
                    x = torch.cat([x, warped], dim=1)
                rv_prev = self.rv_nets[k](x)
                x = rv_prev
            if self.bev_nets:
                b = self.projections[k](x, feats[:, k, 3:6], valid[:, k])
                if bev_prev is not None:
                    b = torch.cat([b, bev_prev], dim=1)
                bev_prev = self.bev_nets[k](b)
        rv = rv_prev if rv_prev is not None else feats[:, -1]
        return FusionOutput(rv=rv, rv_valid=valid[:, -1], xyz_ref=feats[:, -1, 3:6], bev=bev_prev)


class OneShotFusion(nn.Module):
    """The one-shot baseline. ``forward(inputs, elevation) -> FusionOutput``."""

    def __init__(self, config: MVFuseNetConfig, arch: Architecture) -> None:
        super().__init__()
        s = config.num_sweeps
        c_rv, c_bev = config.fusion.rv.channels, config.fusion.bev.channels
        c_p = config.fusion.projection_channels
        roi, cell = config.bev.roi_m, config.bev.in_cell_m
        self.rv_net = conv_stack(F_IN * s, c_rv, arch.rv_convs) if arch.rv_convs else None
        self.projections = nn.ModuleList()
        self.bev_net = None
        if arch.bev_convs:
            self.projections.extend(RVToBEV(F_IN, c_p, roi, cell) for _ in range(s))
            self.bev_net = conv_stack(c_p * s, c_bev, arch.bev_convs)
        self.rv_channels = c_rv if self.rv_net is not None else F_IN
        self.bev_channels = c_bev if self.bev_net is not None else 0

    def forward(self, inputs: ModelInputs, elevation: torch.Tensor) -> FusionOutput:
        feats, valid, to_ref = inputs.rv_features, inputs.rv_valid, inputs.sweep_to_ref
        s = feats.shape[1]
        rv = feats[:, -1]
        if self.rv_net is not None:
            # The reference sweep is already in the reference view; every other one is warped into it.
            views = [
                warp_rv(feats[:, k], feats[:, k, 0:3], valid[:, k], to_ref[:, k], elevation)[0] for k in range(s - 1)
            ]
            rv = self.rv_net(torch.cat([*views, feats[:, -1]], dim=1))
        bev = None
        if self.bev_net is not None:
            projected = [self.projections[k](feats[:, k], feats[:, k, 3:6], valid[:, k]) for k in range(s)]
            bev = self.bev_net(torch.cat(projected, dim=1))
        return FusionOutput(rv=rv, rv_valid=valid[:, -1], xyz_ref=feats[:, -1, 3:6], bev=bev)
