"""Demonstration datasets: a documented, compressed, streaming-friendly layout.

::

    DIR/manifest.json              format name + version, embodiment, rates, cameras, fields
    DIR/episodes.jsonl             one JSON line per finished episode (append-only index)
    DIR/episodes/episode_NNNNNN.npz  one compressed (zip/deflate) archive per episode

Per-episode arrays (``T`` control ticks, ``K`` rendered ticks):

* ``state``  (T, state_dim) float32 - joint positions (rad) + gripper opening (m), before the action
* ``action`` (T, action_dim) float32 - joint targets (rad) + gripper command [0 open, 1 closed]
* ``action_exact`` (T, action_dim) float64 - the actions as executed, unrounded (for exact
  replay): the same as ``action`` for clean demonstrations; for DART-perturbed ones
  (``--perturb``) ``action`` is the expert's clean label and this adds the offset
* ``tick``   (T,) int32, ``time`` (T,) float64 - control tick and sim time of each row
* ``image_<camera>`` (K, H, W, 3) uint8 and ``image_tick`` (K,) int32 - images and their row index
* ``final_qpos`` (nq,) float64 - full simulator state at the end (replay checks it bit for bit)

Streaming: an episode's archive is written to a temporary name and renamed,
then its index line is appended and flushed. A reader iterates the index and
loads one episode at a time; a dataset cut off mid-way is valid up to its
last index line. Datasets are regenerated with ``vita-e robot demos``, never
committed.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from dataclasses import asdict
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from vita_e.errors import InputError
from vita_e.robot.embodiment import EmbodimentSpec
from vita_e.robot.scene import SceneConfig

FORMAT = "vita-e-demos"
VERSION = 1
MANIFEST = "manifest.json"
INDEX = "episodes.jsonl"
EPISODE_DIR = "episodes"


class Manifest(BaseModel):
    """``manifest.json``."""

    model_config = ConfigDict(extra="forbid")

    format: str = FORMAT
    version: int = VERSION
    embodiment: dict[str, object]
    control_hz: float
    physics_dt: float
    cameras: dict[str, tuple[int, int]]  # name -> (H, W)
    image_every: int = Field(ge=1)
    state_names: list[str]
    action_names: list[str]
    fields: dict[str, str]


class EpisodeRecord(BaseModel):
    """One line of ``episodes.jsonl``."""

    model_config = ConfigDict(extra="forbid")

    index: int = Field(ge=0)
    file: str
    task: str
    instruction: str
    seed: int
    scene: SceneConfig
    success: bool
    num_steps: int = Field(ge=0)
    num_images: int = Field(ge=0)
    sim_time: float


FIELD_DOCS = {
    "state": "(T, state_dim) float32: joint positions rad + gripper opening m, before the action",
    "action": "(T, action_dim) float32: joint targets rad + gripper command (0 open, 1 closed)",
    "action_exact": "(T, action_dim) float64: the actions as executed (exact replay); "
                    "differs from action (the label) only in DART-perturbed demonstrations",
    "tick": "(T,) int32 control tick",
    "time": "(T,) float64 sim time s",
    "image_<camera>": "(K, H, W, 3) uint8 RGB",
    "image_tick": "(K,) int32 row index of each image",
    "final_qpos": "(nq,) float64 simulator qpos after the last action",
}


class DatasetWriter:
    """Writes episodes one at a time (see the module docstring for the layout)."""

    def __init__(self, root: str | Path, embodiment: EmbodimentSpec, *, control_hz: float,
                 physics_dt: float, cameras: dict[str, tuple[int, int]], image_every: int,
                 overwrite: bool = False) -> None:
        self.root = Path(root)
        if (self.root / INDEX).exists() and not overwrite:
            raise InputError(f"demos --out {self.root}: already holds a dataset "
                             f"({INDEX} exists); choose a new directory or pass --overwrite")
        try:
            (self.root / EPISODE_DIR).mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(f"demos --out {self.root}: cannot create ({exc.strerror})") from exc
        for old in (self.root / EPISODE_DIR).glob("episode_*.npz"):
            old.unlink()
        manifest = Manifest(
            embodiment={k: (list(v) if isinstance(v, tuple) else v)
                        for k, v in asdict(embodiment).items()},
            control_hz=control_hz, physics_dt=physics_dt, cameras=cameras,
            image_every=image_every,
            state_names=[*embodiment.joint_names, "gripper_opening"],
            action_names=list(embodiment.action_names), fields=FIELD_DOCS)
        (self.root / MANIFEST).write_text(manifest.model_dump_json(indent=2) + "\n")
        self._index = open(self.root / INDEX, "w", encoding="utf-8")  # noqa: SIM115
        self.count = 0

    @staticmethod
    def episode_file(index: int) -> str:
        return f"{EPISODE_DIR}/episode_{index:06d}.npz"

    @staticmethod
    def write_arrays(root: Path, index: int, arrays: dict[str, np.ndarray]) -> str:
        """Write one episode archive atomically; usable from worker processes."""
        rel = DatasetWriter.episode_file(index)
        tmp = root / (rel + ".tmp")
        with open(tmp, "wb") as f:
            np.savez_compressed(f, **arrays)
        os.replace(tmp, root / rel)
        return rel

    def add(self, record: EpisodeRecord) -> None:
        """Append the index line of an episode whose archive is already written."""
        self._index.write(record.model_dump_json() + "\n")
        self._index.flush()
        self.count += 1

    def close(self) -> None:
        self._index.close()

    def __enter__(self) -> DatasetWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class Dataset:
    """Reads a dataset lazily: the index up front, episode arrays on demand."""

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)
        path = self.root / MANIFEST
        try:
            self.manifest = Manifest.model_validate_json(path.read_text())
        except OSError as exc:
            raise InputError(f"dataset {self.root}: cannot read {MANIFEST} ({exc.strerror})") from exc
        except ValidationError as exc:
            raise InputError(f"dataset {path}: invalid manifest: {_first_error(exc)}") from exc
        if self.manifest.format != FORMAT or self.manifest.version != VERSION:
            raise InputError(f"dataset {path}: format {self.manifest.format} v{self.manifest.version}"
                             f", expected {FORMAT} v{VERSION}")
        self.records: list[EpisodeRecord] = []
        try:
            lines = (self.root / INDEX).read_text(encoding="utf-8").splitlines()
        except OSError as exc:
            raise InputError(f"dataset {self.root}: cannot read {INDEX} ({exc.strerror})") from exc
        for n, line in enumerate(lines, 1):
            if not line.strip():
                continue
            try:
                self.records.append(EpisodeRecord.model_validate_json(line))
            except ValidationError as exc:
                raise InputError(f"dataset {self.root / INDEX} line {n}: {_first_error(exc)}") from exc

    def __len__(self) -> int:
        return len(self.records)

    def record(self, index: int) -> EpisodeRecord:
        for r in self.records:
            if r.index == index:
                return r
        raise InputError(f"dataset {self.root}: no episode {index} "
                         f"(has {len(self.records)} episodes, indices "
                         f"{self.records[0].index if self.records else '-'}.."
                         f"{self.records[-1].index if self.records else '-'})")

    def load(self, index: int) -> dict[str, np.ndarray]:
        rec = self.record(index)
        path = self.root / rec.file
        try:
            with np.load(path) as z:
                return {k: z[k] for k in z.files}
        except (OSError, ValueError) as exc:
            raise InputError(f"dataset episode file {path}: cannot load ({exc})") from exc

    def __iter__(self) -> Iterator[tuple[EpisodeRecord, dict[str, np.ndarray]]]:
        for rec in self.records:
            yield rec, self.load(rec.index)


def _first_error(exc: ValidationError) -> str:
    e = exc.errors()[0]
    return f"field {'.'.join(str(x) for x in e['loc']) or '(top level)'}: {e['msg']}"

