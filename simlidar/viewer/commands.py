"""Command-line wiring (being built)."""

from __future__ import annotations

import argparse


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Nothing registered yet."""
