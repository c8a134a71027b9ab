"""The top-level command line: a bare ``vita-e`` prints what it can do."""

from __future__ import annotations

import subprocess
import sys


def test_a_bare_vita_e_prints_its_usage_and_every_command() -> None:
    r = subprocess.run([sys.executable, "-m", "vita_e"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stderr == ""
    assert r.stdout.startswith("usage: vita-e")
    for command in ("verify", "trace", "robot", "train", "eval", "demo", "scenario", "serve",
                    "client"):
        assert command in r.stdout
    assert "``" not in r.stdout  # plain text, not reStructuredText


def _commands(parser, path=("vita-e",)):
    import argparse

    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _commands(sub, (*path, name))


def test_every_option_of_every_command_has_help_and_shows_its_default() -> None:
    from vita_e.cli import build_parser

    unexplained, no_default = [], []
    for path, parser in _commands(build_parser()):
        text = " ".join(parser.format_help().split())
        for action in parser._actions:
            if action.dest == "help" or action.__class__.__name__ == "_SubParsersAction" \
                    or action.help == "==SUPPRESS==":  # hidden on purpose (tests' own options)
                continue
            name = action.option_strings[0] if action.option_strings else action.dest
            if not (action.help or "").strip():
                unexplained.append(f"{' '.join(path)} {name}")
            default = action.default
            if default is not None and default is not False and action.nargs != 0 \
                    and "default" not in (action.help or ""):
                shown = " ".join(map(str, default)) if isinstance(default, list | tuple) else str(default)
                if f"(default: {shown})" not in text:
                    no_default.append(f"{' '.join(path)} {name} ({shown})")
    assert not unexplained, unexplained
    assert not no_default, no_default


def test_verify_loads_neither_numpy_nor_the_runtime_before_it_starts() -> None:
    """`vita-e verify` parses its arguments with the verifier's own area only: the other areas
    import numpy and the runtime to name their choices, which verify never uses."""
    code = ("import sys; from vita_e.cli import build_parser; "
            "args = build_parser('verify').parse_args(['verify', '--json']); "
            "print(args.func.__module__, sorted(m for m in ('numpy', 'torch', 'mujoco', 'vita_e.runtime') "
            "if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["vita_e.fsm.cli", "[]"]


def test_a_later_area_s_command_and_an_unknown_one_see_every_area_they_need() -> None:
    from vita_e.cli import build_parser

    later = build_parser("scenario").parse_args(["scenario", "run", "concurrency"])
    assert later.command == "scenario" and later.files == ["concurrency"]
    r = subprocess.run([sys.executable, "-m", "vita_e", "nosuch"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    for command in ("verify", "scenario", "serve", "client"):  # the error lists every command
        assert command in r.stderr
