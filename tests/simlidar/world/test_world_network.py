import re

import numpy as np
import pytest
from world_nets import write_straight_net

from simlidar.world.network import LaneKind, NetworkError, RoadSide, read_network


def test_grid_network_kinds(grid_network):
    normal = [ln for ln in grid_network.lanes if not ln.internal]
    kinds = {k: sum(ln.kind == k for ln in grid_network.lanes) for k in LaneKind}
    assert kinds[LaneKind.VEHICLE] > 0 and kinds[LaneKind.SIDEWALK] > 0
    assert kinds[LaneKind.CROSSING] > 0 and kinds[LaneKind.WALKINGAREA] > 0
    # netgenerate puts the sidewalk at index 0 (rightmost): the carriageway is on its left
    sidewalks = [ln for ln in normal if ln.kind == LaneKind.SIDEWALK]
    assert all(ln.index == 0 and ln.road_side == RoadSide.LEFT for ln in sidewalks)
    assert all(ln.width == pytest.approx(2.0) for ln in sidewalks)
    assert all(ln.width == pytest.approx(3.2) for ln in normal if ln.kind == LaneKind.VEHICLE)  # SUMO default
    assert len(grid_network.junctions) == 9
    assert len(grid_network.sha256) == 64
    np.testing.assert_allclose(grid_network.bounds_xy, [[-5.2, -5.2], [205.2, 205.2]], atol=0.5)
    assert not grid_network.has_z


def test_heights_from_the_network(tmp_path):
    net = read_network(write_straight_net(tmp_path / "slope.net.xml", z=5.0))
    lane = next(ln for ln in net.lanes if ln.kind == LaneKind.VEHICLE)
    np.testing.assert_allclose(lane.points, [[0, 0, 0], [100, 0, 5]])
    assert net.has_z
    assert not net.junctions  # dead ends have no area


def test_missing_file_is_named(tmp_path):
    missing = tmp_path / "nope.net.xml"
    with pytest.raises(FileNotFoundError, match=re.escape(str(missing))):
        read_network(missing)


@pytest.mark.parametrize(
    ("content", "why"),
    [
        ("<net><edge id='e'><lane id='e_0'", "truncated XML"),
        ("this is not xml", "not XML"),
        ('<net version="1.20"><location netOffset="0,0" convBoundary="0,0,1,1" origBoundary="0,0,1,1" '
         'projParameter="!"/></net>', "no lanes"),
    ],
)  # fmt: skip
def test_malformed_file_is_named(tmp_path, content, why):
    bad = tmp_path / "bad.net.xml"
    bad.write_text(content)
    with pytest.raises(NetworkError, match=re.escape(str(bad))):
        read_network(bad)


def test_edges_read_in_one_pass_are_the_per_lane_offsets(grid_network):
    """The edges primed at read (two array passes) are bit for bit what each lane computes alone."""
    from simlidar.world.polygons import offset_polyline

    for lane in grid_network.lanes:
        left, right = lane.edges
        assert not left.flags.writeable and not right.flags.writeable
        np.testing.assert_array_equal(left, offset_polyline(lane.points, 0.5 * lane.width))
        np.testing.assert_array_equal(right, offset_polyline(lane.points, -0.5 * lane.width))
