"""Which test files execute each line of the mutated modules, so that a mutant runs only the
test files that reach its code.

Why this is sound: the suite is deterministic (``CI=true``: derandomized Hypothesis, no example
database), so a test file that never executes a mutant's lines on the unmutated code runs
exactly as it did there, and passes. Each file is mapped in a process of its own, with fresh
module caches, so a file that only reads a value cached by an earlier file is still seen to
compute it. Subprocesses and forked workers are measured too (``sitecustomize`` starts coverage
in every Python process of the run, each labelled with the test file that started it).

Where the map cannot answer, every file runs: a module whose source changed since it was mapped,
a mutant whose lines hold no statement coverage knows of (a piece of a multi-line expression),
and any test file that is new or changed since the map was made. Code that runs at import time
(module and class bodies, ``def`` lines, default values) is executed by every file that imports
the module, so the map names those files already.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

MAP_VERSION = 1
CONTEXT_ENV = "IMPL_COVERAGE_TEST"  # the test file a process works for: coverage's static context

_SITECUSTOMIZE = '''\
"""impl-mutants coverage map: measure every Python process of a mapped test file."""
import os

if os.environ.get("COVERAGE_PROCESS_START"):
    import coverage

    coverage.process_startup()
'''

_RCFILE = """\
[run]
parallel = True
data_file = {data_file}
source = {source}
concurrency = thread,multiprocessing
context = ${{{context_env}}}
disable_warnings = no-data-collected, module-not-measured, module-imported
"""


def sha_of(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@dataclass(frozen=True)
class ModuleLines:
    sha: str  # sha256 of the module source that was mapped
    statements: frozenset[int]  # lines coverage counts as statements
    runs: dict[int, frozenset[str]]  # line -> the test files that execute it


@dataclass(frozen=True)
class CoverageMap:
    modules: dict[str, ModuleLines]  # module short name -> its lines
    tests: dict[str, str]  # test file -> sha256 of the file that was mapped
    seconds: dict[str, float]  # test file -> seconds its mapping run took (with coverage on)

    # ------------------------------------------------------------------ selection --
    def files_for(self, module: str, source: bytes, start: int, end: int, files: Sequence[str],
                  root: Path) -> list[str] | None:
        """The files of ``files`` (kept in their order) that can observe a change of
        ``source[start:end]`` in ``module``; None when the map cannot tell (run them all)."""
        lines = self.modules.get(module)
        if lines is None or lines.sha != hashlib.sha256(source).hexdigest():
            return None
        first = source.count(b"\n", 0, start) + 1
        last = source.count(b"\n", 0, max(start, end - 1)) + 1
        statements = [n for n in range(first, last + 1) if n in lines.statements]
        if not statements:
            return None
        reach: set[str] = set()
        for n in statements:
            reach |= lines.runs.get(n, frozenset())
        return [f for f in files if f in reach or self.changed(f, root)]

    def changed(self, test_file: str, root: Path) -> bool:
        """A test file new or edited since the map was made (it runs for every mutant)."""
        path = root / test_file
        return test_file not in self.tests or not path.exists() or sha_of(path) != self.tests[test_file]

    def stale_modules(self, modules: dict[str, bytes]) -> list[str]:
        return [m for m, src in modules.items()
                if m not in self.modules or self.modules[m].sha != hashlib.sha256(src).hexdigest()]

    # ---------------------------------------------------------------- persistence --
    def to_json(self) -> dict[str, Any]:
        return {"version": MAP_VERSION, "tests": self.tests, "seconds": self.seconds,
                "modules": {m: {"sha": v.sha, "statements": sorted(v.statements),
                                "runs": {str(n): sorted(fs) for n, fs in sorted(v.runs.items())}}
                            for m, v in self.modules.items()}}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> CoverageMap:
        if data.get("version") != MAP_VERSION:
            raise ValueError(f"map version {data.get('version')!r}, expected {MAP_VERSION}")
        return cls({m: ModuleLines(v["sha"], frozenset(v["statements"]),
                                   {int(n): frozenset(fs) for n, fs in v["runs"].items()})
                    for m, v in data["modules"].items()},
                   dict(data["tests"]), {k: float(s) for k, s in data.get("seconds", {}).items()})


def load(path: Path) -> CoverageMap | None:
    """The map at ``path``, or None when there is none or it cannot be read (it is rebuilt)."""
    try:
        return CoverageMap.from_json(json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError, KeyError, TypeError):
        return None


def build(slot_dir: Path, module_paths: dict[str, str], test_files: Sequence[str],
          pytest_cmd: Callable[[str], list[str]], env: dict[str, str], root: Path, work: Path,
          jobs: int = 1, timeout: float = 3600.0, progress: Callable[[str], None] | None = None
          ) -> CoverageMap:
    """Map every test file, each in its own process, on the unmutated code in ``slot_dir``.

    ``module_paths``: module short name -> path relative to the slot (and to ``root``);
    ``pytest_cmd(test_file)``: the command that runs one test file as the fast stage would.
    A test file that fails or times out on the unmutated code is an error: the map would be
    wrong for it."""
    import coverage  # the dev extra; only the map needs it

    work.mkdir(parents=True, exist_ok=True)
    data_file = work / ".coverage"
    for stale in work.glob(".coverage*"):
        stale.unlink()
    rcfile = work / "coveragerc"
    rcfile.write_text(_RCFILE.format(data_file=data_file, source=slot_dir / "vita_e" / "fsm",
                                     context_env=CONTEXT_ENV), encoding="utf-8")
    (slot_dir / "sitecustomize.py").write_text(_SITECUSTOMIZE, encoding="utf-8")
    seconds: dict[str, float] = {}

    def one(test_file: str) -> None:
        run_env = dict(env, COVERAGE_PROCESS_START=str(rcfile), **{CONTEXT_ENV: test_file})
        t0 = time.monotonic()
        proc = subprocess.run(pytest_cmd(test_file), cwd=root, env=run_env, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, timeout=timeout, check=False)
        seconds[test_file] = round(time.monotonic() - t0, 2)
        if proc.returncode not in (0, 5):  # 5: everything in it deselected
            tail = proc.stdout.strip().splitlines()[-1:] or [""]
            raise RuntimeError(f"{test_file} fails on the unmutated code under coverage "
                               f"(exit {proc.returncode}): {tail[0][:200]}")
        if progress:
            progress(f"# coverage map: {test_file} in {seconds[test_file]:.1f}s")

    try:
        if jobs <= 1:
            for f in test_files:
                one(f)
        else:
            from concurrent.futures import ThreadPoolExecutor

            with ThreadPoolExecutor(jobs) as pool:
                list(pool.map(one, test_files))
    finally:
        (slot_dir / "sitecustomize.py").unlink(missing_ok=True)

    cov = coverage.Coverage(config_file=str(rcfile))
    cov.combine(strict=True)
    data = cov.get_data()
    modules: dict[str, ModuleLines] = {}
    for short, rel in module_paths.items():
        measured = str(slot_dir / rel)
        _, statements, _, _, _ = cov.analysis2(measured)
        by_line = data.contexts_by_lineno(measured) if measured in data.measured_files() else {}
        runs = {int(n): frozenset(c for c in ctx if c) for n, ctx in by_line.items()}
        modules[short] = ModuleLines(sha_of(root / rel), frozenset(statements), runs)
    tests = {f: sha_of(root / f) for f in test_files}
    return CoverageMap(modules, tests, seconds)


def save(cmap: CoverageMap, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(cmap.to_json()), encoding="utf-8")
    os.replace(tmp, path)


if __name__ == "__main__":  # pragma: no cover - use tools/impl_mutants.py coverage-map
    sys.exit("run: python tools/impl_mutants.py coverage-map")
