# SPDX-License-Identifier: Apache-2.0
"""Scene.field equals `clay field --json` bit for bit (value, winning component, gradient)
on every example model, under both blending rules, for any layout of the input array."""

import glob
import os

import numpy as np
import pytest

import clay
from clay_support import EXAMPLES, cli_json, example

MODELS = sorted(glob.glob(os.path.join(EXAMPLES, "*.model")))


def probe_points(scene, seed=7):
    """A lattice over the bounds of influence (just past them too) and random points."""
    lo, hi = scene.bounds
    pad = 0.1 * (hi - lo)
    axes = [np.linspace(lo[a] - pad[a], hi[a] + pad[a], 7) for a in range(3)]
    lattice = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    rng = np.random.default_rng(seed)
    random = lo + (hi - lo) * rng.random((150, 3))
    return np.concatenate([lattice, random])


def reference(model, points, tmp_path, blending="conditional"):
    pts = tmp_path / "points.txt"
    pts.write_text("".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in points))
    return cli_json("field", model, "--points", pts, "--json", "--blending", blending)


def assert_equal_to_cli(scene, points, expected):
    values, components, gradients = scene.field(points)
    names = [c.name for c in scene.components]
    assert len(expected) == len(points)
    for i, e in enumerate(expected):
        assert list(points[i]) == e["p"]
        assert values[i] == e["value"], (i, values[i], e["value"])  # bit for bit
        assert (names[components[i]] if components[i] >= 0 else None) == e["component"]
        assert list(gradients[i]) == e["gradient"], i


@pytest.mark.parametrize("model", MODELS, ids=os.path.basename)
def test_values_components_and_gradients_equal_clay_field(model, tmp_path):
    scene = clay.load_model(model)
    points = probe_points(scene)
    expected = reference(model, points, tmp_path)
    assert any(e["component"] for e in expected), "the probe misses the surface"
    assert_equal_to_cli(scene, points, expected)


def test_naive_blending_equals_clay_field_naive(tmp_path):
    model = example("hip-legs.model")  # Fig 3.19: where the naive rule differs
    scene = clay.load_model(model)
    lo, hi = scene.bounds
    points = lo + (hi - lo) * np.random.default_rng(11).random((3000, 3))
    expected = reference(model, points, tmp_path, "naive")
    values, _, _ = scene.field(points, blending="naive")
    assert [e["value"] for e in expected] == list(values)
    # The rules differ somewhere on this probe, so the option is really passed on.
    assert list(scene.field(points)[0]) != list(values)


def test_any_array_layout_gives_the_same_values():
    scene = clay.load_model(example("dancer.model"))
    points = probe_points(scene)
    expected = scene.field(points)
    strided = np.zeros((len(points), 6))
    strided[:, ::2] = points
    for other in (np.asfortranarray(points), strided[:, ::2], points[::-1][::-1]):
        for got, want in zip(scene.field(other), expected):
            assert np.array_equal(got, want)
    # float32 is converted once to float64, then evaluated as that.
    as32 = points.astype(np.float32)
    for got, want in zip(scene.field(as32), scene.field(as32.astype(np.float64))):
        assert np.array_equal(got, want)


def test_results_are_new_writable_arrays_of_the_right_shapes():
    scene = clay.load_model(example("dancer.model"))
    values, components, gradients = scene.field(np.zeros((4, 3)))
    assert values.shape == (4,) and values.dtype == np.float64
    assert components.shape == (4,) and components.dtype == np.int32
    assert gradients.shape == (4, 3) and gradients.dtype == np.float64
    values[0] = 1.0  # owned by the caller
    empty = scene.field(np.zeros((0, 3)))
    assert [a.shape for a in empty] == [(0,), (0,), (0, 3)]


def test_any_array_like_of_numbers_is_taken():
    # The signature says ArrayLike: lists, big-endian and integer arrays are converted once.
    scene = clay.load_model(example("dancer.model"))
    points = np.array([[0.0, 10.0, 0.0], [1.0, 2.0, 3.0]])
    want = scene.field(points)
    for other in (points.tolist(), points.astype(">f8"), points.astype(np.float32),
                  [[0, 10, 0], [1, 2, 3]]):
        got = scene.field(other)
        for a, b in zip(got, want):
            assert np.array_equal(a, b)


def test_bad_points_are_refused():
    scene = clay.load_model(example("dancer.model"))
    with pytest.raises(TypeError, match=r"expected an \(N, 3\) array.*got shape \(3, 2\)"):
        scene.field(np.zeros((3, 2)))
    with pytest.raises(TypeError, match=r"expected an \(N, 3\) array"):
        scene.field([["a", "b", "c"]])
    bad = np.zeros((5, 3))
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match=r"points\[3\] is not finite"):
        scene.field(bad)
    with pytest.raises(ValueError, match="blending 'soft'"):
        scene.field(np.zeros((1, 3)), blending="soft")


@pytest.mark.parametrize("contact", ["contact max", "contact max smooth 0.8",
                                     "contact sum smooth 0.8"])
def test_contact_rules_reach_scene_field(contact, tmp_path):
    # `contact max` and the rim blend live in the core field that Scene.field calls: the
    # three-ball junction (a cavity under the thesis's sum) is inside under max, and every
    # value equals clay field's on the same script bit for bit.
    with open(example("collision-three.model")) as f:
        text = f.read()
    model = tmp_path / "three.model"
    model.write_text(text.replace("iso 0.5", f"iso 0.5\n{contact}", 1))
    scene = clay.load_model(str(model))
    thesis = clay.load_model(example("collision-three.model"))
    centre = np.zeros((1, 3))
    assert thesis.field(centre)[0][0] < 0.5  # the cavity of `contact sum`
    if "max" in contact:
        assert scene.field(centre)[0][0] >= 0.5
    points = probe_points(scene)
    expected = reference(str(model), points, tmp_path)
    assert_equal_to_cli(scene, points, expected)
    if "smooth" in contact:
        # The blend changes the field near the rims: not the plain rule's values.
        plain = clay.load_model(example("collision-three.model")).field(points)[0]
        assert any(v != p for v, p in zip(scene.field(points)[0], plain))
