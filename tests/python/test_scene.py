# SPDX-License-Identifier: Apache-2.0
"""Scene describes what `clay info --json` prints: components (names, objects, colours),
the primitives in world space as NumPy arrays, blendable pairs and bounds."""

import numpy as np
import pytest

import clay
from clay_support import cli_json, example


@pytest.fixture(scope="module")
def dancer():
    return clay.load_model(example("dancer.model")), cli_json("info", example("dancer.model"),
                                                              "--json")


def test_to_json_is_clay_info_json(dancer):
    scene, info = dancer
    assert scene.to_json() == info
    assert scene.iso == info["iso"]
    assert scene.source_file == example("dancer.model")


def test_components_match_clay_info(dancer):
    scene, info = dancer
    listed = [(o["name"], c) for o in info["objects"] for c in o["components"]]
    assert [c.name for c in scene.components] == [c["name"] for _, c in listed]
    assert [c.object for c in scene.components] == [o for o, _ in listed]
    assert [c.joint for c in scene.components] == [c["joint"] for _, c in listed]
    assert [list(c.colour) for c in scene.components] == [c["colour"] for _, c in listed]
    assert scene.objects == [o["name"] for o in info["objects"]]
    for i, c in enumerate(scene.components):
        assert c.index == i and scene.component_index(c.name) == i
    with pytest.raises(KeyError, match="did you mean 'Dancer/head'"):
        scene.component_index("Dancer/hed")
    with pytest.raises(KeyError, match="no component 'Nobody/at_all'"):
        scene.component_index("Nobody/at_all")


def test_primitives_are_world_space_arrays_matching_clay_info(dancer):
    scene, info = dancer
    prims = scene.primitives
    rows = [(ci, p) for ci, (_, c) in enumerate(
        (o, c) for o in info["objects"] for c in o["components"]) for p in c["primitives"]]
    assert len(prims) == len(rows) == prims.center.shape[0]
    assert prims.center.shape == prims.end.shape == (len(rows), 3)
    assert np.array_equal(prims.center, [p["center"] for _, p in rows])
    assert np.array_equal(prims.radius, [p["radius"] for _, p in rows])
    assert np.array_equal(prims.strength, [p["strength"] for _, p in rows])
    assert prims.potential == [p["potential"] for _, p in rows]
    assert np.array_equal(prims.component, [ci for ci, _ in rows])
    ends = [p.get("segment_end") for _, p in rows]
    assert list(prims.segment) == [e is not None for e in ends]
    for k, e in enumerate(ends):
        assert list(prims.end[k]) == (e if e is not None else list(prims.center[k]))
    for c in scene.components:  # each component's rows are its own
        rows_of = prims.component[c.first_primitive:c.first_primitive + c.primitive_count]
        assert np.all(rows_of == c.index)
    with pytest.raises(ValueError):
        prims.center[0, 0] = 1.0  # read-only: a scene is immutable


def test_blendable_pairs_and_bounds(dancer):
    scene, info = dancer
    names = [c.name for c in scene.components]
    assert [[names[a], names[b]] for a, b in scene.blendable] == info["blendable"]
    assert scene.bounds.tolist() == [info["bounds"]["min"], info["bounds"]["max"]]
    values = scene.field(np.array([info["bounds"]["min"], info["bounds"]["max"]]) * 1.01)[0]
    assert list(values) == [0.0, 0.0]


def test_scenes_animations_and_caches_say_what_they_are():
    scene = clay.load_model(example("dancer.model"))
    assert repr(scene).startswith("<clay.Scene '")
    jump = clay.Animation(scene, example("dancer-jump.anim"))
    assert repr(jump) == f"<clay.Animation: frames 0-{jump.frames[-1]}, {jump.flesh_count} flesh primitives>"
    cache = clay.MotionCache(example("dancer-sway.motion.jsonl"))
    frames = cache.frames
    assert repr(cache) == (f"<clay.MotionCache '{example('dancer-sway.motion.jsonl')}': "
                           f"frames {frames[0]}-{frames[-1]}>")
