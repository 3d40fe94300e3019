import numpy as np
import pytest
from world_nets import write_straight_net

from simlidar.classes import Semantic
from simlidar.world import MapLayers, WorldParams, build_static_world, materials, read_network
from simlidar.world.areas import AreaBit
from simlidar.world.network import LaneKind

STATIC = {
    Semantic.ROAD,
    Semantic.SIDEWALK,
    Semantic.CROSSING,
    Semantic.KERB,
    Semantic.TERRAIN,
    Semantic.BUILDING,
    Semantic.VEGETATION,
    Semantic.POLE,
}
P = WorldParams()


def _faces(world, cls):
    return world.mesh.vertices[world.mesh.faces[world.mesh.semantic == cls]]  # (F, 3, 3)


def _normals(tri):
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    return n / np.linalg.norm(n, axis=1, keepdims=True)


def _distance_to_polyline(points, line):
    a, b = line[:-1, :2], line[1:, :2]
    d = b - a
    t = np.clip(np.einsum("psc,sc->ps", points[:, None] - a[None], d) / np.sum(d * d, axis=1), 0, 1)
    nearest = a[None] + t[..., None] * d[None]
    return np.min(np.linalg.norm(points[:, None] - nearest, axis=-1), axis=1)


@pytest.fixture(scope="module")
def straight_world(straight_net):
    return build_static_world(straight_net, seed=0)


@pytest.fixture(scope="module")
def grid_map(grid_network):
    return MapLayers.from_network(grid_network, resolution=0.1)


def test_every_face_labelled_with_a_static_class_and_a_plausible_reflectivity(grid_world):
    m = grid_world.mesh
    assert {Semantic(int(s)) for s in np.unique(m.semantic)} == STATIC
    assert m.reflectivity.min() > 0 and m.reflectivity.max() <= 1
    for cls, lo, hi in [
        (Semantic.ROAD, 0.1, 0.7),  # asphalt and lane paint
        (Semantic.SIDEWALK, 0.25, 0.35),
        (Semantic.TERRAIN, 0.3, 0.5),
        (Semantic.BUILDING, 0.15, 0.5),
        (Semantic.VEGETATION, 0.3, 0.6),
        (Semantic.CROSSING, 0.1, 0.8),
    ]:
        r = m.reflectivity[m.semantic == cls]
        assert lo <= r.min() and r.max() <= hi, cls
    crossing = np.unique(m.reflectivity[m.semantic == Semantic.CROSSING])
    np.testing.assert_allclose(crossing, [materials.ASPHALT, materials.ROAD_PAINT], rtol=1e-6)  # zebra


def test_triangle_budget(grid_world):
    counts = grid_world.class_counts()
    assert 3_000 < grid_world.mesh.num_faces < 60_000, counts
    assert counts[Semantic.BUILDING] >= 10 * 20  # tens of buildings (10 to 20 faces each)
    assert counts[Semantic.VEGETATION] >= 94 * 20 and counts[Semantic.POLE] >= 46 * 10
    np.testing.assert_array_equal(grid_world.bounds, grid_world.mesh.bounds())


def test_straight_road_surfaces_lie_where_the_lanes_are(straight_world):
    road = _faces(straight_world, Semantic.ROAD).reshape(-1, 3)
    assert road[:, 0].min() == pytest.approx(0) and road[:, 0].max() == pytest.approx(100)
    assert road[:, 1].min() == pytest.approx(-2) and road[:, 1].max() == pytest.approx(2)
    m = straight_world.mesh
    paint = (m.semantic == Semantic.ROAD) & np.isclose(m.reflectivity, materials.ROAD_PAINT)
    asphalt = m.vertices[m.faces[(m.semantic == Semantic.ROAD) & ~paint]].reshape(-1, 3)
    assert np.all(asphalt[:, 2] == 0)
    # one lane with a sidewalk on its right: only the solid line inside its left edge is painted
    line = m.vertices[m.faces[paint]].reshape(-1, 3)
    np.testing.assert_allclose(line[:, 2], P.paint_lift)
    assert line[:, 1].min() == pytest.approx(2 - 0.15 - 0.12) and line[:, 1].max() == pytest.approx(2 - 0.15)
    side = _faces(straight_world, Semantic.SIDEWALK).reshape(-1, 3)
    assert side[:, 1].min() == pytest.approx(-4) and side[:, 1].max() == pytest.approx(-2)
    np.testing.assert_allclose(side[:, 2], P.kerb_height)
    assert np.all(_normals(_faces(straight_world, Semantic.ROAD))[:, 2] > 0.999)  # facing up
    terrain = _faces(straight_world, Semantic.TERRAIN).reshape(-1, 3)
    np.testing.assert_allclose(terrain[:, 2], -P.terrain_drop)
    assert terrain[:, 0].min() <= -P.terrain_margin and terrain[:, 0].max() >= 100 + P.terrain_margin


def test_straight_road_kerb_runs_along_the_carriageway(straight_world):
    kerb = _faces(straight_world, Semantic.KERB)
    assert np.all(np.abs(_normals(kerb)[:, 2]) < 1e-9)  # vertical
    tops = kerb.reshape(-1, 3)
    assert tops[:, 2].max() == pytest.approx(P.kerb_height)
    assert tops[:, 2].min() < -P.terrain_drop  # reaches below road and terrain: no gap under it
    # the wall on the road side: at y = -2, spanning the whole road, facing the road (+y)
    on_road_side = np.all(np.abs(kerb[:, :, 1] + 2) < 1e-9, axis=1)
    assert on_road_side.any()
    span = kerb[on_road_side][:, :, 0]
    assert span.min() == pytest.approx(0) and span.max() == pytest.approx(100)
    assert np.all(_normals(kerb[on_road_side])[:, 1] > 0.999)


def test_heights_follow_the_network(tmp_path):
    world = build_static_world(write_straight_net(tmp_path / "slope.net.xml", z=5.0), seed=0)
    road = _faces(world, Semantic.ROAD).reshape(-1, 3)
    np.testing.assert_allclose(road[:, 2], road[:, 0] * 5 / 100, atol=P.paint_lift + 1e-9)
    side = _faces(world, Semantic.SIDEWALK).reshape(-1, 3)
    np.testing.assert_allclose(side[:, 2], side[:, 0] * 5 / 100 + P.kerb_height, atol=1e-9)
    # the terrain follows the nearest network height (so it rises with the road) and stays below it
    terrain = _faces(world, Semantic.TERRAIN).reshape(-1, 3)
    assert terrain[:, 2].max() == pytest.approx(5 - P.terrain_drop)
    near = (terrain[:, 0] >= 0) & (terrain[:, 0] <= 100) & (np.abs(terrain[:, 1]) < 30)
    assert np.all(terrain[near, 2] <= terrain[near, 0] * 5 / 100 + 1.0)


def test_grid_road_triangles_lie_within_lanes_or_junctions(grid_world, grid_network):
    from simlidar.world.polygons import points_in_polygon

    tri = _faces(grid_world, Semantic.ROAD)
    # the centroid and points just inside each corner
    c = tri.mean(axis=1, keepdims=True)
    pts = np.concatenate([c, c + 0.98 * (tri - c)], axis=1).reshape(-1, 3)[:, :2]
    inside = np.zeros(len(pts), bool)
    for lane in grid_network.of_kind(LaneKind.VEHICLE, internal=False):
        inside |= _distance_to_polyline(pts, lane.points) <= 0.5 * lane.width + 1e-6
    for ring in grid_network.junctions:
        inside |= points_in_polygon(pts, ring)
    assert inside.all()


def test_buildings_stay_off_roads_and_sidewalks(grid_world, grid_map):
    tri = _faces(grid_world, Semantic.BUILDING)
    roofs = tri[_normals(tri)[:, 2] > 0.99]
    c = roofs.mean(axis=1, keepdims=True)
    pts = np.concatenate([c, c + 0.99 * (roofs - c)], axis=1).reshape(-1, 3)[:, :2]
    bits = grid_map.grid.sample(grid_map.areas, pts)
    occupied = AreaBit.DRIVABLE | AreaBit.SIDEWALK | AreaBit.CROSSING | AreaBit.RESERVED
    assert not np.any(bits & occupied)
    # and the same seen through the public BEV raster, around the grid's centre junction
    pose = np.eye(4)
    pose[:2, 3] = 100.0
    layers = grid_map.rasterize(pose, 200.0, 0.5)
    assert layers[0].any() and layers[4].any()


def test_poles_and_trees_stand_on_sidewalks(grid_world, grid_map):
    for cls in (Semantic.POLE, Semantic.VEGETATION):
        v = _faces(grid_world, cls).reshape(-1, 3)
        feet = v[v[:, 2] < P.kerb_height + 0.05]
        assert len(feet)
        assert np.all(grid_map.grid.sample(grid_map.areas, feet[:, :2]) & AreaBit.SIDEWALK), cls


def test_kerbs_face_away_from_sidewalks(grid_world, grid_map):
    kerb = _faces(grid_world, Semantic.KERB)
    n = _normals(kerb)
    assert np.all(np.abs(n[:, 2]) < 1e-6)
    top = kerb[:, :, 2].max(axis=1)
    assert np.allclose(top, P.kerb_height)
    probe = kerb.mean(axis=1)[:, :2] + 0.3 * n[:, :2]
    assert not np.any(grid_map.grid.sample(grid_map.areas, probe) & AreaBit.SIDEWALK)
    # a good part of them separate sidewalk and carriageway
    assert np.mean(grid_map.grid.sample(grid_map.areas, probe) & AreaBit.DRIVABLE != 0) > 0.3


def test_crossings_sit_just_above_the_road(grid_world):
    v = _faces(grid_world, Semantic.CROSSING).reshape(-1, 3)
    np.testing.assert_allclose(v[:, 2], P.crossing_lift)
    assert 0 < P.crossing_lift < P.kerb_height


def test_build_is_deterministic_per_seed(grid_network, grid_world):
    again = build_static_world(grid_network, seed=0)
    for name in ("vertices", "faces", "semantic", "reflectivity"):
        np.testing.assert_array_equal(getattr(again.mesh, name), getattr(grid_world.mesh, name))
    other = build_static_world(grid_network, seed=1)
    road_a, road_b = _faces(grid_world, Semantic.ROAD), _faces(other, Semantic.ROAD)
    np.testing.assert_array_equal(road_a, road_b)  # the network part does not depend on the seed
    b_a, b_b = _faces(grid_world, Semantic.BUILDING), _faces(other, Semantic.BUILDING)
    assert b_a.shape != b_b.shape or not np.array_equal(b_a, b_b)


def test_world_from_a_path_equals_world_from_a_network(straight_net, straight_world):
    world = build_static_world(read_network(straight_net), seed=0)
    np.testing.assert_array_equal(world.mesh.vertices, straight_world.mesh.vertices)
    assert world.net_sha256 == straight_world.net_sha256


@pytest.mark.parametrize("bad", [{"kerb_height": 0.0}, {"crossing_lift": 0.2}, {"terrain_cell": -1.0}])
def test_bad_params_are_rejected(bad):
    with pytest.raises(ValueError, match=next(iter(bad))):
        WorldParams(**bad)


def test_rays_from_above_hit_what_the_map_says(grid_world, grid_map):
    """Ray consistency: straight down, the first ground surface hit is the map's class there.

    Crossings must win over the junction under them, sidewalks over the junction corners under
    walking areas, the road over the terrain below it. Points within 0.15 m of an area edge, and
    rays stopped by a building, tree or pole, are left out.
    """
    from simlidar.raycast import RayCaster

    def expected(xy):
        b = grid_map.grid.sample(grid_map.areas, xy)
        return np.select(
            [(b & AreaBit.CROSSING) > 0, (b & AreaBit.SIDEWALK) > 0, (b & AreaBit.DRIVABLE) > 0],
            [Semantic.CROSSING, Semantic.SIDEWALK, Semantic.ROAD],
            Semantic.TERRAIN,
        )

    xy = np.random.default_rng(0).uniform(-10, 210, (20_000, 2))
    caster = RayCaster(grid_world.mesh, origin=np.array([100.0, 100.0, 0.0]))
    origins = np.column_stack([xy - 100.0, np.full(len(xy), 60.0)]).astype(np.float32)
    down = np.tile(np.array([[0, 0, -1]], np.float32), (len(xy), 1))
    _, prim = caster.cast(origins, down)
    assert np.all(prim >= 0)  # the terrain closes the world: nothing falls through
    hit = grid_world.mesh.semantic[prim]
    want = expected(xy)
    stable = np.all([expected(xy + off) == want for off in ([0.15, 0], [-0.15, 0], [0, 0.15], [0, -0.15])], axis=0)
    ground = np.isin(hit, [Semantic.ROAD, Semantic.SIDEWALK, Semantic.CROSSING, Semantic.KERB, Semantic.TERRAIN])
    checked = stable & ground
    assert checked.sum() > 5_000
    for cls in (Semantic.ROAD, Semantic.SIDEWALK, Semantic.CROSSING, Semantic.TERRAIN):
        assert np.any(checked & (want == cls)), cls
    np.testing.assert_array_equal(hit[checked], want[checked])


def test_a_world_style_builds_sparser_and_barer_streets(grid_network, grid_world):
    """interior_fill 0 and tree_probability 0 (a scenario's [world]): fewer buildings, no trees."""
    from simlidar.classes import Semantic
    from simlidar.world.builder import WorldParams, build_static_world

    bare = build_static_world(
        grid_network, seed=0,
        params=WorldParams.styled(interior_fill=0.0, tall_fraction=0.1, storeys=(2, 8), tree_probability=0.0,
                                  light_spacing=30.0),
    )  # fmt: skip

    def faces(world, cls):
        return int((world.mesh.semantic == cls).sum())

    assert faces(grid_world, Semantic.VEGETATION) > 0 and faces(bare, Semantic.VEGETATION) == 0
    assert 0 < faces(bare, Semantic.BUILDING) < faces(grid_world, Semantic.BUILDING)
