"""`simlidar closed-loop --ray`: the episodes as Ray tasks give the local run's report, byte for byte."""

import pytest

from simlidar.cli import main


@pytest.mark.xdist_group("ray")  # the worker that holds the local Ray (the generate --ray tests use it too)
def test_the_report_on_ray_is_the_local_one(tmp_path, local_ray):
    # two draws of the stopped car's place; the careless policy hits it in both: failure GIFs as well
    args = ["closed-loop", "suite/stopped-vehicle", "--policy", "constant-speed", "--episodes", "2"]
    assert main([*args, "--out", str(tmp_path / "local")]) == 0
    assert main([*args, "--out", str(tmp_path / "ray"), "--ray"]) == 0  # on the Ray this process has
    local = sorted(p.relative_to(tmp_path / "local") for p in (tmp_path / "local").rglob("*") if p.is_file())
    on_ray = sorted(p.relative_to(tmp_path / "ray") for p in (tmp_path / "ray").rglob("*") if p.is_file())
    assert local == on_ray and any(p.suffix == ".gif" for p in local)
    for rel in local:
        assert (tmp_path / "ray" / rel).read_bytes() == (tmp_path / "local" / rel).read_bytes(), rel
