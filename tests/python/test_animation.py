# SPDX-License-Identifier: Apache-2.0
"""Animation runs a script as `clay animate` does (same frames bit for bit, with --set and
--knob overrides) and MotionCache reads a cache back; .scene(t) is a Scene."""

import numpy as np
import pytest

import clay
from clay_support import cli, example

MODEL = example("dancer.model")
ANIM = example("dancer-jump-hair.anim")


def cache_primitives(path):
    """Per frame, the primitives' centres in file order, from the JSON lines."""
    import json
    with open(path) as f:
        lines = [json.loads(line) for line in f if line.strip()]
    return {line["frame"]: line for line in lines[1:]}


def scene_rows(scene):
    names = [c.name for c in scene.components]
    p = scene.primitives
    return sorted((names[p.component[i]], tuple(p.center[i]), p.radius[i], p.strength[i])
                  for i in range(len(p)))


def line_rows(line):
    return sorted((q["component"], tuple(q["center"]), q["radius"], q["strength"])
                  for q in line["primitives"])


@pytest.fixture(scope="module")
def jump_cache(tmp_path_factory):
    out = tmp_path_factory.mktemp("anim") / "jump.jsonl"
    cli("animate", MODEL, ANIM, "--frames", "0-6", "-o", out, "--knob", "follow_through=0.5",
        "--set", "damping 0.9")
    return out


def test_animation_frames_equal_clay_animate(jump_cache):
    animation = clay.Animation(MODEL, ANIM, sets=["damping 0.9"],
                               knobs={"follow_through": 0.5}, frames=(0, 6))
    assert animation.frames == range(0, 7)
    assert animation.flesh_count > 0
    expected = cache_primitives(jump_cache)
    for t in animation.frames:
        assert scene_rows(animation.scene(t)) == line_rows(expected[t]), t
    assert animation.last_report["frame"] == 6
    again = animation.scene(2)  # back in time: restarts from the rest pose
    assert scene_rows(again) == line_rows(expected[2])


def test_overrides_change_the_frames(jump_cache):
    plain = clay.Animation(clay.load_model(MODEL), ANIM, frames="0-6")
    expected = cache_primitives(jump_cache)
    assert scene_rows(plain.scene(6)) != line_rows(expected[6])


def test_motion_cache_reads_back_what_clay_animate_wrote(jump_cache):
    cache = clay.MotionCache(jump_cache)  # the model named in its header
    assert cache.frames == range(0, 7) and cache.model_name == MODEL
    expected = cache_primitives(jump_cache)
    for t in cache.frames:
        assert scene_rows(cache.scene(t)) == line_rows(expected[t])
    bundled = clay.MotionCache(example("dancer-sway.motion.jsonl"))  # beside-the-cache lookup
    assert len(bundled.frames) > 1
    with pytest.raises(IndexError):
        cache.scene(7)


def test_a_cache_frames_field_is_what_clay_bake_samples(jump_cache, tmp_path):
    """The in-process field of a cache frame, at the voxel centres of the frame `clay bake
    --motion` wrote, is the baked raw field (read back with pyopenvdb). The sampler sums
    each component's field its own way (per leaf, in its own order), so they agree to
    rounding, not bit for bit: that is `clay field`'s promise (test_field.py)."""
    import pyopenvdb

    voxel = 0.5
    out = tmp_path / "f.vdb"
    cli("bake", MODEL, "--motion", jump_cache, "--frames", "4", "--voxel", voxel, "-o", out,
        "--grids", "field", "-q")
    # `field` is the raw ABC field where bakes write it; before, `density` was.
    grid_name = "field" if _has_grid(out, "field") else "density"
    grid = pyopenvdb.read(str(out), grid_name)
    ijk, baked = [], []
    for item in grid.citerOnValues():
        if item["min"] == item["max"]:  # a voxel, not a tile
            ijk.append(item["min"])
            baked.append(item["value"])
    assert len(ijk) > 1000
    scene = clay.MotionCache(jump_cache, model=MODEL).scene(4)
    values = scene.field(np.asarray(ijk, dtype=np.float64) * voxel)[0]
    baked = np.asarray(baked, dtype=np.float64)
    assert np.max(np.abs(values - baked)) <= 1e-6 * np.max(np.abs(baked))


def _has_grid(path, name):
    import pyopenvdb
    try:
        pyopenvdb.readGridMetadata(str(path), name)
        return True
    except (KeyError, ValueError, RuntimeError, TypeError):
        return False


def test_lennard_jones_force_is_the_simulators():
    """Fig 4.13's curve: a(D) (b1/D^m - b2/D^n) D with b2 = b1 r^(n-m), a(D) = (1 -
    (D/Dc)^2)^2 (anim/flesh_motion.h): zero at the equilibrium and beyond the cut-off,
    repelling closer, attracting farther."""
    r = 2.0
    assert clay.lennard_jones_force(r, r) == pytest.approx(0.0, abs=1e-12)
    for d in (1.2, 1.6, 3.0, 4.5):
        a = (1 - (d / (2.5 * r)) ** 2) ** 2
        want = a * (10 / d ** 2 - 10 * r ** 2 / d ** 4) * d
        assert clay.lennard_jones_force(d, r) == pytest.approx(want, rel=1e-12)
    assert clay.lennard_jones_force(1.5, r) < 0 < clay.lennard_jones_force(2.5, r)
    assert clay.lennard_jones_force(5.0, r) == 0.0
    assert clay.lennard_jones_force(5.5, r, n=12, m=6, cutoff=3) != 0.0
    with pytest.raises(ValueError):
        clay.lennard_jones_force(1.0, r, n=2, m=2)
    with pytest.raises(ValueError):
        clay.lennard_jones_force(-1.0, r)


def test_flesh_samples_trace_the_generation_and_the_kept_ones_are_the_flesh():
    """Figs 4.2-4.3's top rows: every sample of the generation; the kept ones are exactly
    the flesh primitives the animation makes, and each coat sample starts on its parent's
    area of influence."""
    rest = clay.load_model(example("stickleg.model"))
    a = clay.Animation(rest, example("stickleg-jump.anim"))
    samples = a.flesh_samples()
    kept = [s for s in samples if s["outcome"] == "kept"]
    assert len(kept) == a.flesh_count
    assert len(samples) > len(kept)
    assert {s["outcome"] for s in samples} <= {"kept", "starts inside", "no crossing",
                                               "other component", "suppressed"}
    p = rest.primitives
    for s in samples:
        assert not s["strand"]
        c = p.center[s["parent"]]
        if p.segment[s["parent"]]:
            c = (c + p.end[s["parent"]]) / 2
        assert np.linalg.norm(np.subtract(s["start"], c)) == pytest.approx(p.radius[s["parent"]])
