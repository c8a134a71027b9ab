"""Errors the CLI turns into one-line messages and exit code 2 (no traceback).

Raise :class:`InputError` for anything wrong with what a user gave us: a file,
a field, a value, a flag. The message must name *what* and *where*.
"""

from __future__ import annotations


class InputError(Exception):
    """Bad user input (file, field, value, flag). The CLI prints it on one line and exits 2."""

    def __init__(self, message: str) -> None:
        super().__init__(" ".join(message.split()))
