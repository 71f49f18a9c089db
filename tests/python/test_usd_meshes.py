# SPDX-License-Identifier: Apache-2.0
"""A USD stage of a mesh sequence alone (decision 96): `clay mesh ... --usd STAGE` and
`clay usd --meshes PATTERN -o STAGE` with no .vdb PATTERN. Read back with pxr: the stage's
metadata, pxr.UsdValidation reporting no errors, one Mesh a frame with the PLY's own points,
triangles, velocities and components at its time code (the file's number) and empty
elsewhere, the same layers and prims as a stage of frames and meshes; and the errors, before
any meshing."""

import os
import shutil

import numpy as np
import pytest
from clay_support import CLAY, cli, example, hold_lock, run
from clay_support import clay as run_clay
from plyfile import PlyData
from pxr import Sdf, Usd, UsdGeom, UsdVol
from test_usd import validation_errors

import clay

MODEL = example("dancer.model")
ANIM = example("dancer-jump.anim")
#: Frames 0-3 of the jump, numbered from 1000 (decision 46: time codes are file numbers).
OFFSET = 1000
TIMES = [OFFSET + f for f in range(4)]


def ply(path):
    """The PLY's vertex records and faces (n, 3), read by plyfile."""
    data = PlyData.read(str(path))
    faces = np.stack(data["face"].data["vertex_indices"]).astype(np.int32)
    return data["vertex"].data, faces


def columns(vertex, names):
    return np.stack([np.asarray(vertex[n], dtype=np.float32) for n in names], axis=1)


def frame_meshes(stage, path="/World/d_mesh"):
    group = stage.GetPrimAtPath(path)
    assert group.IsA(UsdGeom.Xform), path
    return {int(c.GetName().removeprefix("frame_")): UsdGeom.Mesh(c)
            for c in group.GetChildren()}


@pytest.fixture(scope="module")
def meshed(tmp_path_factory):
    """`clay mesh --usd` on four frames of the Dancer's jump at a coarse voxel, 30 fps."""
    d = tmp_path_factory.mktemp("usd_meshes")
    done = cli("mesh", MODEL, "--anim", ANIM, "--frames", "0-3", "--frame-offset", OFFSET,
               "--voxel", "0.6", "--fps", "30", "-o", d / "m" / "d.####.ply",
               "--usd", d / "m" / "d.usda")
    assert "clay usd: wrote" in done.stderr and "/World/d_mesh" in done.stderr
    return d / "m"


def test_the_stage_has_the_meshes_metadata_and_validates(meshed):
    stage = Usd.Stage.Open(str(meshed / "d.usda"))
    assert stage.GetDefaultPrim().GetPath() == Sdf.Path("/World")
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.y
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (TIMES[0], TIMES[-1])
    # The frames' rate, which clay mesh passes on: the unit of the PLY's velocities.
    assert stage.GetTimeCodesPerSecond() == stage.GetFramesPerSecond() == 30
    assert [p.GetName() for p in stage.GetPrimAtPath("/World").GetChildren()] == ["d_mesh"]
    assert not [p for p in stage.Traverse() if p.IsA(UsdVol.Volume)]
    assert validation_errors(stage) == []


def test_each_frame_is_its_ply_at_its_time_code(meshed):
    stage = Usd.Stage.Open(str(meshed / "d.usda"))  # held: its prims die with it
    meshes = frame_meshes(stage)
    assert sorted(meshes) == TIMES
    for t, mesh in meshes.items():
        vertex, faces = ply(meshed / f"d.{t:04d}.ply")
        points = np.array(mesh.GetPointsAttr().Get(t))
        assert np.array_equal(points, columns(vertex, "xyz"))
        assert list(mesh.GetFaceVertexCountsAttr().Get(t)) == [3] * len(faces)
        assert np.array_equal(np.array(mesh.GetFaceVertexIndicesAttr().Get(t)), faces.ravel())
        velocities = np.array(mesh.GetVelocitiesAttr().Get(t))
        assert np.array_equal(velocities, columns(vertex, ("vx", "vy", "vz")))
        assert np.abs(velocities).max() > 0  # she jumps
        component = UsdGeom.PrimvarsAPI(mesh).GetPrimvar("component")
        assert np.array_equal(np.array(component.Get(t)), np.asarray(vertex["component"]))
        assert UsdGeom.PrimvarsAPI(mesh).GetPrimvar("displayColor").Get(t) is not None
        refs = mesh.GetPrim().GetMetadata("references").prependedItems
        assert [r.assetPath for r in refs] == [f"./d.meshes/d_mesh.{t:04d}.usdc"]
        layer = Sdf.Layer.FindOrOpen(str(meshed / "d.meshes" / f"d_mesh.{t:04d}.usdc"))
        assert layer.GetFileFormat().formatId == "usdc"


def test_only_the_frames_own_mesh_has_points_at_its_time_code(meshed):
    """At each time code and between them, exactly one frame's Mesh has points: no reader
    blends two frames' topologies (decision 85)."""
    stage = Usd.Stage.Open(str(meshed / "d.usda"))
    meshes = frame_meshes(stage)
    for t in [TIMES[0] - 1, *[f + d for f in TIMES for d in (0, 0.5)], TIMES[-1] + 1]:
        showing = [f for f, m in meshes.items() if len(m.GetPointsAttr().Get(t) or [])]
        assert showing == [max([f for f in TIMES if f <= t] or [TIMES[0]])], t


def test_clay_usd_meshes_alone_writes_what_clay_mesh_usd_wrote(meshed, tmp_path):
    out = tmp_path / "d.usda"
    shutil.copytree(meshed, tmp_path, dirs_exist_ok=True, ignore=shutil.ignore_patterns("*.usd*"))
    shutil.rmtree(tmp_path / "d.meshes")
    done = cli("usd", "--meshes", tmp_path / "d.####.ply", "-o", out, "--fps", "30")
    assert "a Mesh a frame over frames 1000-1003 at 30 fps" in done.stderr
    assert out.read_text() == (meshed / "d.usda").read_text()
    for t in TIMES:
        name = f"d_mesh.{t:04d}.usdc"
        assert (tmp_path / "d.meshes" / name).read_bytes() == (
            meshed / "d.meshes" / name).read_bytes()
    # In Python too; a PLY carries no fps, so 24 unless told.
    clay.usd(meshes=tmp_path / "d.####.ply", output=tmp_path / "py.usda", name="Hero")
    stage = Usd.Stage.Open(str(tmp_path / "py.usda"))
    assert stage.GetTimeCodesPerSecond() == 24
    assert sorted(frame_meshes(stage, "/World/Hero_mesh")) == TIMES
    assert validation_errors(stage) == []
    assert not [n for n in os.listdir(tmp_path) if n.startswith(".")]


def test_meshes_of_vdb_frames_make_the_same_layers_as_a_stage_of_both(tmp_path):
    """`clay mesh FRAMES --usd` takes the frames' fps metadata; its mesh prims and layers are
    those of `clay usd FRAMES --meshes` (the same PLY files, the same name)."""
    cli("bake", MODEL, "--anim", ANIM, "--frames", "0-2", "--voxel", "0.6", "--fps", "25",
        "--grids", "surface,vel", "-o", tmp_path / "d.####.vdb", "-q")
    cli("mesh", tmp_path / "d.####.vdb", "-o", tmp_path / "d.####.ply", "-q",
        "--usd", tmp_path / "alone.usda")
    clay.usd(tmp_path / "d.####.vdb", output=tmp_path / "both.usda",
             meshes=tmp_path / "d.####.ply")
    alone = Usd.Stage.Open(str(tmp_path / "alone.usda"))
    both = Usd.Stage.Open(str(tmp_path / "both.usda"))
    assert alone.GetTimeCodesPerSecond() == both.GetTimeCodesPerSecond() == 25
    assert sorted(frame_meshes(alone)) == sorted(frame_meshes(both)) == [0, 1, 2]
    assert validation_errors(alone) == []
    for t in range(3):
        name = f"d_mesh.{t:04d}.usdc"
        assert (tmp_path / "alone.meshes" / name).read_bytes() == (
            tmp_path / "both.meshes" / name).read_bytes()


def test_a_lone_ply_is_time_code_1(tmp_path):
    clay.mesh(MODEL, voxel=0.8, output=tmp_path / "still.ply", usd=tmp_path / "still.usda",
              quiet=True)
    stage = Usd.Stage.Open(str(tmp_path / "still.usda"))
    assert sorted(frame_meshes(stage, "/World/still_mesh")) == [1]
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (1, 1)
    assert validation_errors(stage) == []


@pytest.mark.parametrize("args, message", [
    (("-o", "{d}/m.####.ply", "--usd", "{d}/m.txt"), "--usd {d}/m.txt: expected a .usda"),
    (("-o", "{d}/m.####.obj", "--usd", "{d}/m.usda"), "a stage is made of PLY meshes"),
])
def test_bad_usd_arguments_exit_2_before_meshing(tmp_path, args, message):
    words = [a.format(d=tmp_path) for a in args]
    done = run_clay("mesh", MODEL, "--anim", ANIM, "--frames", "0-1", "--voxel", "0.6", *words)
    assert done.returncode == 2, done.stderr
    assert message.format(d=tmp_path) in done.stderr and "frame 0" not in done.stderr
    assert os.listdir(tmp_path) == []


def test_without_clay_usd_mesh_usd_is_exit_2_before_meshing(tmp_path):
    copy = tmp_path / "bin" / "clay"
    copy.parent.mkdir()
    shutil.copy(os.path.realpath(CLAY), copy)
    done = run(copy, "mesh", MODEL, "--voxel", "0.6", "-o", tmp_path / "m.ply", "--usd",
               tmp_path / "m.usda", env=dict(os.environ, PATH="/usr/bin:/bin"))
    assert done.returncode == 2, done.stderr
    assert "--usd needs clay usd" in done.stderr and "clay-usd" in done.stderr
    assert sorted(os.listdir(tmp_path)) == ["bin"]


def test_clay_usds_own_errors(tmp_path):
    for args, message in [
        ((), "nothing to write: give PATTERN"),
        (("{d}/m.####.ply",), "a stage of meshes alone is `clay usd --meshes"),
        (("--meshes", "{d}/none.####.ply"), "no mesh files found"),
    ]:
        words = [a.format(d=tmp_path) for a in args]
        done = run_clay("usd", *words, "-o", tmp_path / "x.usda")
        assert done.returncode == 2 and message in done.stderr, (args, done.stderr)
    with pytest.raises(clay.UsageError, match="nothing to write"):
        clay.usd(output=tmp_path / "x.usda")
    assert os.listdir(tmp_path) == []


def test_a_failed_stage_leaves_the_meshes_and_says_how_to_retry(tmp_path):
    """clay usd fails (its lock held, no wait): exit 3 after the meshes are written, with
    the command that writes the stage from them."""
    stage = tmp_path / "m.usda"
    holder = hold_lock(tmp_path / ".m.usda.clay-lock")
    try:
        done = run_clay("mesh", MODEL, "--voxel", "0.8", "-o", tmp_path / "m.####.ply",
                        "--frames", "3", "--usd", stage, "-q",
                        env=dict(os.environ, CLAY_STAGE_LOCK_TIMEOUT="0"))
    finally:
        holder.kill()
        holder.wait()
    assert done.returncode == 3, done.stderr
    assert f"run `clay usd --meshes '{tmp_path}/m.####.ply' -o {stage} --fps 24`" in done.stderr
    assert (tmp_path / "m.0003.ply").exists() and not stage.exists()
