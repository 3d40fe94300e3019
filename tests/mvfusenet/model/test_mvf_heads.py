"""The rotated ROI samples where it should; centre-cell heads read their cell; waypoint frames."""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F

from mvfusenet.config import get_config
from mvfusenet.data import ActorQueries
from mvfusenet.model import TrajectoryOutput
from mvfusenet.model.heads import CellTrajectoryHead, rroi_grid


def _coordinate_maps(size_m: float, n: int) -> torch.Tensor:
    """(1, 2, n, n): the x and y of each BEV cell centre (conventions.md grid)."""
    c = size_m / 2 - (torch.arange(n, dtype=torch.float64) + 0.5) * (size_m / n)
    gx, gy = torch.meshgrid(c, c, indexing="ij")
    return torch.stack([gx, gy])[None]


def test_rroi_samples_the_rotated_square_around_the_actor():
    size, n, roi, cells = 40.0, 80, 10.0, 5
    maps = _coordinate_maps(size, n)
    centre = torch.tensor([[3.0, -4.0], [-6.0, 2.5]], dtype=torch.float64)
    yaw = torch.tensor([0.0, 2.0], dtype=torch.float64)
    grid = rroi_grid(centre, yaw, roi, cells, size)
    got = F.grid_sample(maps.expand(2, -1, -1, -1), grid, mode="bilinear", align_corners=False)
    # ROI sample (p, q) is a = R/2 - (p + 0.5) R/m ahead and b = R/2 - (q + 0.5) R/m left of the centre.
    k = (torch.arange(cells, dtype=torch.float64) + 0.5) * roi / cells
    a, b = (roi / 2 - k)[:, None], (roi / 2 - k)[None, :]
    for m in range(2):
        c, s = math.cos(yaw[m]), math.sin(yaw[m])
        torch.testing.assert_close(got[m, 0], centre[m, 0] + c * a - s * b)  # bilinear is exact on linear maps
        torch.testing.assert_close(got[m, 1], centre[m, 1] + s * a + c * b)
    # Row 0 of an unrotated ROI is its forward edge, column 0 its left edge.
    assert got[0, 0, 0, 0] > centre[0, 0] and got[0, 1, 0, 0] > centre[0, 1]


def test_cell_head_reads_only_its_cell():
    torch.manual_seed(0)
    spec = get_config("tiny").trajectory
    head = CellTrajectoryHead(4, spec)
    features = torch.randn(2, 4, 8, 8)
    q = ActorQueries(
        batch_index=torch.tensor([1]), class_index=torch.tensor([1]), cell=torch.tensor([[3, 5]]),
        centre=torch.zeros(1, 2), yaw=torch.zeros(1),
    )  # fmt: skip
    out = head(features, q)
    other = features.clone()
    other[1, :, 3, 4] += 1.0
    other[0, :, 3, 5] += 1.0
    torch.testing.assert_close(head(other, q), out)
    other[1, :, 3, 5] += 1.0
    assert not torch.allclose(head(other, q), out)


def test_waypoints_rotate_out_of_the_prediction_frame():
    t = TrajectoryOutput(
        offset=torch.tensor([[[1.0, 0.0], [0.0, 2.0]]]), log_scale=torch.zeros(1, 2, 2),
        frame_yaw=torch.tensor([math.pi / 2]), origin=torch.tensor([[10.0, -1.0]]),
    )  # fmt: skip
    torch.testing.assert_close(t.waypoints(), torch.tensor([[[10.0, 0.0], [8.0, -1.0]]]))
    torch.testing.assert_close(t.scale(), torch.ones(1, 2, 2))


def test_a_speed_scale_turns_each_output_into_that_speeds_travel():
    """speed_scale_mps: waypoint k = output x speed x (k + 1) sweep periods for that class; 0 keeps metres."""
    from dataclasses import replace

    from mvfusenet.model.heads import TrajectoryHeads

    config = get_config("tiny", rroi=False)
    scaled = replace(config, trajectory=replace(config.trajectory, speed_scale_mps=(10.0, 0.0, 5.0)))
    torch.manual_seed(0)
    plain = TrajectoryHeads(config, 4)
    heads = TrajectoryHeads(scaled, 4)
    heads.load_state_dict(plain.state_dict())  # the same weights: no parameter or buffer is saved for the scale
    features = torch.randn(1, 4, 8, 8)
    q = ActorQueries(
        batch_index=torch.zeros(3, dtype=torch.long), class_index=torch.tensor([0, 1, 2]),
        cell=torch.tensor([[1, 1], [2, 2], [3, 3]]), centre=torch.zeros(3, 2), yaw=torch.zeros(3),
    )  # fmt: skip
    a, b = plain(features, q), heads(features, q)
    ahead = torch.arange(1, config.trajectory.horizon + 1) * config.sweep_period_s
    torch.testing.assert_close(b.offset[0], a.offset[0] * (10.0 * ahead)[:, None])
    assert torch.equal(b.offset[1], a.offset[1])  # 0: raw metres, the same bits
    torch.testing.assert_close(b.offset[2], a.offset[2] * (5.0 * ahead)[:, None])
    torch.testing.assert_close(b.log_scale, a.log_scale)
