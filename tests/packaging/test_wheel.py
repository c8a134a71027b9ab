"""The built wheel works outside the repository: it carries the spec, the stop vocabulary,
the scenarios and the checkpoints, and finds them wherever it is installed.

The wheel is built from this checkout and installed, without its dependencies, into a fresh
venv in a temporary folder; that venv reaches the dependencies of the running one through a
``.pth`` file (installing torch again would take minutes and nothing of this project is in
it: the running venv's own editable install is a ``.pth`` of that venv, which a path added
this way does not read). Every command runs from the temporary folder."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, str]]:
    where = tmp_path_factory.mktemp("wheel")
    source = _clean_copy(where / "source")
    wheels = where / "dist"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "-q", "-w", str(wheels), str(source)], check=True, cwd=where)
    (wheel,) = wheels.glob("vita_e-*.whl")
    env_dir = where / "venv"
    venv.create(env_dir, with_pip=False)
    python = env_dir / "bin" / "python"
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps",
                    "-q", str(wheel)], check=True, cwd=where)
    site = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          check=True, capture_output=True, text=True).stdout.strip()
    deps = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    Path(site, "_running_venv_deps.pth").write_text("\n".join(sorted(deps)) + "\n")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["MUJOCO_GL"] = env.get("MUJOCO_GL", "egl")
    return env_dir, env


def _clean_copy(to: Path) -> Path:
    """The checkout's files as git sees them (tracked, and new ones not ignored), links kept as
    links: a build in the checkout itself would reuse its ``build/`` folder, which keeps files
    that an earlier configuration packaged."""
    listed = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT,
                            check=True, capture_output=True).stdout.decode().split("\0")
    for name in filter(None, listed):
        src, dst = ROOT / name, to / name
        if not src.exists() and not src.is_symlink():
            continue  # deleted in the work tree, not yet in git
        dst.parent.mkdir(parents=True, exist_ok=True)
        if src.is_symlink():
            dst.symlink_to(os.readlink(src))
        else:
            shutil.copy2(src, dst)
    return to


def _run(installed: tuple[Path, dict[str, str]], *args: str, cwd: Path) -> subprocess.CompletedProcess:
    env_dir, env = installed
    return subprocess.run([str(env_dir / "bin" / args[0]), *args[1:]], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=600)


def test_the_installed_package_is_the_wheel_and_carries_its_files(installed, tmp_path) -> None:
    env_dir, _ = installed
    r = _run(installed, "python", "-c", (
        "import json, vita_e\n"
        "from vita_e.fsm.spec import DEFAULT_SPEC_PATH, load_spec\n"
        "from vita_e.hearing.stop_phrases import load_vocabulary\n"
        "from vita_e.fsm.shipped_files import spec_file\n"
        "print(json.dumps({'package': vita_e.__file__, 'spec': str(DEFAULT_SPEC_PATH),\n"
        "  'invariants': len(load_spec().invariants), 'stop_words': len(load_vocabulary().stop),\n"
        "  'scenarios': len(list(spec_file('scenarios').glob('*.yaml'))),\n"
        "  'checkpoints': sorted(p.name for p in __import__('pathlib').Path(vita_e.__file__)"
        ".parent.joinpath('policy', 'checkpoints').glob('*.pt'))}))"), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)
    assert Path(got["package"]).is_relative_to(env_dir)  # not this checkout
    assert Path(got["spec"]).is_relative_to(env_dir) and not Path(got["spec"]).is_symlink()
    assert got["invariants"] > 20 and got["stop_words"] > 10 and got["scenarios"] >= 11
    assert got["checkpoints"]


def test_vita_e_verify_runs_from_the_wheel(installed, tmp_path) -> None:
    r = _run(installed, "vita-e", "verify", "--json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    result = json.loads(r.stdout)
    assert result["states"] > 1000 and set(result["invariants"].values()) == {"holds"}


def test_a_shipped_scenario_runs_two_trials_from_the_wheel(installed, tmp_path) -> None:
    r = _run(installed, "vita-e", "scenario", "run", "concurrency", "--trials", "2",
             "--no-picture", "--json", "--out", str(tmp_path / "runs"), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    (scenario,) = json.loads(r.stdout)["scenarios"]
    assert scenario["kind"] == "concurrency" and scenario["trials"] == 2
    records = sorted((tmp_path / "runs" / scenario["name"]).glob("seed*/record.json"))
    assert [p.parent.name for p in records] == ["seed0", "seed1"]
    for p in records:  # each trial ran its whole timeline: the task and the question in it
        record = json.loads(p.read_text())
        assert record["inputs"] and record["ticks"] > 20 and not record["violations"]
