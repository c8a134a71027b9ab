from __future__ import annotations

import itertools
import math

import pytest
from pydantic import ValidationError

from vita_e.errors import InputError
from vita_e.robot.embodiment import PANDA
from vita_e.robot.scene import (
    CATALOGUE,
    GAP,
    CameraConfig,
    ObjectPlacement,
    SceneConfig,
    build_scene_spec,
    make_scene,
    sample_scene,
)


def test_sampling_is_seeded_and_keeps_required_objects() -> None:
    assert sample_scene(7) == sample_scene(7)
    assert any(sample_scene(s) != sample_scene(7) for s in range(3))
    for seed in range(30):
        sc = sample_scene(seed, required=("toy", "basket"))
        assert {"toy", "basket"} <= set(sc.object_names)


def test_sampled_scenes_vary_in_presence_and_never_overlap() -> None:
    seen_missing = set()
    for seed in range(40):
        sc = sample_scene(seed)
        seen_missing |= {"can", "toy", "basket", "plate"} - set(sc.object_names)
        for a, b in itertools.combinations(sc.objects, 2):
            gap = math.hypot(a.x - b.x, a.y - b.y)
            assert gap >= CATALOGUE[a.name].footprint + CATALOGUE[b.name].footprint + GAP - 1e-9
    assert seen_missing == {"can", "toy", "basket", "plate"}  # each is sometimes absent


def test_explicit_object_list_including_missing_objects() -> None:
    sc = make_scene(["toy", "plate"], seed=3)
    assert sc.object_names == ("toy", "plate") and not sc.has("can")
    empty = make_scene([], seed=3)
    model = build_scene_spec(empty, PANDA).compile()
    assert model.nbody > 5
    with pytest.raises(InputError, match="'can' is not in this scene"):
        sc.placement("can")


def test_unknown_or_duplicate_objects_are_rejected() -> None:
    with pytest.raises(InputError, match="unknown object 'banana'"):
        make_scene(["can", "banana"], seed=0)
    with pytest.raises(InputError, match="required objects"):
        sample_scene(0, required=("spoon",))
    with pytest.raises(ValidationError, match="listed twice"):
        SceneConfig(objects=(ObjectPlacement(name="can", x=0.5, y=0.0),
                             ObjectPlacement(name="can", x=0.6, y=0.1)))


def test_scene_config_round_trips_through_json() -> None:
    sc = sample_scene(11)
    assert SceneConfig.model_validate_json(sc.model_dump_json()) == sc


def test_camera_sizes_are_validated() -> None:
    with pytest.raises(InputError, match="camera front"):
        CameraConfig(front_size=(4, 4))
