"""``python -m simlidar.precompile``: tools/setup.sh runs it (so every CI run exercises both parts); here
its command line."""

from simlidar import precompile


def test_an_unknown_part_is_refused_with_the_usage(capsys):
    assert precompile.main(["everything"]) == 2
    assert "usage: python -m simlidar.precompile [world|sensor]" in capsys.readouterr().err
    assert precompile.main(["world", "sensor"]) == 2


def test_a_part_that_fails_is_named(monkeypatch, capsys):
    class Failing:
        def __init__(self, args):
            self.part = args[-1]

        def wait(self):
            return 1 if self.part == "sensor" else 0

    monkeypatch.setattr(precompile.subprocess, "Popen", Failing)
    assert precompile.main([]) == 1
    assert "the sensor kernels did not compile" in capsys.readouterr().err
