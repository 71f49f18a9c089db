# SPDX-License-Identifier: Apache-2.0
"""What clay.blender does in Blender (bpy): a Volume object reading a Clay .vdb sequence on
the scene frames its files' metadata name, stood up from Clay's Y-up to Blender's Z-up, with
motion blur from `vel` in units per second and a Principled Volume reading `density` and
`Cd`; and the same set-up on the Volumes Blender's USD importer makes from a Clay stage,
with the frame offset Blender 4.2 and 4.3 leave out (docs/pipeline.md, "Blender")."""

from __future__ import annotations

import math
import os
import re
from typing import Any

import bpy

from ._frames import Frame, FramesError, frames_of

#: Clay's grids, by the roles clay.blender gives them.
DENSITY, COLOUR, VELOCITY = "density", "Cd", "vel"


def _scene_frame(frames: list[Frame]) -> int:
    """The scene frame of the first file: its `frame` metadata (what `clay bake` wrote:
    the file number, --frame-offset included), else its file number."""
    first = frames[0]
    return first.frame if first.frame is not None else first.number


def material_for(name: str, grids: list[str]) -> Any:
    """A material whose Principled Volume reads `density` and, where the frames have it,
    colour from `Cd` (with the node's Color white, so Cd is the colour, not a tint)."""
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    nodes.clear()
    out = nodes.new("ShaderNodeOutputMaterial")
    out.location = (300, 0)
    volume = nodes.new("ShaderNodeVolumePrincipled")
    volume.inputs["Density Attribute"].default_value = DENSITY
    if COLOUR in grids:
        volume.inputs["Color Attribute"].default_value = COLOUR
        volume.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    links.new(volume.outputs["Volume"], out.inputs["Volume"])
    return mat


def set_up_volume(volume: Any, grids: list[str], *, material: bool = True) -> list[str]:
    """Motion blur from `vel` (per second) and the material, on a Volume datablock. Returns
    what could not be set in this Blender (an older one without velocity settings)."""
    missing = []
    if VELOCITY in grids:
        if hasattr(volume, "velocity_grid"):
            # Blender takes a velocity grid's name only from grids it has loaded, and loads
            # a sequence's for the frame the scene was last evaluated at: the first frame's,
            # for the moment (the object is in the scene).
            scene = bpy.context.scene
            current = scene.frame_current
            if volume.is_sequence:
                scene.frame_set(volume.frame_start)
            volume.grids.load()
            volume.velocity_grid = VELOCITY
            scene.frame_set(current)
        for attr, value in (("velocity_grid", VELOCITY), ("velocity_unit", "SECOND"),
                            ("velocity_scale", 1.0)):
            if not hasattr(volume, attr):
                missing.append(attr)
            elif attr != "velocity_grid":
                setattr(volume, attr, value)
    if material:
        volume.materials.clear()
        volume.materials.append(material_for(volume.name, grids))
    return missing


def import_sequence(pattern: str, *, name: str | None = None, meters_per_unit: float = 1.0,
                    material: bool = True, set_frame_range: bool = False,
                    collection: Any = None) -> Any:
    """Imports the Clay .vdb sequence PATTERN (d.####.vdb, or one of its files) as a Volume
    object in the current scene and returns it.

    - Scene frame F loads the file that clay bake wrote for frame F: `frame_start` is the
      first file's `frame` metadata, `frame_offset` its file number less one (Blender loads
      file number F - frame_start + 1 + frame_offset), `frame_duration` the span of file
      numbers, sequence mode Clip (nothing outside the frames).
    - Clay's +Y up becomes Blender's +Z up: the object is turned 90 degrees about X (the
      files are not touched), and scaled by `meters_per_unit`.
    - `vel` is the velocity grid, in units per SECOND (Clay's), velocity scale 1; a
      Principled Volume reads `density` and `Cd` (material=False leaves it out).
    - set_frame_range: the scene's frame range (and fps, from the files' `fps`) become the
      sequence's.
    """
    if not meters_per_unit > 0 or not math.isfinite(meters_per_unit):
        raise FramesError(f"meters per unit must be a positive number, not {meters_per_unit}")
    frames = frames_of(pattern)
    first, last = frames[0], frames[-1]
    start = _scene_frame(frames)
    for f in frames:  # the metadata and the numbers must agree on one offset
        if f.frame is not None and f.frame - f.number != start - first.number:
            raise FramesError(f"{f.path}: its frame metadata {f.frame} does not follow "
                              f"{first.path}'s ({start}) as its file number does")
    grids = sorted({g for f in frames for g in f.grids})
    stem = re.sub(r"\.vdb$", "", os.path.basename(first.path), flags=re.IGNORECASE)
    stem = re.sub(r"[._-]*-?\d+$", "", stem)  # d.0001 -> d
    name = name or stem or "clay"
    volume = bpy.data.volumes.new(name)
    volume.filepath = os.path.abspath(first.path)
    volume.is_sequence = len(frames) > 1  # one file: a still, on every frame
    volume.frame_start = start
    volume.frame_duration = last.number - first.number + 1
    volume.frame_offset = first.number - 1
    volume.sequence_mode = "CLIP"
    obj = bpy.data.objects.new(name, volume)
    (collection or bpy.context.scene.collection).objects.link(obj)
    obj.rotation_euler = (math.pi / 2, 0.0, 0.0)
    obj.scale = (meters_per_unit,) * 3
    missing = set_up_volume(volume, grids, material=material)
    obj["clay_sequence"] = os.path.abspath(pattern)
    if missing:
        obj["clay_not_set"] = ", ".join(missing)
    if set_frame_range:
        scene = bpy.context.scene
        scene.frame_start, scene.frame_end = start, start + last.number - first.number
        if first.fps is not None:
            scene.render.fps, scene.render.fps_base = _fps(first.fps)
    return obj


def _fps(fps: float) -> tuple[int, float]:
    """Blender's fps and fps_base for a rate (23.976 as 24 / 1.001)."""
    whole = round(fps)
    if abs(whole - fps) < 1e-6:
        return whole, 1.0
    whole = math.ceil(fps)
    return whole, whole / fps


def _file_number(path: str) -> int | None:
    m = re.search(r"(-?\d+)\.vdb$", os.path.basename(path), re.IGNORECASE)
    return int(m.group(1)) if m else None


def fix_usd_volume(obj: Any, *, material: bool = True) -> None:
    """A Volume object Blender's USD importer made from a Clay stage, set up as
    import_sequence does: Blender 4.2 and 4.3 set `frame_start` to the first filePath time
    sample but leave `frame_offset` 0, so scene frame F loads file F - start + 1 (a 0-based
    stage one frame late, a 1001 one not at all); a Clay stage's time codes are its files'
    numbers, so the offset is the first file's number less one (what Blender 4.4 sets)."""
    volume = obj.data
    if volume.is_sequence:
        number = _file_number(bpy.path.abspath(volume.filepath))
        if number is not None:
            volume.frame_offset = number - 1
    grids: list[str] = []
    path = bpy.path.abspath(volume.filepath)
    if os.path.isfile(path):
        from ._frames import read_header
        grids = read_header(path)[1]
    set_up_volume(volume, grids, material=material)


def import_stage(path: str, *, scale: float | None = None, material: bool = True) -> list[Any]:
    """Blender's USD importer on a Clay stage, then fix_usd_volume on each Volume it made.
    scale: for Blender 4.2 and 4.3, which do not apply the stage's metersPerUnit (4.4 and
    later do, with apply_unit_conversion_scale), give it here. Returns the new objects."""
    if not os.path.isfile(path):
        raise FramesError(f"{path}: no such stage")
    before = set(bpy.data.objects)
    options: dict[str, Any] = {"filepath": os.path.abspath(path)}
    if scale is not None:
        if not scale > 0 or not math.isfinite(scale):
            raise FramesError(f"scale must be a positive number, not {scale}")
        options["scale"] = scale
        if "apply_unit_conversion_scale" in bpy.ops.wm.usd_import.get_rna_type().properties:
            options["apply_unit_conversion_scale"] = False  # the given scale, not twice
    if "FINISHED" not in bpy.ops.wm.usd_import(**options):
        raise FramesError(f"{path}: Blender's USD importer failed")
    new = [o for o in bpy.data.objects if o not in before]
    for obj in new:
        if obj.type == "VOLUME":
            fix_usd_volume(obj, material=material)
    return new
