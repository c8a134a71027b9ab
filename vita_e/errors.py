"""Errors the CLI turns into one-line messages and exit code 2 (no traceback).

Raise :class:`InputError` for anything wrong with what a user gave us: a file,
a field, a value, a flag. The message must name *what* and *where*.
"""

from __future__ import annotations


class InputError(Exception):
    """Bad user input (file, field, value, flag). The CLI prints it on one line and exits 2."""

    def __init__(self, message: str) -> None:
        super().__init__(" ".join(message.split()))


def positive(value: int, flag: str, upper: int = 1_000_000) -> int:
    """A count from the command line: 1..upper, else an :class:`InputError` naming the flag."""
    if not 1 <= value <= upper:
        raise InputError(f"{flag} {value}: must be between 1 and {upper}")
    return value
