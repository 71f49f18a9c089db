# SPDX-License-Identifier: Apache-2.0
"""Authoring the stage of clay.stage with usd-core: the Volume and its OpenVDBAsset fields,
the Mesh sequence, the stage metadata. Every value goes through pxr's schema API; no USD
text is written by hand."""

from __future__ import annotations

import os
from collections.abc import Callable

from pxr import Gf, Sdf, Tf, Usd, UsdGeom, UsdVol, Vt

from .._core import GRIDS
from ._ply_mesh import read_ply
from ._vdb_grids import FrameGrids, GridInfo
from ._vdb_header import is_text, printable
from .summary import StageSummary

# OpenVDB value types -> UsdVol fieldDataType tokens.
DATA_TYPES = {
    "float": "float", "double": "double", "half": "half", "int32": "int", "uint32": "uint",
    "int64": "int64", "bool": "bool", "mask": "mask", "string": "string",
    "vec2s": "float2", "vec2d": "double2", "vec2i": "int2",
    "vec3s": "float3", "vec3d": "double3", "vec3i": "int3", "vec3h": "half3",
}
# OpenVDB grid classes -> fieldClass; other classes author none.
CLASSES = {"fog volume": UsdVol.Tokens.fogVolume, "level set": UsdVol.Tokens.levelSet,
           "staggered": UsdVol.Tokens.staggered}
#: Clay's own grids (clay._core.GRIDS: what clay bake writes), by name.
CLAY_GRIDS = {g["name"]: g for g in GRIDS}


def _clay_grid(name: str) -> str:
    """`name`, one of Clay's grids: a rename on the C++ side fails here, at import, instead
    of authoring a stage without the grid's role."""
    if name not in CLAY_GRIDS:
        raise ImportError(f"clay._core.GRIDS has no grid {name!r}: {sorted(CLAY_GRIDS)}")
    return name


# Vector roles by the grid names Clay, Houdini and Blender use.
ROLES = {_clay_grid("vel"): UsdVol.Tokens.Vector, "v": UsdVol.Tokens.Vector,
         "velocity": UsdVol.Tokens.Vector, _clay_grid("Cd"): UsdVol.Tokens.Color,
         "color": UsdVol.Tokens.Color, "N": UsdVol.Tokens.Normal, "P": UsdVol.Tokens.Point}


def author(output: str, frames: list[FrameGrids], mesh_files: list[tuple[int | None, str]], *,
           fps: float, name: str, meters_per_unit: float,
           write: Callable[[Sdf.Layer], None],
           write_layer: Callable[[Sdf.Layer, str], None] | None = None) -> StageSummary:
    """The stage of `output`: the Volume of `frames` (none when `frames` is empty: a stage
    of the mesh sequence alone) and, with `mesh_files`, the mesh sequence, one binary layer
    per frame (mesh_layer_dir) that write_layer(layer, path) writes before write(root
    layer) writes the stage. Precondition: `frames` or `mesh_files` is not empty."""
    if not frames and not mesh_files:
        raise ValueError("a stage needs frames or meshes")
    root = Sdf.Layer.CreateAnonymous(os.path.basename(output))  # held here (see below)
    stage = Usd.Stage.Open(root)
    stage_dir = os.path.dirname(os.path.abspath(output))
    world = UsdGeom.Xform.Define(stage, "/World")
    stage.SetDefaultPrim(world.GetPrim())
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, meters_per_unit)
    stage.SetTimeCodesPerSecond(fps)
    stage.SetFramesPerSecond(fps)

    prim_name = Tf.MakeValidIdentifier(name)
    volume_path = f"/World/{prim_name}" if frames else ""
    summary = StageSummary(output, volume_path, [f.number for f in frames], [], fps)
    if frames:
        _author_volume(stage, volume_path, frames, stage_dir, summary)
    times = [f.number for f in frames]
    if mesh_files:
        if write_layer is None:
            raise ValueError("a mesh sequence needs write_layer")
        mesh_path = f"/World/{prim_name}_mesh"
        summary.mesh = mesh_path
        references = _author_mesh(stage, mesh_path, mesh_files, times, stage_dir,
                                  mesh_layer_dir(output), write_layer, fps)
        summary.mesh_frames = [t for t, _, _ in references]
        times += summary.mesh_frames
    stage.SetStartTimeCode(min(times))
    stage.SetEndTimeCode(max(times))
    layer = root
    # The frames' meshes are referenced in the layer once the stage is gone: a stage in
    # memory would resolve the relative paths against the working directory, and warn.
    del stage, world
    if mesh_files:
        with Sdf.ChangeBlock():
            for _, child, rel in references:
                spec = Sdf.CreatePrimInLayer(layer, child)
                spec.specifier, spec.typeName = Sdf.SpecifierDef, "Mesh"
                spec.referenceList.prependedItems.append(Sdf.Reference("./" + rel))
    write(layer)
    return summary


def _relative(path: str, stage_dir: str) -> str:
    rel = os.path.relpath(os.path.abspath(path), stage_dir)
    return rel if rel.startswith("../") else "./" + rel


def _field_grids(frames: list[FrameGrids], summary: StageSummary) -> list[GridInfo]:
    """One grid per name over all frames, in order of appearance (the first frame's
    description of it); grids of a type USD has no field data type for are left out, and so
    are grids whose names are not UTF-8 (a USD string cannot hold the bytes a reader would
    look the grid up by)."""
    grids: dict[str, GridInfo] = {}
    skipped: set[str] = set()
    for f in frames:
        summary.warnings.extend(f.warnings)
        for g in f.grids:
            if g.name in grids or g.name in skipped:
                continue
            if not is_text(g.name) or not is_text(g.type):
                summary.warnings.append(f"{printable(f.path)}: grid {printable(g.name)}: its "
                                        "name is not UTF-8, which a USD fieldName cannot "
                                        "hold; left out")
                skipped.add(g.name)
                continue
            if g.type not in DATA_TYPES:
                summary.warnings.append(f"{printable(f.path)}: grid {g.name} of type {g.type} "
                                        "has no USD field data type; left out")
                skipped.add(g.name)
                continue
            grids[g.name] = g
    return list(grids.values())


def _author_volume(stage: Usd.Stage, path: str, frames: list[FrameGrids], stage_dir: str,
                   summary: StageSummary) -> None:
    volume = UsdVol.Volume.Define(stage, path)
    used: set[str] = set()
    next_suffix: dict[str, int] = {}
    extent = volume.CreateExtentAttr()
    # Each frame's grid names, once: looking them up per grid and frame is then linear.
    names_of = [{g.name for g in f.grids} for f in frames]
    paths_of = [Sdf.AssetPath(_relative(f.path, stage_dir)) for f in frames]
    fields: list[tuple[GridInfo, str]] = []
    for grid in _field_grids(frames, summary):
        prim_name = base = Tf.MakeValidIdentifier(grid.name)
        while prim_name in used:  # grids whose names differ only in invalid characters
            next_suffix[base] = next_suffix.get(base, 1) + 1
            prim_name = f"{base}_{next_suffix[base]}"
        used.add(prim_name)
        fields.append((grid, prim_name))
    # Defining thousands of sibling prims one by one is quadratic in pxr (each is composed
    # as it comes); their specs made in one change block first, each Define is quick.
    layer = stage.GetRootLayer()
    with Sdf.ChangeBlock():
        for _, prim_name in fields:
            Sdf.CreatePrimInLayer(layer, f"{path}/{prim_name}").specifier = Sdf.SpecifierDef
    for grid, prim_name in fields:
        asset = UsdVol.OpenVDBAsset.Define(stage, f"{path}/{prim_name}")
        asset.CreateFieldNameAttr(grid.name)
        asset.CreateFieldDataTypeAttr(DATA_TYPES[grid.type])
        if grid.grid_class in CLASSES:
            asset.CreateFieldClassAttr(CLASSES[grid.grid_class])
        if grid.name in ROLES and DATA_TYPES[grid.type].endswith("3"):
            asset.CreateVectorDataRoleHintAttr(ROLES[grid.name])
        volume.CreateFieldRelationship(prim_name, asset.GetPath())
        file_path = asset.CreateFilePathAttr()
        for f, names, asset_path in zip(frames, names_of, paths_of, strict=True):
            t = Usd.TimeCode(f.number)
            if grid.name in names:
                file_path.Set(asset_path, t)
            else:
                file_path.Set(Sdf.ValueBlock(), t)  # the grid is absent from this frame
        summary.fields.append(grid.name)
    for f in frames:
        box = f.bounds() or ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        extent.Set(Vt.Vec3fArray([Gf.Vec3f(*box[0]), Gf.Vec3f(*box[1])]), Usd.TimeCode(f.number))


def _sampled(attr: Usd.Attribute, value: object, empty: object, at: int,
             empty_at: list[int]) -> None:
    """`value` at time code `at`, `empty` (an array of none) at each of `empty_at`."""
    attr.Set(value, Usd.TimeCode(at))
    for t in empty_at:
        attr.Set(empty, Usd.TimeCode(t))


def mesh_layer_dir(output: str) -> str:
    """The directory of a stage's mesh layers, relative to the stage: STEM.meshes beside
    dancer.usda is dancer.meshes."""
    return os.path.splitext(os.path.basename(output))[0] + ".meshes"


def _author_mesh(stage: Usd.Stage, path: str, files: list[tuple[int | None, str]],
                 volume_times: list[int], stage_dir: str, layer_dir: str,
                 write_layer: Callable[[Sdf.Layer, str], None],
                 fps: float) -> list[tuple[int, str, str]]:
    """The mesh sequence: under the Xform `path`, one Mesh prim a frame (frame_0007),
    referencing that frame's binary layer (LAYER_DIR/NAME.0007.usdc). Each frame's mesh holds
    its points, topology, normals, displayColor, velocities and the `component` primvar at its
    own time code and
    empty arrays at the first frame's (if later) and the next frame's: arrays of different
    lengths are never interpolated, so no reader blends two frames' points, whatever their
    vertex counts; a renderer blurs from `velocities` instead. Its extent is the frame's
    box at every time (an empty mesh is within it). Each layer has the stage's rate `fps`
    (timeCodesPerSecond): pxr scales a referenced layer's time codes by the ratio of the
    two rates, which would move a frame's samples off its time code. Writes the layers;
    returns (time code, the frame's prim path, its layer's path relative to the stage) for
    each, for the caller to reference."""
    UsdGeom.Xform.Define(stage, path)
    base = os.path.basename(path)
    times = [number if number is not None else (volume_times[0] if volume_times else 1)
             for number, _ in files]
    references: list[tuple[int, str, str]] = []
    for i, ((_, file), t_value) in enumerate(zip(files, times, strict=True)):
        m = read_ply(file)
        empty_at = ([times[0]] if i > 0 else []) + ([times[i + 1]] if i + 1 < len(times) else [])
        layer = Sdf.Layer.CreateAnonymous(f"{base}.usdc")
        frame_stage = Usd.Stage.Open(layer)
        mesh = UsdGeom.Mesh.Define(frame_stage, "/Mesh")
        frame_stage.SetDefaultPrim(mesh.GetPrim())
        frame_stage.SetTimeCodesPerSecond(fps)  # the stage's, so no time scale between them
        frame_stage.SetFramesPerSecond(fps)
        mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)  # triangles, not a cage
        pts = Vt.Vec3fArray.FromNumpy(m.points)
        mesh.CreateExtentAttr(UsdGeom.PointBased.ComputeExtent(pts))
        at = (t_value, empty_at)
        _sampled(mesh.CreatePointsAttr(), pts, Vt.Vec3fArray(), *at)
        _sampled(mesh.CreateFaceVertexCountsAttr(), Vt.IntArray.FromNumpy(m.counts),
                 Vt.IntArray(), *at)
        _sampled(mesh.CreateFaceVertexIndicesAttr(), Vt.IntArray.FromNumpy(m.indices),
                 Vt.IntArray(), *at)
        if m.normals is not None:
            normals = mesh.CreateNormalsAttr()
            mesh.SetNormalsInterpolation(UsdGeom.Tokens.vertex)
            _sampled(normals, Vt.Vec3fArray.FromNumpy(m.normals), Vt.Vec3fArray(), *at)
            # USD's default is counter-clockwise front faces; say so if the file's
            # triangles wind the other way round their normals.
            if m.winding() < 0:
                mesh.CreateOrientationAttr(UsdGeom.Tokens.leftHanded)
        if m.colours is not None:
            colours = mesh.CreateDisplayColorPrimvar(UsdGeom.Tokens.vertex)
            _sampled(colours.GetAttr(), Vt.Vec3fArray.FromNumpy(m.colours), Vt.Vec3fArray(),
                     *at)
        if m.velocities is not None:
            _sampled(mesh.CreateVelocitiesAttr(), Vt.Vec3fArray.FromNumpy(m.velocities),
                     Vt.Vec3fArray(), *at)
        if m.components is not None:
            # Each vertex's winning component (the PLY's `component`; -1: none), the index
            # into the frame's component names (`clay info FRAME.vdb`).
            component = UsdGeom.PrimvarsAPI(mesh).CreatePrimvar(
                "component", Sdf.ValueTypeNames.IntArray, UsdGeom.Tokens.vertex)
            _sampled(component.GetAttr(), Vt.IntArray.FromNumpy(m.components), Vt.IntArray(),
                     *at)
        rel = f"{layer_dir}/{base}.{t_value:04d}.usdc"
        write_layer(layer, os.path.join(stage_dir, rel))
        child_name = Tf.MakeValidIdentifier(f"frame_{t_value:04d}")
        references.append((t_value, f"{path}/{child_name}", rel))
    return references
