"""Training losses (Sec. 3.5): L = L_cls + lambda L_reg + L_traj.

- L_cls: focal loss (gamma = 2) on every class and BEV output cell, summed and divided by the number of
  objects (at least 1). With ``centre_target = "gaussian"`` (the default) CenterNet's penalty-reduced
  form: -(1 - p)^2 log p at centre cells, -(1 - y)^4 p^2 log(1 - p) elsewhere (y the Gaussian heatmap);
  with "cell" the sigmoid focal loss of RetinaNet (alpha = 0.25) against 0/1 centre-cell targets.
- L_reg: smooth-L1 (beta = 1, or one beta per class) on the 8 box parameters (the paper's 6, then z and
  log h) at each object's centre cell, summed over the parameters and averaged over the objects; lambda = 0.2.
- L_traj: per waypoint, KL(ground truth || prediction) of 2D Laplace distributions with independent
  axes (the sum of the two 1D KLs), averaged over the valid waypoints of an actor (the paper's
  1/T sum_t), then over the actors with any valid waypoint. The ground truth is a Laplace at the true
  position with a fixed scale ``LossSpec.gt_laplace_scale`` on both axes.

KL of 1D Laplace distributions (mu1, b1) || (mu2, b2), with d = |mu1 - mu2|:
    log(b2 / b1) + d / b2 + (b1 / b2) exp(-d / b1) - 1
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F

from .config import LossSpec
from .data.sample import Targets
from .model.heads import TrajectoryOutput
from .model.mvfusenet import ModelOutput

__all__ = [
    "LossBreakdown",
    "detection_losses",
    "laplace_kl",
    "mvfusenet_loss",
    "penalty_reduced_focal_loss",
    "sigmoid_focal_loss",
    "trajectory_loss",
]


def sigmoid_focal_loss(logits: torch.Tensor, targets: torch.Tensor, gamma: float = 2.0, alpha: float = 0.25):
    """Element-wise focal loss -a_t (1 - p_t)^gamma log p_t (same shape as logits)."""
    p = torch.sigmoid(logits)
    ce = F.binary_cross_entropy_with_logits(logits, targets, reduction="none")  # -log p_t, stable
    p_t = p * targets + (1 - p) * (1 - targets)
    alpha_t = alpha * targets + (1 - alpha) * (1 - targets)
    return alpha_t * (1 - p_t) ** gamma * ce


def penalty_reduced_focal_loss(logits: torch.Tensor, heatmap: torch.Tensor, gamma: float = 2.0, beta: float = 4.0):
    """Element-wise CenterNet focal loss: -(1 - p)^gamma log p where the heatmap is 1, and
    -(1 - y)^beta p^gamma log(1 - p) elsewhere (y the Gaussian heatmap; same shape as logits)."""
    pos = heatmap >= 1.0
    log_p = F.logsigmoid(logits)
    log_not_p = F.logsigmoid(-logits)
    p = torch.exp(log_p)
    pos_loss = -((1 - p) ** gamma) * log_p
    neg_loss = -((1 - heatmap) ** beta) * p**gamma * log_not_p
    return torch.where(pos, pos_loss, neg_loss)


def laplace_kl(mu1: torch.Tensor, b1: torch.Tensor, mu2: torch.Tensor, b2: torch.Tensor) -> torch.Tensor:
    """Element-wise KL(Laplace(mu1, b1) || Laplace(mu2, b2))."""
    d = torch.abs(mu1 - mu2)
    return torch.log(b2 / b1) + d / b2 + (b1 / b2) * torch.exp(-d / b1) - 1


@dataclass(frozen=True)
class LossBreakdown:
    """total = classification + box_weight * box + trajectory_weight * trajectory (scalar tensors)."""

    total: torch.Tensor
    classification: torch.Tensor
    box: torch.Tensor
    trajectory: torch.Tensor
    num_objects: int

    def detached(self) -> LossBreakdown:
        """The same values cut from the graph (for logging)."""
        return LossBreakdown(
            self.total.detach(), self.classification.detach(), self.box.detach(), self.trajectory.detach(),
            self.num_objects,
        )  # fmt: skip


def detection_losses(output: ModelOutput, targets: Targets, spec: LossSpec) -> tuple[torch.Tensor, torch.Tensor]:
    """(L_cls, L_reg) of the dense outputs."""
    logits = output.dense.cls_logits
    obj = targets.objects
    num = max(len(obj), 1)
    if spec.centre_target == "gaussian":
        elementwise = penalty_reduced_focal_loss(logits, targets.heatmap, spec.focal_gamma, spec.negative_power)
    else:
        elementwise = sigmoid_focal_loss(logits, targets.heatmap, spec.focal_gamma, spec.focal_alpha)
    cls = elementwise.sum() / num
    if len(obj) == 0:
        return cls, output.dense.box.sum() * 0.0  # keeps the graph (and DDP) happy without objects
    pred = output.dense.box[obj.batch_index, obj.class_index, :, obj.cell[:, 0], obj.cell[:, 1]]  # (M, BOX_PARAMS)
    if isinstance(spec.smooth_l1_beta, tuple):  # one beta per class: each object's own
        beta = torch.tensor(spec.smooth_l1_beta, dtype=pred.dtype, device=pred.device)[obj.class_index, None]
        d = torch.abs(pred - obj.box)
        elementwise_reg = torch.where(d < beta, 0.5 * d * d / beta, d - 0.5 * beta)
    else:
        elementwise_reg = F.smooth_l1_loss(pred, obj.box, beta=spec.smooth_l1_beta, reduction="none")
    return cls, elementwise_reg.sum(dim=1).mean()


def trajectory_loss(pred: TrajectoryOutput, future: torch.Tensor, valid: torch.Tensor, spec: LossSpec):
    """L_traj of forecasts ``pred`` (M) against true future centres (M, T, 2) (reference frame) and
    their mask (M, T)."""
    if future.shape[0] == 0:
        return pred.offset.sum() * 0.0
    # The ground truth in each forecast's own frame (offsets from its origin, rotated by -frame_yaw).
    rel = future - pred.origin[:, None, :]
    c, s = torch.cos(pred.frame_yaw)[:, None], torch.sin(pred.frame_yaw)[:, None]
    gt = torch.stack([c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]], dim=-1)
    b_gt = torch.full_like(gt, spec.gt_laplace_scale)
    kl = laplace_kl(gt, b_gt, pred.offset, pred.scale()).sum(dim=-1)  # (M, T)
    w = valid.to(kl.dtype)
    per_actor = (kl * w).sum(dim=1) / w.sum(dim=1).clamp(min=1)
    has = valid.any(dim=1)
    if not has.any():
        return kl.sum() * 0.0
    return per_actor[has].mean()


def mvfusenet_loss(output: ModelOutput, targets: Targets, spec: LossSpec) -> LossBreakdown:
    """The multi-task loss of a forward pass whose trajectory queries were ``targets.objects.queries()``."""
    cls, reg = detection_losses(output, targets, spec)
    traj = trajectory_loss(output.trajectories, targets.objects.future, targets.objects.future_valid, spec)
    total = cls + spec.box_weight * reg + spec.trajectory_weight * traj
    return LossBreakdown(total=total, classification=cls, box=reg, trajectory=traj, num_objects=len(targets.objects))
