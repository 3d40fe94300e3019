"""Losses on hand-computed cases."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from mvfusenet.config import LossSpec
from mvfusenet.data import ObjectTargets, Targets
from mvfusenet.losses import detection_losses, laplace_kl, mvfusenet_loss, sigmoid_focal_loss, trajectory_loss
from mvfusenet.model import DenseDetections, ModelOutput, TrajectoryOutput

LN2 = math.log(2.0)


def test_focal_loss_hand_values():
    logits = torch.tensor([0.0, 0.0, math.log(3.0), math.log(3.0)])
    targets = torch.tensor([1.0, 0.0, 1.0, 0.0])
    got = sigmoid_focal_loss(logits, targets, gamma=2.0, alpha=0.25)
    # p = 0.5: 0.25 * 0.5^2 * ln 2 and 0.75 * 0.5^2 * ln 2; p = 0.75: 0.25 * 0.25^2 * -ln 0.75, 0.75 * 0.75^2 * ln 4
    want = [0.25 * 0.25 * LN2, 0.75 * 0.25 * LN2, 0.25 * 0.0625 * -math.log(0.75), 0.75 * 0.5625 * math.log(4.0)]
    torch.testing.assert_close(got, torch.tensor(want))
    # gamma 0, alpha 0.5 is half the binary cross-entropy.
    bce = torch.nn.functional.binary_cross_entropy_with_logits(logits, targets, reduction="none")
    torch.testing.assert_close(sigmoid_focal_loss(logits, targets, 0.0, 0.5), 0.5 * bce)
    # Stable for confident logits.
    assert torch.isfinite(sigmoid_focal_loss(torch.tensor([100.0, -100.0]), torch.tensor([0.0, 1.0]))).all()


def test_laplace_kl_hand_values():
    z, one, two = torch.tensor(0.0), torch.tensor(1.0), torch.tensor(2.0)
    assert laplace_kl(z, one, z, one) == 0.0
    torch.testing.assert_close(laplace_kl(z, one, z, two), torch.tensor(LN2 - 0.5))  # ln 2 + 1/2 - 1
    torch.testing.assert_close(laplace_kl(z, one, one, one), torch.tensor(math.exp(-1.0)))  # 1 + e^-1 - 1
    torch.testing.assert_close(laplace_kl(z, two, one, one), torch.tensor(-LN2 + 1 + 2 * math.exp(-0.5) - 1))


def test_laplace_kl_against_numerical_integration():
    x = np.linspace(-60, 60, 2_000_001)

    def lap(mu, b):
        return np.exp(-np.abs(x - mu) / b) / (2 * b)

    for mu1, b1, mu2, b2 in [(0.3, 0.5, -1.0, 1.7), (2.0, 0.1, 2.5, 0.3), (0.0, 3.0, 0.0, 0.4)]:
        p, q = lap(mu1, b1), lap(mu2, b2)
        want = np.trapezoid(p * np.log(p / q), x)
        got = laplace_kl(*(torch.tensor(v, dtype=torch.float64) for v in (mu1, b1, mu2, b2)))
        assert float(got) == pytest.approx(want, rel=1e-6, abs=1e-9)


def _traj(offset, log_scale, yaw, origin):
    return TrajectoryOutput(
        offset=torch.tensor(offset), log_scale=torch.tensor(log_scale), frame_yaw=torch.tensor(yaw),
        origin=torch.tensor(origin),
    )  # fmt: skip


def test_trajectory_loss_hand_values():
    spec = LossSpec(gt_laplace_scale=0.5)
    lb = math.log(0.5)
    # Actor 0 forecast in its own frame (yaw 90 deg): ground truth 1 m along +y of the reference is 1 m
    # along its +x. Waypoint 0 exact with the ground-truth scale (KL 0); waypoint 1 invalid (ignored).
    # Actor 1 in sensor axes: exact means, twice the scale on both axes at both waypoints:
    # 2 (ln 2 - 1/2) per waypoint.
    pred = _traj(
        [[[1.0, 0.0], [9.0, 9.0]], [[0.0, 0.0], [1.0, -1.0]]],
        [[[lb, lb], [lb, lb]], [[lb + LN2, lb + LN2], [lb + LN2, lb + LN2]]],
        [math.pi / 2, 0.0],
        [[5.0, 5.0], [-2.0, 1.0]],
    )
    future = torch.tensor([[[5.0, 6.0], [0.0, 0.0]], [[-2.0, 1.0], [-1.0, 0.0]]])
    valid = torch.tensor([[True, False], [True, True]])
    got = trajectory_loss(pred, future, valid, spec)
    torch.testing.assert_close(got, torch.tensor((0.0 + 2 * (LN2 - 0.5)) / 2), atol=1e-6, rtol=1e-6)
    # An actor with no valid waypoint does not count; no actor at all is 0 with a graph.
    valid0 = torch.tensor([[False, False], [True, True]])
    torch.testing.assert_close(trajectory_loss(pred, future, valid0, spec), torch.tensor(2 * (LN2 - 0.5)))
    empty = _traj(torch.zeros(0, 2, 2).tolist(), torch.zeros(0, 2, 2).tolist(), [], torch.zeros(0, 2).tolist())
    assert trajectory_loss(empty, torch.zeros(0, 2, 2), torch.zeros(0, 2, dtype=torch.bool), spec) == 0.0


@pytest.mark.parametrize("centre_target", ["cell", "gaussian"])
def test_total_loss_hand_values(centre_target):
    # One sample, one class, 2 x 2 cells, all logits 0 (p = 1/2), one object at cell (0, 1); with the
    # Gaussian target its neighbour (0, 0) holds 0.5.
    spec = LossSpec(gt_laplace_scale=0.5, centre_target=centre_target)
    heatmap = torch.zeros(1, 1, 2, 2)
    heatmap[0, 0, 0, 1] = 1.0
    if centre_target == "gaussian":
        heatmap[0, 0, 0, 0] = 0.5
    box_target = torch.tensor([[0.5, -0.5, 1.0, 0.0, 1.0, 0.0, 2.0, 0.0]])
    objects = ObjectTargets(
        batch_index=torch.tensor([0]), class_index=torch.tensor([0]), cell=torch.tensor([[0, 1]]), box=box_target,
        centre=torch.tensor([[1.0, 2.0]]), yaw=torch.tensor([0.0]), size=torch.tensor([[1.0, 1.0]]),
        future=torch.tensor([[[1.0, 2.0]]]), future_valid=torch.tensor([[True]]), track_id=torch.tensor([7]),
    )  # fmt: skip
    dense = DenseDetections(cls_logits=torch.zeros(1, 1, 2, 2), box=torch.zeros(1, 1, 8, 2, 2))
    lb = math.log(0.5)
    traj = _traj([[[0.0, 1.0]]], [[[lb, lb]]], [0.0], [[1.0, 2.0]])
    out = mvfusenet_loss(ModelOutput(dense, traj), Targets(heatmap, objects), spec)
    if centre_target == "cell":  # alpha 1/4 for the positive, 3/4 for the negatives; (1 - p_t)^2 = 1/4
        cls = (0.25 * 0.25 * LN2 + 3 * 0.75 * 0.25 * LN2) / 1
    else:  # positive (1 - p)^2 ln 2; negatives (1 - y)^4 p^2 ln 2: y = 0.5 once, y = 0 twice
        cls = (0.25 + 0.0625 * 0.25 + 2 * 0.25) * LN2
    box = 0.125 + 0.125 + 0.5 + 0.0 + 0.5 + 0.0 + 1.5 + 0.0  # smooth-L1, beta 1: x^2 / 2 below 1, |x| - 1/2 from 1
    traj_kl = 1.0 / 0.5 + math.exp(-1.0 / 0.5) - 1  # y off by 1 m, equal scales 0.5: d/b + e^{-d/b} - 1
    torch.testing.assert_close(out.classification, torch.tensor(cls))
    torch.testing.assert_close(out.box, torch.tensor(box))
    torch.testing.assert_close(out.trajectory, torch.tensor(traj_kl))
    torch.testing.assert_close(out.total, torch.tensor(cls + 0.2 * box + traj_kl))
    assert out.num_objects == 1


def _two_objects(box: torch.Tensor) -> tuple[DenseDetections, Targets]:
    """Two objects in one sample, of classes 0 and 1, at cells (0, 0) and (1, 1); predictions all 0."""
    objects = ObjectTargets(
        batch_index=torch.tensor([0, 0]), class_index=torch.tensor([0, 1]), cell=torch.tensor([[0, 0], [1, 1]]),
        box=box, centre=torch.zeros(2, 2), yaw=torch.zeros(2), size=torch.ones(2, 2),
        future=torch.zeros(2, 1, 2), future_valid=torch.ones(2, 1, dtype=torch.bool), track_id=torch.tensor([1, 2]),
    )  # fmt: skip
    dense = DenseDetections(cls_logits=torch.zeros(1, 3, 2, 2), box=torch.zeros(1, 3, 8, 2, 2))
    return dense, Targets(torch.zeros(1, 3, 2, 2), objects)


def test_per_class_smooth_l1_beta_hand_values():
    box = torch.tensor([[0.5, -0.5, 1.0, 0, 0, 0, 0, 0], [0.5, 0, 0, 0, 0, 0, 0, 0]])
    dense, targets = _two_objects(box)
    _, reg = detection_losses(ModelOutput(dense, None), targets, LossSpec(smooth_l1_beta=(0.25, 1.0, 1.0)))
    # class 0, beta 1/4: every |x| >= 1/4 is linear, |x| - 1/8; class 1, beta 1: 0.5^2 / 2
    vehicle = (0.5 - 0.125) * 2 + (1.0 - 0.125)
    torch.testing.assert_close(reg, torch.tensor((vehicle + 0.125) / 2))


def test_one_beta_per_class_equal_to_one_for_all():
    box = torch.randn(2, 8, generator=torch.Generator().manual_seed(3))
    dense, targets = _two_objects(box)
    out = ModelOutput(dense, None)
    for beta in (1.0, 0.111):
        _, one = detection_losses(out, targets, LossSpec(smooth_l1_beta=beta))
        _, each = detection_losses(out, targets, LossSpec(smooth_l1_beta=(beta,) * 3))
        torch.testing.assert_close(each, one)


@pytest.mark.parametrize("beta", [(1.0, 1.0), (1.0, 0.0, 1.0), -1.0])
def test_a_beta_list_of_the_wrong_length_or_sign_is_refused(beta):
    with pytest.raises(ValueError, match="smooth_l1_beta"):
        LossSpec(smooth_l1_beta=beta)
