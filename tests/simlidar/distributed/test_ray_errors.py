"""generate_on_ray's refusals that need no Ray running: no Ray installed, an unreachable cluster."""

from __future__ import annotations

import sys
import time

import pytest

from simlidar.generate import GenerationError

pytest.importorskip("ray")


def test_missing_ray_says_how_to_install_it(monkeypatch, tmp_path, tiny_scenario, tiny_plan, capsys):
    from simlidar import cli
    from simlidar.distributed import generate_on_ray

    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` raises ImportError
    with pytest.raises(GenerationError, match=r"pip install 'simlidar\[distributed\]'"):
        generate_on_ray(tmp_path / "ds", tiny_plan())
    code = cli.main(["generate", str(tiny_scenario), "--out", str(tmp_path / "cli"), "--ray", "--quiet"])
    assert code == 2
    assert "pip install 'simlidar[distributed]'" in capsys.readouterr().err
    assert not (tmp_path / "ds").exists() and not (tmp_path / "cli").exists()


@pytest.mark.parametrize("address", ["127.0.0.1:1", "ray://127.0.0.1:1"])
def test_unreachable_cluster_fails_fast_and_writes_nothing(tmp_path, tiny_plan, address):
    import ray

    from simlidar.distributed import generate_on_ray

    had_ray = ray.is_initialized()  # the session's local Ray, on the xdist worker of the "ray" group
    for out in (tmp_path / "ds", (tmp_path / "url").as_uri()):
        start = time.monotonic()
        with pytest.raises(GenerationError, match=f"cannot reach the Ray cluster at {address}"):
            generate_on_ray(out, tiny_plan(), address=address)
        assert time.monotonic() - start < 10
    assert list(tmp_path.iterdir()) == []
    assert ray.is_initialized() == had_ray, "a failed connection leaves no Ray behind"


def test_malformed_address_is_named(tmp_path, tiny_plan):
    from simlidar.distributed import generate_on_ray

    with pytest.raises(GenerationError, match="not a Ray address"):
        generate_on_ray(tmp_path / "ds", tiny_plan(), address="head:port")
    assert not (tmp_path / "ds").exists()
