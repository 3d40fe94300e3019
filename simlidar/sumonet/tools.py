"""Running SUMO's command-line tools and making their XML outputs reproducible.

The tools come from the pinned ``eclipse-sumo`` package, the same release as libsumo: traffic is
only reproducible within one SUMO release.

Every XML file SUMO writes starts with a comment holding the date and time of the run and the
tool's full configuration (with the absolute paths it was given). Both break byte-identity
(same seed, different day or directory -> different bytes), so :func:`replace_generated_header`
swaps that comment for a fixed one.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

from ..errors import ExternalError

__all__ = ["SumoToolError", "replace_generated_header", "run_tool", "tool_path"]


class SumoToolError(ExternalError):
    """A SUMO tool failed; the message holds its command line and what it printed."""


def tool_path(name: str) -> Path:
    """Absolute path of a SUMO binary (``netgenerate``, ``duarouter``, ``sumo``, ...)."""
    candidates = []
    try:
        import sumo  # the eclipse-sumo wheel

        candidates.append(Path(sumo.SUMO_HOME) / "bin" / name)
    except ImportError:
        pass
    if os.environ.get("SUMO_HOME"):
        candidates.append(Path(os.environ["SUMO_HOME"]) / "bin" / name)
    for path in candidates:
        if path.is_file() and os.access(path, os.X_OK):
            return path
    found = shutil.which(name)
    if found:
        return Path(found)
    raise SumoToolError(f"SUMO tool '{name}' not found (install eclipse-sumo or set SUMO_HOME)")


def run_tool(name: str, args: list[str], *, cwd: Path) -> str:
    """Run a SUMO tool in ``cwd``; returns its output, raises :class:`SumoToolError` on failure."""
    cmd = [str(tool_path(name)), *args]
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        text = (proc.stderr + proc.stdout).strip()
        raise SumoToolError(f"{name} failed (exit {proc.returncode}): {' '.join(cmd)}\n{text}")
    return proc.stdout + proc.stderr


# The first comment after the XML declaration: "<!-- generated on <date> by Eclipse SUMO ... -->".
_HEADER = re.compile(rb"\A(<\?xml[^>]*\?>\s*)<!--.*?-->", re.DOTALL)


def replace_generated_header(path: Path, note: str) -> None:
    """Replace SUMO's dated header comment in ``path`` (rewritten in place) by ``<!-- note -->``."""
    if "--" in note:
        raise ValueError("an XML comment cannot contain '--'")
    data = path.read_bytes()
    new, count = _HEADER.subn(lambda m: m.group(1) + f"<!-- {note} -->".encode(), data, count=1)
    if count != 1:
        raise SumoToolError(f"{path}: no SUMO header comment found to replace")
    path.write_bytes(new)
