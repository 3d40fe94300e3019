"""Finding Ray: the optional import, a fast reachability check of a cluster address, and ray.init."""

from __future__ import annotations

import contextlib
import logging
import socket
from collections.abc import Iterator
from types import ModuleType

from ..generate import GenerationError

INSTALL_HINT = "pip install 'simlidar[distributed]'"
GCS_PORT = 6379  # `ray start --head`'s default
CLIENT_PORT = 10001  # Ray Client's default (ray://)


def import_ray() -> ModuleType:
    """Ray, or a GenerationError that says how to install it (fsspec comes with the same extra)."""
    try:
        import fsspec  # noqa: F401
        import ray
    except ImportError as exc:
        raise GenerationError(f"--ray needs Ray and fsspec, which are not installed ({exc}): {INSTALL_HINT}") from None
    return ray


def _host_port(address: str) -> tuple[str, int] | None:
    """(host, port) of a cluster address; None for "auto" (Ray finds the local cluster itself)."""
    text = address.strip()
    if text == "auto":
        return None
    client = text.startswith("ray://")
    text = text.removeprefix("ray://").rstrip("/")
    host, sep, port = text.rpartition(":")
    if not sep or "]" in port:  # no port given (an IPv6 literal's colons are inside brackets)
        host, port = text, str(CLIENT_PORT if client else GCS_PORT)
    host = host.strip("[]")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise GenerationError(f"--ray {address}: not a Ray address (HOST:PORT, ray://HOST:PORT or auto)")
    return host, int(port)


def probe(address: str, timeout: float) -> None:
    """Fail in ``timeout`` seconds if nothing listens at ``address``.

    ray.init itself retries an unreachable cluster for minutes before it gives up, and writes
    nothing useful meanwhile; a plain TCP connection answers in a moment.
    """
    target = _host_port(address)
    if target is None:
        return
    try:
        with socket.create_connection(target, timeout=timeout):
            pass
    except OSError as exc:
        raise GenerationError(
            f"cannot reach the Ray cluster at {address} ({exc or 'timed out'}): is `ray start --head` running "
            "there, and is the address HOST:PORT of its head node (or ray://HOST:10001 for Ray Client)?"
        ) from None


@contextlib.contextmanager
def ray_session(ray: ModuleType, address: str | None, num_cpus: int | None, timeout: float) -> Iterator[bool]:
    """Ray connected for the body: the caller's own if it has one, else a local Ray or ``address``.

    Yields whether this call started it; only then is it shut down afterwards.
    """
    if address is not None:
        probe(address, timeout)
    if ray.is_initialized():
        yield False
        return
    options = {
        "include_dashboard": False,
        "log_to_driver": False,  # SUMO's chatter from every worker would bury the progress bar
        "logging_level": logging.WARNING,
    }
    if address is None:
        ray.init(num_cpus=num_cpus, **options)
    else:
        try:
            ray.init(address=address, **options)
        except (ConnectionError, RuntimeError) as exc:
            raise GenerationError(f"cannot connect to the Ray cluster at {address}: {exc}") from None
    try:
        yield True
    finally:
        ray.shutdown()
