"""Deterministic record tokens: 32 hex digits (like nuScenes'), a hash of what the record is."""

from __future__ import annotations

import hashlib

__all__ = ["token"]


def token(*parts: object) -> str:
    """32-hex token of ``parts`` (e.g. dataset identity, table, sequence, frame, track): same parts, same token."""
    text = "/".join(str(p) for p in parts)
    return hashlib.blake2b(text.encode(), digest_size=16).hexdigest()
