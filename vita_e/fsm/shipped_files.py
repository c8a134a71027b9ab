"""The files the package ships beside its code: the interaction spec, the stop vocabulary, the
scenarios, the demo and the utterance sets. In a checkout they are the repository's ``spec/``
(``vita_e/spec_data`` links to it); in an installed wheel they are package data. Found through
``importlib.resources``, so the package works wherever it is installed, from any directory."""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path


def spec_file(*parts: str) -> Path:
    """The path of a shipped file, e.g. ``spec_file("scenarios", "concurrency.yaml")``.

    The package is installed as files (pip installs wheels unpacked), so this is a real path
    that can be read, globbed and given to a child process."""
    where = files("vita_e") / "spec_data"
    for part in parts:
        where = where / part
    return Path(str(where))
