# SPDX-License-Identifier: Apache-2.0
"""Clay's frames in a real Blender: the bpy module (Blender 4.2 LTS, pinned in
requirements-blender.txt) of .venv-blender, which scripts/setup-blender.sh makes and
scripts/test.sh exports as CLAY_BLENDER_PYTHON. tests/python/blender_probe.py runs there,
imports each bake the way a user would (Blender's own OpenVDB and USD importers,
clay.blender, the add-on zip) and reports what Blender made of it; these tests check it
against the files: which file each scene frame loads (0-based, 1-based and 1001 bakes), the
grids Blender reads, the world box Z-up against pyopenvdb's bounds, the velocity settings,
the material, the USD mesh's vertices and colours per frame, and tiny Cycles renders: the
silhouette against pyopenvdb's density, colour from Cd and the blur along vel.
CLAY_BLENDER_RENDER=1 is the full form: all 31 frames at voxel 0.3, bigger renders. Without
a Blender (no .venv-blender and CLAY_BLENDER_PYTHON unset, or scripts/test.sh run with
CLAY_BLENDER=0) the Blender tests are skipped; with CLAY_BLENDER_PYTHON set and not runnable
they fail."""

import json
import math
import os
import re
import sys
import zipfile

import numpy as np
import pytest
from clay_support import SRC, cli, example, run

MODEL = example("dancer.model")
ANIM = example("dancer-jump-hair.anim")
#: The full form (CLAY_BLENDER_RENDER=1): every frame of the jump at a finer voxel, and
#: renders of 128 pixels and 64 samples. The fast form, what CI runs: three frames, 64 and 16.
FULL = os.environ.get("CLAY_BLENDER_RENDER") == "1"
VOXEL = "0.3" if FULL else "0.6"
#: The three numberings a shot uses: from 0 (Clay's default), from 1 (Blender's), film 1001.
OFFSETS = (0, 1, 1001)
#: Animation frames baked (from 0, so the 1-based bake is numbered from 1).
ANIM_FRAMES = (0, 30) if FULL else (0, 2)
PROBE = os.path.join(os.path.dirname(__file__), "blender_probe.py")
PACKAGE = os.path.join(SRC, "python")


def blender_python():
    if os.environ.get("CLAY_BLENDER_SKIP") == "1":
        pytest.skip("CLAY_BLENDER=0: scripts/test.sh set up no Blender")
    given = os.environ.get("CLAY_BLENDER_PYTHON")
    if given:
        assert os.access(given, os.X_OK), f"CLAY_BLENDER_PYTHON={given} is not runnable"
        return given
    default = os.path.join(SRC, ".venv-blender", "bin", "python")
    if not os.access(default, os.X_OK):
        pytest.skip("no Blender: scripts/setup-blender.sh makes .venv-blender")
    return default


def blender_env(home):
    """Blender's user files (preferences, the add-on addon_install copies) in the test's
    directory, not the user's."""
    env = dict(os.environ)
    env["BLENDER_USER_SCRIPTS"] = str(home / "scripts")
    env["BLENDER_USER_CONFIG"] = str(home / "config")
    env["PYTHONNOUSERSITE"] = "1"
    env.pop("PYTHONPATH", None)
    return env


def source_env():
    """This checkout's python/ first on the path (clay.blender needs no clay._core)."""
    return {**os.environ, "PYTHONPATH": PACKAGE}


def probe(python, jobs, work, name):
    jobs_path, out_path = work / f"{name}.jobs.json", work / f"{name}.out.json"
    jobs_path.write_text(json.dumps(jobs))
    done = run(python, PROBE, jobs_path, out_path, env=blender_env(work), timeout=900)
    assert done.returncode == 0, f"blender_probe.py exited {done.returncode}:\n" + (
        done.stderr[-4000:] + done.stdout[-1000:])
    return json.loads(out_path.read_text())


def first_frame(offset):
    return ANIM_FRAMES[0] + offset


def frame_files(offset):
    return [first_frame(offset) + i for i in range(ANIM_FRAMES[1] - ANIM_FRAMES[0] + 1)]


def name_of(offset, number):
    return f"b{offset}.{number:04d}.vdb"


def scene_frames(offset):
    """The scene frames probed: the sequence's, and one either side (which must be empty)."""
    files = frame_files(offset)
    return [files[0] - 1, *files, files[-1] + 1]


@pytest.fixture(scope="module")
def bakes(tmp_path_factory):
    """The same three frames baked under each numbering, a stage each (clay bake --usd),
    and for the 1001 bake its meshes, a stage with them and a stage of the meshes alone."""
    d = tmp_path_factory.mktemp("blender")
    cli("animate", MODEL, ANIM, "-o", d / "m.jsonl", "-q")
    for offset in OFFSETS:
        cli("bake", MODEL, "--motion", d / "m.jsonl", "--voxel", VOXEL,
            "--frames", f"{ANIM_FRAMES[0]}-{ANIM_FRAMES[1]}", "--frame-offset", offset,
            "-o", d / f"b{offset}" / f"b{offset}.####.vdb", "--usd", d / f"b{offset}" /
            f"b{offset}.usda", "-q")
    seq = d / "b1001"
    cli("mesh", seq / "b1001.####.vdb", "-o", seq / "b1001.####.ply", "-q")
    cli("usd", seq / "b1001.####.vdb", "-o", seq / "mesh.usda", "--meshes",
        seq / "b1001.####.ply", "-q")
    cli("usd", "--meshes", seq / "b1001.####.ply", "-o", seq / "alone.usda", "-q")
    zip_path = d / "clay_blender.zip"
    done = run(sys.executable, "-m", "clay.blender", "zip", zip_path, env=source_env())
    assert done.returncode == 0, done.stderr
    return d


@pytest.fixture(scope="module")
def results(bakes):
    """Every import, in one Blender process (a fresh empty scene each)."""
    python = blender_python()
    jobs = []
    for offset in OFFSETS:
        seq = bakes / f"b{offset}"
        files = [str(seq / name_of(offset, n)) for n in frame_files(offset)]
        frames = scene_frames(offset)
        jobs += [
            {"kind": "clay", "package": PACKAGE, "path": str(seq / f"b{offset}.####.vdb"),
             "frames": frames, "offset": offset},
            {"kind": "native", "files": files, "frames": [1, *frames], "offset": offset},
            {"kind": "usd", "path": str(seq / f"b{offset}.usda"), "frames": frames,
             "offset": offset},
            {"kind": "clay-usd", "package": PACKAGE, "path": str(seq / f"b{offset}.usda"),
             "frames": frames, "offset": offset},
        ]
    jobs.append({"kind": "usd", "path": str(bakes / "b1001" / "mesh.usda"),
                 "frames": frame_files(1001), "offset": 1001, "mesh": True})
    jobs.append({"kind": "usd", "path": str(bakes / "b1001" / "alone.usda"),
                 "frames": frame_files(1001), "offset": 1001, "mesh": "alone"})
    jobs.append({"kind": "addon", "zip": str(bakes / "clay_blender.zip"),
                 "path": str(bakes / "b1001" / name_of(1001, 1001)),
                 "frames": scene_frames(1001), "offset": 1001})
    out = probe(python, jobs, bakes, "imports")
    return {(j["kind"], j["offset"], j.get("mesh", False)): r
            for j, r in zip(jobs, out, strict=True)}


def loads(volume, frame):
    """The file scene frame `frame` loads (or asks for, if it is missing), else None."""
    f = volume["frames"][str(frame)]
    if f["file"]:
        return f["file"]
    m = re.match(r"(.*\.vdb) not found", f["error"] or "")
    return m.group(1) if m else None


def only_volume(result):
    assert len(result["volumes"]) == 1, result["objects"]
    return result["volumes"][0]


def bounds(path):
    """The clay-space box of the float and vector grids' active voxels (Blender's box is
    theirs), read by pyopenvdb (the independent reader; pyopenvdb 10 has no int32 grids)."""
    import pyopenvdb
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for name in ("density", "surface", "Cd", "vel"):
        grid = pyopenvdb.read(str(path), name)
        a, b = grid.evalActiveVoxelBoundingBox()
        lo = np.minimum(lo, grid.transform.indexToWorld((a[0] - 0.5, a[1] - 0.5, a[2] - 0.5)))
        hi = np.maximum(hi, grid.transform.indexToWorld((b[0] + 0.5, b[1] + 0.5, b[2] + 0.5)))
    return lo, hi


# clay.blender and its add-on ----------------------------------------------------------------

@pytest.mark.parametrize("offset", OFFSETS)
def test_clay_blender_loads_each_frame_on_its_scene_frame(results, offset):
    v = only_volume(results["clay", offset, False])
    files = frame_files(offset)
    assert v["is_sequence"] and v["sequence_mode"] == "CLIP"
    assert v["frame_start"] == files[0]  # the first file's `frame` metadata
    for n in files:
        assert loads(v, n) == name_of(offset, n)
        assert v["frames"][str(n)]["loaded"], v["frames"][str(n)]
        assert {"density", "Cd", "vel"} <= set(v["frames"][str(n)]["grids"])
    assert not v["frames"][str(files[0] - 1)]["loaded"]
    assert not v["frames"][str(files[-1] + 1)]["loaded"]


@pytest.mark.parametrize("offset", OFFSETS)
def test_clay_blender_stands_her_up(results, bakes, offset):
    """Clay's +Y is Blender's +Z: the world box holds pyopenvdb's box turned, (x, y, z) ->
    (x, -z, y), and is within a leaf node (8 voxels: Blender bounds the grids' leaves) of
    it; she is tallest along Z."""
    v = only_volume(results["clay", offset, False])
    n = frame_files(offset)[1]
    box = np.array(v["frames"][str(n)]["box"])
    lo, hi = bounds(bakes / f"b{offset}" / name_of(offset, n))
    want = np.array([[lo[0], -hi[2], lo[1]], [hi[0], -lo[2], hi[1]]])
    leaf, half = 8 * float(VOXEL), float(VOXEL) / 2 + 1e-3  # Blender's box: voxel centres
    assert np.all(box[0] <= want[0] + half) and np.all(box[1] >= want[1] - half), (box, want)
    assert np.allclose(box, want, atol=leaf), (box, want)
    height = box[1] - box[0]
    assert height[2] > height[0] and height[2] > height[1]  # she stands along Z
    assert v["scale"] == pytest.approx([1, 1, 1])


@pytest.mark.parametrize("offset", OFFSETS)
def test_clay_blender_sets_velocity_and_material(results, offset):
    v = only_volume(results["clay", offset, False])
    assert (v["velocity_grid"], v["velocity_unit"]) == ("vel", "SECOND")
    assert v["velocity_scale"] == pytest.approx(1.0)
    m = v["material"]
    assert m["principled"] and m["linked"]
    assert (m["density_attribute"], m["color_attribute"]) == ("density", "Cd")
    assert m["color"] == pytest.approx([1, 1, 1, 1])  # Cd is the colour, not tinted grey


def test_the_add_on_zip_installs_and_imports(results, bakes):
    r = results["addon", 1001, False]
    assert r["install"] == ["FINISHED"] and r["enable"] == ["FINISHED"]
    assert r["import"] == ["FINISHED"]
    assert r["module"] == os.path.join("addons", "clay_blender", "__init__.py")
    v = only_volume(r)
    for n in frame_files(1001):
        assert loads(v, n) == name_of(1001, n)
    assert (v["velocity_grid"], v["velocity_unit"]) == ("vel", "SECOND")
    assert v["rotation"][0] == pytest.approx(math.pi / 2)
    with zipfile.ZipFile(bakes / "clay_blender.zip") as z:
        names = z.namelist()
    assert "clay_blender/__init__.py" in names
    assert all(n.startswith("clay_blender/") for n in names)


def test_the_command_line_imports_and_saves(bakes, tmp_path):
    """python -m clay.blender import ... --save, in the Blender Python, and the .blend it
    saved, opened again."""
    python = blender_python()
    env = blender_env(tmp_path)
    env["PYTHONPATH"] = PACKAGE
    blend = tmp_path / "shot.blend"
    done = run(python, "-m", "clay.blender", "import", bakes / "b1" / "b1.####.vdb",
               "--meters-per-unit", "0.04", "--set-frame-range", "--save", blend, env=env)
    assert done.returncode == 0, done.stderr
    assert "imported b1: scene frames 1-3" in done.stderr
    out = probe(python, [{"kind": "load", "path": str(blend), "frames": frame_files(1)}],
                tmp_path, "load")
    v = only_volume(out[0])
    assert v["scale"] == pytest.approx([0.04] * 3)
    assert [loads(v, n) for n in frame_files(1)] == [name_of(1, n) for n in frame_files(1)]


@pytest.mark.parametrize("args, message", [
    (["import", "nowhere/none.####.vdb"], "no frame files found"),
    (["import", "{bake}", "--meters-per-unit", "-1"], "must be a positive number"),
    (["import", "{model}"], "not a .vdb file"),
    (["import-usd", "nowhere.usda"], "no such stage"),
])
def test_bad_input_is_one_line_and_exit_2(bakes, tmp_path, args, message):
    python = blender_python()
    env = blender_env(tmp_path)
    env["PYTHONPATH"] = PACKAGE
    words = [a.format(bake=bakes / "b1" / "b1.####.vdb", model=MODEL) for a in args]
    done = run(python, "-m", "clay.blender", *words, env=env)
    assert done.returncode == 2, done.stderr
    assert message in done.stderr
    assert "Traceback" not in done.stderr


def test_blenders_own_error_is_one_line_and_exit_3(bakes, tmp_path):
    python = blender_python()
    env = blender_env(tmp_path)
    env["PYTHONPATH"] = PACKAGE
    done = run(python, "-m", "clay.blender", "import", bakes / "b1" / "b1.####.vdb", "--save",
               tmp_path / "no" / "such" / "dir" / "x.blend", env=env)
    assert done.returncode == 3, done.stderr
    assert "clay.blender: Blender:" in done.stderr and "Traceback" not in done.stderr


def test_zip_and_help_need_no_blender(tmp_path):
    """The zip is made by any Python (here .venv's, which has no bpy); `import` there says
    it needs Blender."""
    done = run(sys.executable, "-m", "clay.blender", "zip", tmp_path / "a" / "c.zip",
               env=source_env())
    assert done.returncode == 0, done.stderr
    assert zipfile.ZipFile(tmp_path / "a" / "c.zip").testzip() is None
    done = run(sys.executable, "-m", "clay.blender", "import", "x.####.vdb", env=source_env())
    assert done.returncode == 2 and "no bpy" in done.stderr and "Traceback" not in done.stderr


# Blender's own importers: what they do with Clay's files (docs/pipeline.md) ----------------

@pytest.mark.parametrize("offset", OFFSETS)
def test_blenders_vdb_importer_starts_at_frame_1_and_keeps_y_up(results, offset):
    """Add > Volume > Import OpenVDB: the sequence starts at scene frame 1 whatever its
    numbers (object_volume.cc, volume_import_exec: frame_start = 1), and the object is not
    turned (it turns only files whose `creator` starts with Houdini)."""
    v = only_volume(results["native", offset, False])
    files = frame_files(offset)
    assert v["frame_start"] == 1
    assert loads(v, 1) == name_of(offset, files[0])
    for n in files:  # scene frame F loads file F - 1 + first
        want = n - 1 + files[0]
        if 1 <= n <= len(files):
            assert loads(v, n) == name_of(offset, want)
        else:
            assert not v["frames"][str(n)]["loaded"]
    assert v["rotation"] == pytest.approx([0, 0, 0])
    # It finds `vel` by name, but measures it per FRAME (24 times Clay's per-second speed at
    # 24 fps), and gives no material.
    assert (v["velocity_grid"], v["velocity_unit"], v["material"]) == ("vel", "FRAME", None)


@pytest.mark.parametrize("offset", OFFSETS)
def test_blenders_usd_importer(results, offset):
    """File > Import > USD on the stage as written: Blender 4.4 and later load frame F's
    file on scene frame F; 4.2 and 4.3 leave the frame offset out (usd_reader_volume.cc,
    USDVolumeReader::read_object_data), so scene frame F loads file F - first + 1: right
    for a 1-based stage only. clay.blender.import_stage is right in all."""
    r = results["usd", offset, False]
    v = only_volume(r)
    files = frame_files(offset)
    assert v["frame_start"] == files[0]
    assert v["rotation"][0] == pytest.approx(math.pi / 2)  # upAxis Y converted
    assert v["velocity_unit"] == "FRAME" and v["velocity_grid"] != "vel"  # Blender's defaults
    fixed = tuple(r["version"]) >= (4, 4, 0)
    for n in files:
        want = n if fixed else n - files[0] + 1
        assert loads(v, n) == name_of(offset, want)
    if fixed or files[0] == 1:
        assert all(v["frames"][str(n)]["loaded"] for n in files)
    fixed_up = only_volume(results["clay-usd", offset, False])
    for n in files:
        assert loads(fixed_up, n) == name_of(offset, n)
        assert fixed_up["frames"][str(n)]["loaded"]
    assert (fixed_up["velocity_grid"], fixed_up["velocity_unit"]) == ("vel", "SECOND")
    assert fixed_up["material"]["density_attribute"] == "density"


def ply_vertices(path):
    with open(path, "rb") as f:
        header = f.read(2000).split(b"end_header")[0].decode("ascii")
    return int(re.search(r"element vertex (\d+)", header).group(1))


@pytest.mark.parametrize("stage", [True, "alone"])
def test_blenders_usd_importer_reads_the_mesh_sequence_with_its_colours(results, bakes, stage):
    """The stage's mesh sequence is a Mesh a frame, empty but on its own frame: Blender makes
    one object of each (a Mesh Sequence Cache reads it per scene frame), and on scene frame
    F only frame F's has vertices, as many as its PLY file, with displayColor as a colour
    attribute. The same for a stage of the meshes alone (`clay usd --meshes`, no Volume)."""
    r = results["usd", 1001, stage]
    assert len(r["volumes"]) == (0 if stage == "alone" else 1), r["objects"]
    meshes = {m["name"]: m for m in r["meshes"]}
    assert sorted(meshes) == [f"frame_{n:04d}" for n in frame_files(1001)], r["objects"]
    for n in frame_files(1001):
        want = ply_vertices(bakes / "b1001" / f"b1001.{n:04d}.ply")
        counts = {name: m["frames"][str(n)]["vertices"] for name, m in meshes.items()}
        assert counts == {name: (want if name == f"frame_{n:04d}" else 0) for name in meshes}
        shown = meshes[f"frame_{n:04d}"]
        assert "MESH_SEQUENCE_CACHE" in shown["modifiers"]
        colours = shown["frames"][str(n)]["colours"]
        assert "displayColor" in colours, colours
        first = shown["frames"][str(n)]["first_colour"]
        assert first is not None and any(c > 0.01 for c in first[:3])


# Cycles renders: what Blender shows, against pyopenvdb's reading of the same files ---------

PIXELS = 128 if FULL else 64
SAMPLES = 64 if FULL else 16


def dense(path, name):
    """(values, index of [0,0,0], voxel size) of a grid copied to a dense array by
    pyopenvdb."""
    import pyopenvdb
    grid = pyopenvdb.read(str(path), name)
    (a, b) = grid.evalActiveVoxelBoundingBox()
    shape = tuple(int(b[i] - a[i] + 1) for i in range(3))
    if grid.valueTypeName == "vec3s":
        shape = (*shape, 3)
    values = np.zeros(shape, dtype=np.float32)
    grid.copyToArray(values, ijk=a)
    return values, np.array(a), grid.transform.voxelSize()[0]


def front_view(values, origin, voxel, centre, size, pixels):
    """Which pixels of an orthographic front view (Blender's -Y view: clay x right, clay y
    up; a square `size` units across round `centre`) see a voxel of `values` >= 0.5."""
    mask = np.zeros((pixels, pixels), dtype=bool)
    seen = np.argwhere(values >= 0.5)
    x = (seen[:, 0] + origin[0]) * voxel
    y = (seen[:, 1] + origin[1]) * voxel
    col = np.floor((x - (centre[0] - size / 2)) / size * pixels).astype(int)
    row = np.floor(((centre[1] + size / 2) - y) / size * pixels).astype(int)
    ok = (col >= 0) & (col < pixels) & (row >= 0) & (row < pixels)
    mask[row[ok], col[ok]] = True
    return mask


@pytest.fixture(scope="module")
def renders(tmp_path_factory):
    """Cycles renders (CPU, PIXELS square, few samples, transparent film) of clay.blender
    imports: the Dancer mid-jump (frame 12, moving up at 20 units/s) whole and, without and
    with motion blur, her head close up; and the two coloured balls of collision-two.model
    (Left Red, Right Blue)."""
    python = blender_python()
    d = tmp_path_factory.mktemp("render")
    cli("animate", MODEL, ANIM, "-o", d / "m.jsonl", "-q")
    cli("bake", MODEL, "--motion", d / "m.jsonl", "--voxel", VOXEL, "--frames", "12",
        "--frame-offset", "1", "-o", d / "jump.####.vdb", "-q")
    cli("bake", example("collision-two.model"), "--voxel", "0.1", "-o", d / "balls.vdb", "-q")
    common = {"kind": "clay", "package": PACKAGE, "dir": str(d)}
    base = {"pixels": PIXELS, "samples": SAMPLES}
    jobs = [
        {**common, "path": str(d / "jump.0013.vdb"), "frames": [13],
         "render": {**base, "frame": 13, "size": 60.0, "centre": [0.0, 5.0]}},
        {**common, "path": str(d / "jump.0013.vdb"), "frames": [13],
         "render": {**base, "frame": 13, "size": 12.0, "centre": [0.0, 26.0]}},
        {**common, "path": str(d / "jump.0013.vdb"), "frames": [13],
         "render": {**base, "frame": 13, "size": 12.0, "centre": [0.0, 26.0],
                    "motion_blur": True, "shutter": 2.0}},
        {**common, "path": str(d / "jump.0013.vdb"), "frames": [13],
         "set": {"velocity_unit": "FRAME"},
         "render": {**base, "frame": 13, "size": 12.0, "centre": [0.0, 26.0],
                    "motion_blur": True, "shutter": 2.0}},
        {**common, "path": str(d / "balls.vdb"), "frames": [1],
         "render": {**base, "frame": 1, "size": 10.0, "centre": [0.0, 0.0]}},
    ]
    out = probe(python, jobs, d, "renders")
    for job, r in zip(jobs, out, strict=True):
        r["job"] = job
        r["rgba"] = np.array(r["render"]["rgba"], dtype=np.float32)
    return d, out


def test_density_renders_as_the_silhouette(renders):
    """The render's alpha covers what pyopenvdb's density (>= 0.5) covers, seen from the
    front: Blender reads `density` as the volume, the right way up, at its size."""
    d, out = renders
    r = out[0]
    job = r["job"]["render"]
    values, origin, voxel = dense(d / "jump.0013.vdb", "density")
    want = front_view(values, origin, voxel, job["centre"], job["size"], PIXELS)
    got = r["rgba"][:, :, 3] > 0.5
    iou = (got & want).sum() / (got | want).sum()
    assert want.sum() > 0.05 * PIXELS * PIXELS  # she fills the view, not a speck
    assert iou > 0.75, iou
    upside_down = (got & want[::-1]).sum() / (got | want[::-1]).sum()
    assert upside_down < iou - 0.2


def test_vel_blurs_along_the_motion(renders):
    """Moving up at vel = 20 units/s, with a shutter of two frames her head smears along Z:
    the blurred close-up has several times the sharp one's alpha above the sharp top edge,
    none more to either side; and read as units per FRAME (Blender's default), the same
    grid smears several times further again."""
    d, out = renders
    sharp, blurred, per_frame = (out[i]["rgba"][:, :, 3] for i in (1, 2, 3))
    values, _, _ = dense(d / "jump.0013.vdb", "vel")
    moving = np.abs(values).sum(axis=-1) > 1e-3
    vel = np.median(values[moving], axis=0)
    assert vel[1] > 10 and abs(vel[0]) < 1 and abs(vel[2]) < 1  # mid-jump, moving up
    top = int(np.nonzero((sharp > 0.5).any(axis=1))[0][0])

    def above(alpha):
        return float(alpha[:top].sum())

    assert above(blurred) > 2 * above(sharp) + 2, (above(sharp), above(blurred))
    assert above(per_frame) > 2 * above(blurred), (above(blurred), above(per_frame))
    # not sideways: the columns the head covers stay within a pixel
    cols = [np.nonzero((a > 0.3).any(axis=0))[0] for a in (sharp, blurred)]
    assert abs(int(cols[0][0]) - int(cols[1][0])) <= 1
    assert abs(int(cols[0][-1]) - int(cols[1][-1])) <= 1


def test_cd_drives_colour(renders):
    """collision-two.model's Left ball is Red and its Right one Blue: pyopenvdb reads Cd so,
    and the render is red on the left and blue on the right."""
    d, out = renders
    rgba = out[4]["rgba"]
    cd, origin, voxel = dense(d / "balls.vdb", "Cd")
    xs = (np.arange(cd.shape[0]) + origin[0]) * voxel
    left, right = cd[xs < -0.5].reshape(-1, 3), cd[xs > 0.5].reshape(-1, 3)
    left, right = left[left.sum(axis=1) > 0].mean(axis=0), right[right.sum(axis=1) > 0].mean(0)
    assert left[0] > left[2] and right[2] > right[0]  # the files: red left, blue right
    seen = rgba[:, :, 3] > 0.5
    half = PIXELS // 2
    for side, cols, (strong, weak) in (("left", slice(0, half - 2), (0, 2)),
                                       ("right", slice(half + 2, PIXELS), (2, 0))):
        px = rgba[:, cols][seen[:, cols]]
        assert len(px) > 20, side
        mean = px[:, :3].mean(axis=0)
        assert mean[strong] > 2 * mean[weak], (side, mean)


# clay.blender's frames, without Blender -------------------------------------------------------

def test_the_frames_and_their_metadata(bakes, tmp_path):
    """clay.blender reads what clay bake wrote: the files of every pattern form, each file's
    `frame` and `fps` metadata and grid names as `clay info` gives them."""
    sys.path.insert(0, PACKAGE)
    try:
        from clay.blender._frames import FramesError, files_of, frames_of
    finally:
        sys.path.remove(PACKAGE)
    seq = bakes / "b1001"
    want = [(n, str(seq / name_of(1001, n))) for n in frame_files(1001)]
    for pattern in ("b1001.####.vdb", "b1001.%04d.vdb", "b1001.#.vdb", name_of(1001, 1002)):
        assert files_of(str(seq / pattern)) == want, pattern
    info = json.loads(cli("info", seq / name_of(1001, 1002), "--json").stdout)
    frame = frames_of(str(seq / "b1001.####.vdb"))[1]
    assert frame.frame == int(info["metadata"]["frame"]) == 1002
    assert frame.fps == float(info["metadata"]["fps"])
    assert sorted(frame.grids) == sorted(g["name"] for g in info["grids"])
    broken = tmp_path / "cut.0001.vdb"
    broken.write_bytes((seq / name_of(1001, 1001)).read_bytes()[:40])
    with pytest.raises(FramesError, match="truncated"):
        frames_of(str(broken))
    with pytest.raises(FramesError, match="no frame files found"):
        files_of(str(tmp_path / "none.####.vdb"))


def test_metadata_that_disagrees_with_the_numbers_is_refused(bakes, tmp_path):
    """Files renumbered by hand (frame 1 and 3 as .0001 and .0002): the files' `frame`
    metadata no longer follows their numbers, and clay.blender says so instead of guessing."""
    python = blender_python()
    for number, source in ((1, 1), (2, 3)):
        (tmp_path / f"x.{number:04d}.vdb").write_bytes(
            (bakes / "b1" / name_of(1, source)).read_bytes())
    env = blender_env(tmp_path)
    env["PYTHONPATH"] = PACKAGE
    done = run(python, "-m", "clay.blender", "import", tmp_path / "x.####.vdb", env=env)
    assert done.returncode == 2, done.stderr
    assert "does not follow" in done.stderr and "Traceback" not in done.stderr
