# Setup is part of each target: a fresh machine needs only `make run` or `make test`.
# torch is pinned exactly (torch==2.13.0): any range admits a newer CUDA build of several GB.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-$(shell cat pyproject.toml | cksum | cut -d' ' -f1)

.PHONY: setup run test verify verify-deep lint bench models

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet torch==2.13.0
	$(BIN)/python -m pip install --quiet -e '.[dev,models]'
	rm -f $(VENV)/.installed-* && touch $(STAMP)

setup: $(STAMP)

# The main job: one narrated session with the shipped models in the MuJoCo scene (question,
# action, question while acting, switch with retraction, stop, a task to [END]); writes the
# camera video, the timeline picture, the trace and the record under runs/demo/.
run: $(STAMP)
	MUJOCO_GL=$${MUJOCO_GL:-egl} $(BIN)/vita-e demo --out runs/demo

test: $(STAMP)
	MUJOCO_GL=$${MUJOCO_GL:-egl} $(BIN)/python -m pytest

verify: $(STAMP)
	$(BIN)/vita-e verify

# Every focused world of the checker, each exhaustively (minutes; the test suite runs it too).
verify-deep: $(STAMP)
	$(BIN)/vita-e verify --deep

lint: $(STAMP)
	$(BIN)/ruff check vita_e tests benchmarks tools

# Regenerate the shipped checkpoints from scratch (demonstrations, data, both models).
# Measured on the 2-core CPU: see docs/models.md.
models: $(STAMP)
	MUJOCO_GL=$${MUJOCO_GL:-egl} $(BIN)/vita-e robot demos --task all --episodes 300 \
	    --image-every 8 --out data/demos --overwrite --quiet
	MUJOCO_GL=$${MUJOCO_GL:-egl} $(BIN)/vita-e robot demos --task all --episodes 150 --seed 300 \
	    --image-every 8 --perturb 0.02 --workers 2 --out data/demos_dart --overwrite --quiet
	MUJOCO_GL=$${MUJOCO_GL:-egl} $(BIN)/vita-e data controller --demos data/demos --out data/controller \
	    --hidden-from vita_e/policy/checkpoints/controller.pt
	$(BIN)/vita-e train controller --data data/controller --run runs/controller
	$(BIN)/vita-e train expert --demos data/demos data/demos_dart --run runs/expert

bench: $(STAMP)
	$(BIN)/python benchmarks/core_events.py
	$(BIN)/python benchmarks/verify_time.py

# Implementation mutants: plant faults in vita_e/fsm/{core,machines,spec,events,atoms,monitors,
# vocabulary}.py and run the verification suite against each (hours for all of them; narrow it:
# make impl-mutants IMPL_MUTANTS_ARGS='--module core --sample 60 --seed 0 --resume').
IMPL_MUTANTS_ARGS ?=
.PHONY: impl-mutants
impl-mutants: $(STAMP)
	nice -n 10 $(BIN)/python tools/impl_mutants.py run $(IMPL_MUTANTS_ARGS)
