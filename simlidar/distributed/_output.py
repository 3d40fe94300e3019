"""Where a distributed run writes: a local (or shared) directory, or an fsspec URL.

Both sides use these objects: the driver prepares the output and writes the manifest, each task
writes its sequence (they travel to the workers as task arguments, so they hold only names).
"""

from __future__ import annotations

import hashlib
from pathlib import Path

from ..generate import GenerationPlan
from ._common import encode_json
from ._local import LocalOutput
from ._url import UrlOutput

Output = LocalOutput | UrlOutput


def open_output(out: str | Path, plan: GenerationPlan, storage_options: dict | None = None) -> Output:
    """A LocalOutput for a path, a UrlOutput for anything with a scheme (file:// included)."""
    text = str(out)
    if "://" not in text:
        return LocalOutput(str(Path(text).absolute()))  # workers do not run in the driver's directory
    key = hashlib.sha256(encode_json({"url": text, "plan": plan.as_dict()})).hexdigest()[:20]
    return UrlOutput(text, dict(storage_options or {}), key)
