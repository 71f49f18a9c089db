# SPDX-License-Identifier: Apache-2.0
"""`clay usd` and `clay bake --usd`: the stage read back with pxr (prim types, fields and
their names, one filePath sample per frame at its time code, relative paths that resolve to
the frames, time metadata, extents against pyopenvdb's bounds, the mesh sequence against
the PLY files), and pxr.UsdValidation reporting no errors."""

import os
import re
import shutil

import numpy as np
import pytest
from plyfile import PlyData
from pxr import Sdf, Usd, UsdGeom, UsdValidation, UsdVol

import clay
from clay_support import SRC, cli, cli_json, example

MODEL = example("dancer.model")
ANIM = example("dancer-jump.anim")
FRAMES = range(0, 5)


def validation_errors(stage):
    validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
    found = UsdValidation.ValidationContext(validators).Validate(stage)
    return [e.GetErrorAsString() for e in found
            if e.GetType() == UsdValidation.ValidationErrorType.Error]


def grid_names(frame):
    return [g["name"] for g in cli_json("info", frame, "--json")["grids"]]


def ply_counts(path):
    with open(path, "rb") as f:
        header = f.read(1000).split(b"end_header")[0].decode("ascii")
    counts = dict(re.findall(r"element (\w+) (\d+)", header))
    return int(counts["vertex"]), int(counts["face"]), header


def pyopenvdb_bounds(path, names):
    """World box of the grids' active voxels, read by pyopenvdb (the independent reader)."""
    import pyopenvdb
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for name in names:
        try:
            grid = pyopenvdb.read(path, name)
        except TypeError:  # pyopenvdb 10 has no int32 grids (its topology is density's)
            continue
        a, b = grid.evalActiveVoxelBoundingBox()
        for corner in ((a[0] - 0.5, a[1] - 0.5, a[2] - 0.5), (b[0] + 0.5, b[1] + 0.5, b[2] + 0.5)):
            w = np.array(grid.transform.indexToWorld(corner))
            lo, hi = np.minimum(lo, w), np.maximum(hi, w)
    return lo, hi


@pytest.fixture(scope="module")
def baked(tmp_path_factory):
    """Frames 0-4 of the Dancer's jump, their meshes and the stage of both by `clay usd`."""
    d = tmp_path_factory.mktemp("usd")
    frames = d / "frames"
    cli("bake", MODEL, "--anim", ANIM, "--frames", "0-4", "--voxel", "0.5",
        "-o", frames / "dancer.####.vdb", "-q")
    cli("mesh", frames / "dancer.####.vdb", "-o", frames / "dancer.####.ply", "-q")
    done = cli("usd", frames / "dancer.####.vdb", "-o", d / "dancer.usda",
               "--meshes", frames / "dancer.####.ply")
    assert "wrote" in done.stderr
    return d


def test_the_stage_has_its_metadata(baked):
    stage = Usd.Stage.Open(str(baked / "dancer.usda"))
    assert stage.GetDefaultPrim().GetPath() == Sdf.Path("/World")
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.y
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (0, 4)
    assert stage.GetTimeCodesPerSecond() == stage.GetFramesPerSecond() == 24
    assert validation_errors(stage) == []


def test_one_field_per_grid_with_a_file_path_per_frame(baked):
    stage = Usd.Stage.Open(str(baked / "dancer.usda"))
    volume = UsdVol.Volume(stage.GetPrimAtPath("/World/dancer"))
    assert volume and volume.GetPrim().GetTypeName() == "Volume"
    first = str(baked / "frames" / "dancer.0000.vdb")
    names = grid_names(first)
    fields = volume.GetFieldPaths()
    assert sorted(fields) == sorted(names)
    expected_types = {"density": ("float", "fogVolume"), "surface": ("float", "levelSet"),
                      "field": ("float", None), "component": ("int", None),
                      "Cd": ("float3", None), "vel": ("float3", None)}
    for name in names:
        asset = UsdVol.OpenVDBAsset(stage.GetPrimAtPath(fields[name]))
        assert asset.GetPrim().GetTypeName() == "OpenVDBAsset"
        assert asset.GetFieldNameAttr().Get() == name
        data_type, field_class = expected_types[name]
        assert asset.GetFieldDataTypeAttr().Get() == data_type
        if field_class:
            assert asset.GetFieldClassAttr().Get() == field_class
        role = {"Cd": "Color", "vel": "Vector"}.get(name)
        if role:
            assert asset.GetVectorDataRoleHintAttr().Get() == role
        attr = asset.GetFilePathAttr()
        assert attr.GetTimeSamples() == list(FRAMES)
        for t in FRAMES:
            value = attr.Get(t)
            frame = baked / "frames" / f"dancer.{t:04d}.vdb"
            assert not os.path.isabs(value.path) and value.path.startswith("./")
            assert value.resolvedPath == str(frame)
            assert name in grid_names(frame)


def test_extent_per_frame_is_the_grids_bounds(baked):
    stage = Usd.Stage.Open(str(baked / "dancer.usda"))
    extent = UsdVol.Volume(stage.GetPrimAtPath("/World/dancer")).GetExtentAttr()
    assert extent.GetTimeSamples() == list(FRAMES)
    boxes = []
    for t in FRAMES:
        frame = str(baked / "frames" / f"dancer.{t:04d}.vdb")
        lo, hi = pyopenvdb_bounds(frame, grid_names(frame))
        got = np.array(extent.Get(t))
        assert np.allclose(got, [lo, hi], rtol=0, atol=1e-5), (t, got, lo, hi)
        boxes.append(tuple(got.ravel()))
    assert len(set(boxes)) > 1  # the dancer jumps: the extent moves


def frame_meshes(stage):
    """The mesh sequence's per-frame Mesh prims, by their frame."""
    group = stage.GetPrimAtPath("/World/dancer_mesh")
    assert group.IsA(UsdGeom.Xform)
    meshes = {}
    for child in group.GetChildren():
        m = re.fullmatch(r"frame_(\d+)", child.GetName())
        assert m and child.IsA(UsdGeom.Mesh), child.GetPath()
        meshes[int(m.group(1))] = UsdGeom.Mesh(child)
    return meshes


def test_the_mesh_sequence_is_the_ply_files(baked):
    stage = Usd.Stage.Open(str(baked / "dancer.usda"))
    meshes = frame_meshes(stage)
    assert sorted(meshes) == list(FRAMES)
    for t in FRAMES:
        mesh = meshes[t]
        assert mesh.GetSubdivisionSchemeAttr().Get() == UsdGeom.Tokens.none
        colours = UsdGeom.PrimvarsAPI(mesh).GetPrimvar("displayColor")
        assert colours.GetInterpolation() == UsdGeom.Tokens.vertex
        assert mesh.GetNormalsInterpolation() == UsdGeom.Tokens.vertex
        vertices, faces, header = ply_counts(baked / "frames" / f"dancer.{t:04d}.ply")
        points = np.array(mesh.GetPointsAttr().Get(t))
        assert points.shape == (vertices, 3)
        counts = np.array(mesh.GetFaceVertexCountsAttr().Get(t))
        indices = np.array(mesh.GetFaceVertexIndicesAttr().Get(t))
        assert len(counts) == faces and np.all(counts == 3) and len(indices) == 3 * faces
        assert indices.min() >= 0 and indices.max() < vertices
        normals = np.array(mesh.GetNormalsAttr().Get(t))
        assert np.allclose(np.linalg.norm(normals, axis=1), 1, atol=1e-3)
        rgb = np.array(colours.Get(t))
        assert rgb.shape == (vertices, 3) and rgb.min() >= 0 and rgb.max() <= 1
        # The Dancer is POV-Ray's Grey all over (linear 0.752941); the PLY holds it sRGB
        # encoded (0.878), which displayColor must not.
        assert np.allclose(rgb, 0.752941, atol=0.005), (rgb.min(), rgb.max())
        ext = np.array(mesh.GetExtentAttr().Get(t))
        assert np.allclose(ext, [points.min(0), points.max(0)])
        # Faces wind counter-clockwise round their normals, as the orientation says.
        tri = indices.reshape(-1, 3)
        face = np.cross(points[tri[:, 1]] - points[tri[:, 0]],
                        points[tri[:, 2]] - points[tri[:, 0]])
        sign = np.sign(np.sum(face * normals[tri[:, 0]]))
        left = mesh.GetOrientationAttr().Get() == UsdGeom.Tokens.leftHanded
        assert sign == (-1 if left else 1)
        if "property float vx" in header:
            assert len(mesh.GetVelocitiesAttr().Get(t)) == vertices
        # Each vertex's winning component, as the PLY has it (plyfile reads it back).
        ply = PlyData.read(str(baked / "frames" / f"dancer.{t:04d}.ply"))["vertex"].data
        component = UsdGeom.PrimvarsAPI(mesh).GetPrimvar("component")
        assert component.GetInterpolation() == UsdGeom.Tokens.vertex
        assert component.GetTypeName() == Sdf.ValueTypeNames.IntArray
        got = np.array(component.Get(t))
        assert np.array_equal(got, np.asarray(ply["component"]))
        assert len(set(got.tolist())) > 5  # the Dancer's limbs, not one value everywhere


def test_the_mesh_sequence_never_blends_two_frames(baked):
    """At any time, frame times and between them, exactly one frame's mesh has points, and
    they are that frame's own, never interpolated towards the next (USD interpolates
    equal-length arrays; each frame's mesh is empty, a different length, elsewhere)."""
    stage = Usd.Stage.Open(str(baked / "dancer.usda"))
    meshes = frame_meshes(stage)
    for t in [FRAMES[0] - 1, *[f + d for f in FRAMES for d in (0, 0.25, 0.5, 0.999)]]:
        showing = {f: m for f, m in meshes.items() if len(m.GetPointsAttr().Get(t) or [])}
        want = max([f for f in FRAMES if f <= t] or [FRAMES[0]])
        assert list(showing) == [want], (t, list(showing))
        own = np.array(meshes[want].GetPointsAttr().Get(want))
        assert np.array_equal(np.array(showing[want].GetPointsAttr().Get(t)), own), t
        for attr in ("faceVertexCounts", "faceVertexIndices", "normals", "primvars:displayColor"):
            value = meshes[want].GetPrim().GetAttribute(attr)
            assert np.array_equal(np.array(value.Get(t)), np.array(value.Get(want))), (t, attr)


def test_the_meshes_are_binary_layers_beside_the_stage(baked):
    """Each frame's mesh is its own .usdc layer in dancer.meshes/, referenced by a relative
    path; the stage itself stays small."""
    stage = Usd.Stage.Open(str(baked / "dancer.usda"))
    for t, mesh in frame_meshes(stage).items():
        refs = mesh.GetPrim().GetMetadata("references").prependedItems
        assert [r.assetPath for r in refs] == [f"./dancer.meshes/dancer_mesh.{t:04d}.usdc"]
        layer = Sdf.Layer.FindOrOpen(str(baked / "dancer.meshes" / f"dancer_mesh.{t:04d}.usdc"))
        assert layer.GetFileFormat().formatId == "usdc"
    ply = sum(os.path.getsize(baked / "frames" / f"dancer.{t:04d}.ply") for t in FRAMES)
    assert os.path.getsize(baked / "dancer.usda") < ply / 20


def test_fps_meters_and_name_options_and_binary_stages(baked, tmp_path):
    out = baked / "other.usdc"
    cli("usd", baked / "frames" / "dancer.####.vdb", "-o", out, "--fps", "30",
        "--meters-per-unit", "0.1", "--name", "Hero")
    stage = Usd.Stage.Open(str(out))
    assert stage.GetRootLayer().GetFileFormat().formatId == "usdc"
    assert stage.GetTimeCodesPerSecond() == stage.GetFramesPerSecond() == 30
    assert UsdGeom.GetStageMetersPerUnit(stage) == pytest.approx(0.1)
    assert UsdVol.Volume(stage.GetPrimAtPath("/World/Hero"))
    assert validation_errors(stage) == []


def test_the_meshes_keep_their_time_codes_at_another_fps(baked):
    """pxr scales a referenced layer's time codes by the ratio of its timeCodesPerSecond to
    the stage's: each mesh layer has the stage's, so frame t's points stay at time code t."""
    out = baked / "fps30.usda"
    cli("usd", baked / "frames" / "dancer.####.vdb", "-o", out, "--fps", "30",
        "--meshes", baked / "frames" / "dancer.####.ply")
    stage = Usd.Stage.Open(str(out))
    meshes = frame_meshes(stage)
    for t in FRAMES:
        showing = [f for f, m in meshes.items() if len(m.GetPointsAttr().Get(t) or [])]
        assert showing == [t], (t, showing)
        vertices, _, _ = ply_counts(baked / "frames" / f"dancer.{t:04d}.ply")
        assert len(meshes[t].GetPointsAttr().Get(t)) == vertices


def test_a_moved_directory_still_resolves(baked, tmp_path):
    moved = tmp_path / "moved"
    shutil.copytree(baked, moved)
    stage = Usd.Stage.Open(str(moved / "dancer.usda"))
    density = UsdVol.OpenVDBAsset(stage.GetPrimAtPath("/World/dancer/density"))
    assert density.GetFilePathAttr().Get(3).resolvedPath == str(moved / "frames" / "dancer.0003.vdb")


def test_bake_usd_writes_and_updates_the_stage_of_a_chunked_bake(tmp_path):
    pattern = tmp_path / "dancer.####.vdb"
    stage_path = tmp_path / "dancer.usda"

    def samples():
        stage = Usd.Stage.Open(str(stage_path))
        assert validation_errors(stage) == []
        attr = UsdVol.OpenVDBAsset(stage.GetPrimAtPath("/World/dancer/density")).GetFilePathAttr()
        return attr.GetTimeSamples(), (stage.GetStartTimeCode(), stage.GetEndTimeCode())

    cli("bake", MODEL, "--anim", ANIM, "--frames", "0-2", "--voxel", "0.5", "-o", pattern,
        "--grids", "density", "--usd", stage_path, "-q")
    assert samples() == ([0, 1, 2], (0, 2))
    clay.bake(MODEL, anim=ANIM, frames="3-5", voxel=0.5, output=pattern, grids="density",
              usd=stage_path, quiet=True)
    assert samples() == ([0, 1, 2, 3, 4, 5], (0, 5))
    cli("bake", MODEL, "--anim", ANIM, "--frames", "0-5", "--voxel", "0.5", "-o", pattern,
        "--grids", "density", "--usd", stage_path, "--skip-existing", "-q")
    assert samples()[0] == [0, 1, 2, 3, 4, 5]
    assert not [n for n in os.listdir(tmp_path) if n.startswith(".")]


def test_bad_usd_arguments(tmp_path, baked):
    frames = str(baked / "frames" / "dancer.####.vdb")
    done = cli("bake", MODEL, "--voxel", "0.5", "-o", tmp_path / "x.vdb", "--usd",
               tmp_path / "x.txt", check=False)
    assert done.returncode == 2 and "--usd" in done.stderr and not os.listdir(tmp_path)
    with pytest.raises(clay.UsageError, match="expected a .usda, .usdc or .usd"):
        clay.usd(frames, output=tmp_path / "x.txt")
    with pytest.raises(clay.UsageError, match="no frame files found"):
        clay.usd(tmp_path / "none.####.vdb", output=tmp_path / "x.usda")
    with pytest.raises(clay.UsageError, match="--fps"):
        clay.usd(frames, output=tmp_path / "x.usda", fps=-1)
    done = cli("usd", tmp_path / "none.####.vdb", "-o", tmp_path / "x.usda", check=False)
    assert done.returncode == 2 and "no frame files found" in done.stderr
    assert not os.listdir(tmp_path)


def test_python_writes_the_same_stage(baked, tmp_path):
    out = baked / "py.usda"
    clay.usd(baked / "frames" / "dancer.####.vdb", output=out,
             meshes=baked / "frames" / "dancer.####.ply")
    # The same, but for the directory of its mesh layers (py.meshes, the stage's own).
    assert out.read_text().replace("./py.meshes/", "./dancer.meshes/") == (
        baked / "dancer.usda").read_text()
    for t in FRAMES:
        name = f"dancer_mesh.{t:04d}.usdc"
        assert (baked / "py.meshes" / name).read_bytes() == (
            baked / "dancer.meshes" / name).read_bytes()


def test_the_validators_do_catch_a_broken_stage(baked):
    """The check above can fail: the same validators flag a stage without upAxis and with
    a frame path that resolves nowhere."""
    shutil.copy(baked / "dancer.usda", baked / "broken.usda")
    stage = Usd.Stage.Open(str(baked / "broken.usda"))
    stage.ClearMetadata("upAxis")
    density = UsdVol.OpenVDBAsset(stage.GetPrimAtPath("/World/dancer/density"))
    density.GetFilePathAttr().Set(Sdf.AssetPath("./frames/missing.0000.vdb"), 0)
    errors = validation_errors(stage)
    assert any("upAxis" in e for e in errors), errors
    assert any("missing.0000.vdb" in e for e in errors), errors


def _bake_has(option):
    return option in cli("bake", "--help").stdout


def film_frames_stage(tmp_path, *bake_options):
    pattern, stage_path = tmp_path / "d.####.vdb", tmp_path / "d.usda"
    cli("bake", MODEL, "--voxel", "1", "-o", pattern, "--grids", "density", "-q",
        "--usd", stage_path, *bake_options)
    stage = Usd.Stage.Open(str(stage_path))
    attr = UsdVol.OpenVDBAsset(stage.GetPrimAtPath("/World/d/density")).GetFilePathAttr()
    return stage, attr


def test_film_frame_numbers_are_the_time_codes(tmp_path):
    stage, attr = film_frames_stage(tmp_path, "--frames", "1001-1031")
    assert attr.GetTimeSamples() == list(range(1001, 1032))
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (1001, 1031)
    assert attr.Get(1017).resolvedPath == str(tmp_path / "d.1017.vdb")
    assert validation_errors(stage) == []


@pytest.mark.skipif(not _bake_has("--frame-offset"), reason="clay bake has no --frame-offset")
def test_a_frame_offset_of_1000_gives_time_codes_1001_to_1031(tmp_path):
    stage, attr = film_frames_stage(tmp_path, "--frames", "1-31", "--frame-offset", "1000")
    assert attr.GetTimeSamples() == list(range(1001, 1032))
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (1001, 1031)
    assert validation_errors(stage) == []


@pytest.mark.skipif(not _bake_has("--fps"), reason="clay bake has no --fps")
def test_the_frames_fps_metadata_sets_the_stage_rate(tmp_path):
    stage, _ = film_frames_stage(tmp_path, "--frames", "1-3", "--fps", "25")
    assert stage.GetTimeCodesPerSecond() == stage.GetFramesPerSecond() == 25


def test_a_corrupt_frame_is_refused_before_openvdb_reads_it(tmp_path, baked):
    """The stage writer reads descriptors through clay's .vdb structure check: a bit-flipped
    frame of the fault run (a metadata size of 1.7 GB, which OpenVDB would allocate) is
    invalid input naming the frame and the byte (exit 1, as for every clay command reading
    it), and no stage is written."""
    frames = tmp_path / "frames"
    frames.mkdir()
    shutil.copy(baked / "frames" / "dancer.0000.vdb", frames / "d.0000.vdb")
    hostile = os.path.join(SRC, "tests", "data", "reliability", "info-bitflip-6GB.vdb")
    shutil.copy(hostile, frames / "d.0001.vdb")
    with pytest.raises(clay.InputError, match=r"d\.0001\.vdb: truncated or corrupt: .* at byte 274"):
        clay.usd(frames / "d.####.vdb", output=tmp_path / "x.usda")
    done = cli("usd", frames / "d.####.vdb", "-o", tmp_path / "x.usda", check=False)
    assert done.returncode == 1 and "d.0001.vdb: truncated or corrupt" in done.stderr
    assert not (tmp_path / "x.usda").exists()


def test_every_grid_clay_writes_has_a_usd_field_type_and_class():
    from clay.stage import _usd_author

    for grid in clay._core.GRIDS:
        assert grid["value_type"] in _usd_author.DATA_TYPES, grid
        assert grid["grid_class"] in (*_usd_author.CLASSES, "unknown"), grid
    vectors = {g["name"] for g in clay._core.GRIDS if g["value_type"] == "vec3s"}
    assert vectors <= set(_usd_author.ROLES), vectors
