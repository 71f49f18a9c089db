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
           write: Callable[[Sdf.Layer], None]) -> StageSummary:
    stage = Usd.Stage.CreateInMemory(os.path.basename(output))
    stage_dir = os.path.dirname(os.path.abspath(output))
    world = UsdGeom.Xform.Define(stage, "/World")
    stage.SetDefaultPrim(world.GetPrim())
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, meters_per_unit)
    stage.SetTimeCodesPerSecond(fps)
    stage.SetFramesPerSecond(fps)

    prim_name = Tf.MakeValidIdentifier(name)
    volume_path = f"/World/{prim_name}"
    summary = StageSummary(output, volume_path, [f.number for f in frames], [], fps)
    _author_volume(stage, volume_path, frames, stage_dir, summary)
    times = [f.number for f in frames]
    if mesh_files:
        mesh_path = f"/World/{prim_name}_mesh"
        summary.mesh = mesh_path
        summary.mesh_frames = _author_mesh(stage, mesh_path, mesh_files, times)
        times += summary.mesh_frames
    stage.SetStartTimeCode(min(times))
    stage.SetEndTimeCode(max(times))
    write(stage.GetRootLayer())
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


def _author_mesh(stage: Usd.Stage, path: str, files: list[tuple[int | None, str]],
                 volume_times: list[int]) -> list[int]:
    mesh = UsdGeom.Mesh.Define(stage, path)
    mesh.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)  # triangles, not a cage
    points, counts, indices = (mesh.CreatePointsAttr(), mesh.CreateFaceVertexCountsAttr(),
                               mesh.CreateFaceVertexIndicesAttr())
    extent = mesh.CreateExtentAttr()
    normals = colours = velocities = None
    orientation_set = False
    times: list[int] = []
    for number, file in files:
        t_value = number if number is not None else (volume_times[0] if volume_times else 1)
        t = Usd.TimeCode(t_value)
        m = read_ply(file)
        pts = Vt.Vec3fArray.FromNumpy(m.points)
        points.Set(pts, t)
        counts.Set(Vt.IntArray.FromNumpy(m.counts), t)
        indices.Set(Vt.IntArray.FromNumpy(m.indices), t)
        extent.Set(UsdGeom.PointBased.ComputeExtent(pts), t)
        if m.normals is not None:
            if normals is None:
                normals = mesh.CreateNormalsAttr()
                mesh.SetNormalsInterpolation(UsdGeom.Tokens.vertex)
            normals.Set(Vt.Vec3fArray.FromNumpy(m.normals), t)
            if not orientation_set:
                # USD's default is counter-clockwise front faces; say so if the file's
                # triangles wind the other way round their normals.
                if m.winding() < 0:
                    mesh.CreateOrientationAttr(UsdGeom.Tokens.leftHanded)
                orientation_set = True
        if m.colours is not None:
            if colours is None:
                colours = mesh.CreateDisplayColorPrimvar(UsdGeom.Tokens.vertex)
            colours.Set(Vt.Vec3fArray.FromNumpy(m.colours), t)
        if m.velocities is not None:
            if velocities is None:
                velocities = mesh.CreateVelocitiesAttr()
            velocities.Set(Vt.Vec3fArray.FromNumpy(m.velocities), t)
        times.append(t_value)
    return times
