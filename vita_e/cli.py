"""The ``vita-e`` command line. Each area registers its own sub-commands.

Sub-command modules expose ``register(subparsers)``; each parser sets
``func=callable(args) -> int``. :class:`vita_e.errors.InputError` becomes a
one-line message on stderr and exit code 2.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from vita_e.errors import InputError

# Modules that contribute sub-commands, imported lazily so `vita-e verify`
# never pays for mujoco or torch.
_COMMAND_MODULES: tuple[str, ...] = (
    "vita_e.fsm.cli",
    "vita_e.robot.cli",
    "vita_e.policy.cli",
    "vita_e.scenario.cli",
    "vita_e.server.cli",
)


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # usage errors: one line, exit 2
        self.exit(2, f"{self.prog}: error: {message}\n")


class _HelpFormatter(argparse.HelpFormatter):
    """Every option's help ends with its default, unless it names the default itself."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        default = action.default
        if "default" in text or default is None or default is False or default == argparse.SUPPRESS \
                or action.nargs == 0:
            return text
        shown = " ".join(map(str, default)) if isinstance(default, list | tuple) else str(default)
        return f"{text} (default: {shown.replace('%', '%%')})"


def _explained(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = _HelpFormatter
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                _explained(sub)


DESCRIPTION = ("VITA-E: a robot that sees, hears, speaks and acts at the same time, and whose "
               "speech and motion can be interrupted at any moment. `vita-e COMMAND --help` "
               "tells more of each command.")


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The whole command line; with ``command``, only up to the area that registers it.

    Registering an area imports it, and some areas import numpy or the runtime to name
    their choices: `vita-e verify` then waits for modules it never uses. A command no area
    registers gets the whole parser, so its error and the help list every command."""
    parser = _Parser(prog="vita-e", description=DESCRIPTION)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    import importlib

    for name in _COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:  # an area not installed (e.g. robot extras)
            if exc.name and name.startswith(exc.name):
                continue
            raise
        module.register(sub)
        if command is not None and command in sub.choices:
            break
    _explained(parser)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(argv[0] if argv else None)
    if not argv:  # a bare `vita-e`: what it can do, not an error
        parser.print_help()
        return 0
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except InputError as exc:
        print(f"vita-e: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
