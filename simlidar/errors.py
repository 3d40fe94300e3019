"""What a user did wrong, and what failed outside this code: the errors the command lines answer in one line.

``simlidar`` and ``mvfusenet`` print an :class:`InputError` (a file, an option, a scenario or a dataset
that cannot be used; the message names it) or an :class:`ExternalError` (a SUMO tool, a Ray cluster or an
object store that failed; the message says what it said) as one line and exit with status 2. Any other
exception is a bug: it shows its traceback.
"""

from __future__ import annotations

__all__ = ["ExternalError", "InputError", "UsageError"]


class InputError(ValueError):
    """Bad input (a file, an option, a scenario, a dataset): the message names the culprit."""


class UsageError(InputError):
    """A command-line option that cannot be used as given."""


class ExternalError(RuntimeError):
    """A program or service outside this code failed; the message holds what it reported."""
