"""BEV rectangle overlap by separating axes: hand-worked cases and a point-sampling reference."""

import numpy as np
import pytest

from simlidar.geometry import bev_boxes, bev_boxes_overlap, bev_pairs_overlap

SQUARE = [0.0, 0.0, 2.0, 2.0, 0.0]  # 2 m square at the origin


@pytest.mark.parametrize(
    ("b", "expected"),
    [
        ([2.0, 0.0, 2.0, 2.0, 0.0], True),  # side against side: touching counts
        ([2.0 + 1e-9, 0.0, 2.0, 2.0, 0.0], False),  # just separated
        ([2.0, 2.0, 2.0, 2.0, 0.0], True),  # corner against corner
        ([2.0, 2.0 + 1e-9, 2.0, 2.0, 0.0], False),
        ([0.2, -0.1, 0.5, 0.3, 1.0], True),  # contained
        ([0.0, 0.0, 10.0, 10.0, 0.3], True),  # containing
        # A 2 m square turned 45 degrees reaches sqrt(2) from its centre along x: it touches the
        # origin square's side at x = 1 + sqrt(2) = 2.414.
        ([2.40, 0.0, 2.0, 2.0, np.pi / 4], True),
        ([2.43, 0.0, 2.0, 2.0, np.pi / 4], False),
        ([0.0, 0.0, 2.0, 2.0, np.pi / 4], True),  # same centre
    ],
)
def test_hand_worked(b, expected):
    assert bool(bev_boxes_overlap(SQUARE, b)) is expected
    assert bool(bev_boxes_overlap(b, SQUARE)) is expected  # symmetric


def test_separated_only_along_a_rotated_axis():
    # Two thin 4 x 1 m boxes along the diagonal, side by side 3/sqrt(2) = 2.12 m apart: their
    # axis-aligned bounds overlap, only an axis of the boxes themselves separates them.
    a = [0.0, 0.0, 4.0, 1.0, np.pi / 4]
    b = [1.5, -1.5, 4.0, 1.0, np.pi / 4]
    assert not bev_boxes_overlap(a, b)
    assert bev_boxes_overlap(a, [0.5, -0.5, 4.0, 1.0, np.pi / 4])  # 0.71 m apart, widths sum 1 m


def test_shapes():
    a = np.zeros((3, 5)) + SQUARE
    b = np.zeros((4, 5)) + SQUARE
    b[:, 0] = [0.0, 1.5, 2.5, 10.0]
    out = bev_boxes_overlap(a, b)
    assert out.shape == (3, 4) and out.dtype == bool
    np.testing.assert_array_equal(out, [[True, True, False, False]] * 3)
    assert bev_boxes_overlap(SQUARE, b).shape == (4,)
    assert bev_boxes_overlap(a, SQUARE).shape == (3,)
    assert bev_boxes_overlap(SQUARE, SQUARE).shape == ()
    assert bev_boxes_overlap(a, np.zeros((0, 5))).shape == (3, 0)
    # Pairs broadcast like numpy: (T, 1, 5) against (T, N, 5) gives (T, N).
    assert bev_pairs_overlap(np.zeros((6, 1, 5)) + SQUARE, np.zeros((6, 4, 5)) + b).shape == (6, 4)
    with pytest.raises(ValueError, match=r"last dimension of 5 \[x, y, l, w, yaw\]"):
        bev_boxes_overlap(np.zeros(7), SQUARE)


def test_bev_boxes_of_3d_boxes():
    np.testing.assert_array_equal(bev_boxes([[1, 2, 3, 4, 5, 6, 7]]), [[1, 2, 4, 5, 7]])


def _grid_in(box: np.ndarray, spacing: float) -> np.ndarray:
    """Points (M, 2) of a regular grid over the closed rectangle, corners included."""
    x, y, length, width, yaw = box
    u = np.linspace(-length / 2, length / 2, int(np.ceil(length / spacing)) + 1)
    v = np.linspace(-width / 2, width / 2, int(np.ceil(width / spacing)) + 1)
    uu, vv = (g.ravel() for g in np.meshgrid(u, v))
    c, s = np.cos(yaw), np.sin(yaw)
    return np.stack([x + c * uu - s * vv, y + s * uu + c * vv], axis=-1)


def _inside(points: np.ndarray, box: np.ndarray) -> np.ndarray:
    x, y, length, width, yaw = box
    d = points - [x, y]
    c, s = np.cos(yaw), np.sin(yaw)
    return (np.abs(c * d[:, 0] + s * d[:, 1]) <= length / 2) & (np.abs(-s * d[:, 0] + c * d[:, 1]) <= width / 2)


def test_against_point_sampling():
    """A grid point of ``a`` inside ``b`` proves overlap. Conversely, boxes shrunk by ``delta`` on
    every side that still overlap leave a disk of radius ``delta`` in both originals, which a
    grid of spacing ``delta`` cannot miss. The random boxes fall both ways."""
    rng = np.random.default_rng(0)
    n, delta = 300, 0.05
    boxes = np.concatenate(
        [rng.uniform(-3, 3, (n, 2, 2)), rng.uniform(0.3, 4.0, (n, 2, 2)), rng.uniform(-np.pi, np.pi, (n, 2, 1))],
        axis=-1,
    )
    a, b = boxes[:, 0], boxes[:, 1]
    sat = bev_pairs_overlap(a, b)
    shrunk = boxes.copy()
    shrunk[..., 2:4] -= 2 * delta
    sat_shrunk = bev_pairs_overlap(shrunk[:, 0], shrunk[:, 1])
    sampled = np.array([_inside(_grid_in(a[i], delta), b[i]).any() for i in range(n)])
    assert np.all(sat[sampled]), "a witness point means overlap"
    assert np.all(sampled[sat_shrunk]), "overlap with room to spare is found by sampling"
    assert 50 < sat.sum() < n - 50, "both verdicts are exercised"
    np.testing.assert_array_equal(bev_boxes_overlap(a, b).diagonal(), sat)
