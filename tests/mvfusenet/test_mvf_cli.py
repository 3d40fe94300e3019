"""The mvfusenet command: bench output and one-line errors."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from mvfusenet.cli import main
from simlidar.errors import InputError

KEYS = {"config", "temporal", "backbone", "strategy", "params", "macs", "latency_ms", "device"}


def test_bench_json_one_object_per_line(capsys):
    assert main(["bench", "--config", "tiny", "--json", "--warmup", "0", "--repeats", "1", "--device", "cpu"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 1
    row = json.loads(lines[0])
    assert set(row) == KEYS
    assert row["config"] == "tiny" and row["device"] == "cpu"
    assert (row["temporal"], row["backbone"], row["strategy"]) == ("both", "both", "sequential")
    assert row["params"] > 0 and row["macs"] > 0 and row["latency_ms"] > 0


def test_bench_variant_flags(capsys):
    args = ["bench", "--config", "tiny", "--json", "--warmup", "0", "--repeats", "1", "--device", "cpu"]
    assert main([*args, "--temporal", "bev", "--backbone", "rv", "--strategy", "one-shot"]) == 0
    row = json.loads(capsys.readouterr().out)
    assert (row["temporal"], row["backbone"], row["strategy"]) == ("bev", "rv", "one-shot")


@pytest.mark.parametrize(
    "args",
    [
        ["bench", "--config", "nope"],
        ["bench", "--temporal", "range"],
        ["bench", "--repeats", "0"],
        ["bench", "--all-variants", "--temporal", "rv"],
    ],
)
def test_bad_arguments_one_line_nonzero(args, mvf_cli):
    proc = mvf_cli(*args)
    assert proc.returncode == 2
    assert proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("mvfusenet: error:"), proc.stderr


def test_the_installed_command_refuses_an_unknown_subcommand():
    """The real entry point, in a fresh interpreter (the other tests call main in-process)."""
    proc = subprocess.run([sys.executable, "-m", "mvfusenet.cli", "frobnicate"], capture_output=True, text=True)
    assert proc.returncode == 2 and proc.stdout == ""
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("mvfusenet: error:"), proc.stderr


def test_bench_backward_pass(capsys):
    args = ["bench", "--config", "tiny", "--json", "--warmup", "0", "--repeats", "1", "--device", "cpu", "--backward"]
    assert main(args) == 0
    row = json.loads(capsys.readouterr().out)
    assert set(row) == KEYS | {"pass"} and row["pass"] == "forward+backward"


@pytest.mark.parametrize("error", [ValueError("a bug"), RuntimeError("a bug")])
def test_a_bug_shows_its_traceback(monkeypatch, error, capsys):
    import mvfusenet.cli

    def broken(args):
        raise error

    monkeypatch.setattr(mvfusenet.cli, "_bench", broken)
    with pytest.raises(type(error), match="a bug"):
        mvfusenet.cli.main(["bench", "--config", "tiny"])

    def refusing(args):
        raise InputError("bad input")

    monkeypatch.setattr(mvfusenet.cli, "_bench", refusing)
    assert mvfusenet.cli.main(["bench", "--config", "tiny"]) == 2
    assert capsys.readouterr().err.strip() == "mvfusenet: error: bad input"
