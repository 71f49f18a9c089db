# SPDX-License-Identifier: Apache-2.0
"""The add-on's operators: File > Import > Clay VDB Sequence (.vdb) and Clay USD Stage."""

# No `from __future__ import annotations` here: Blender reads the operators' bpy.props
# annotations as objects.
from typing import Any

import bpy
from bpy_extras.io_utils import ImportHelper

from ._frames import FramesError
from ._scene import import_sequence, import_stage


class IMPORT_SCENE_OT_clay_vdb(bpy.types.Operator, ImportHelper):  # type: ignore[misc]
    """Import a Clay .vdb sequence on its own frames, Z up, blurred by vel"""
    bl_idname = "import_scene.clay_vdb"
    bl_label = "Import Clay VDB Sequence"
    bl_options = {"REGISTER", "UNDO"}
    filename_ext = ".vdb"
    filter_glob: bpy.props.StringProperty(default="*.vdb", options={"HIDDEN"})  # type: ignore[valid-type]
    meters_per_unit: bpy.props.FloatProperty(  # type: ignore[valid-type]
        name="Meters per Unit", default=1.0, min=1e-9, description="Metres in one Clay unit")
    material: bpy.props.BoolProperty(  # type: ignore[valid-type]
        name="Material", default=True, description="A Principled Volume reading density, Cd")
    set_frame_range: bpy.props.BoolProperty(  # type: ignore[valid-type]
        name="Set Frame Range", default=False,
        description="Set the scene's frame range and fps to the sequence's")

    def execute(self, context: Any) -> set[str]:
        try:
            import_sequence(self.filepath, meters_per_unit=self.meters_per_unit,
                            material=self.material, set_frame_range=self.set_frame_range,
                            collection=context.collection)
        except FramesError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}


class IMPORT_SCENE_OT_clay_usd(bpy.types.Operator, ImportHelper):  # type: ignore[misc]
    """Import a Clay USD stage with Blender's importer, on the stage's frames"""
    bl_idname = "import_scene.clay_usd"
    bl_label = "Import Clay USD Stage"
    bl_options = {"REGISTER", "UNDO"}
    filename_ext = ".usda"
    filter_glob: bpy.props.StringProperty(  # type: ignore[valid-type]
        default="*.usd;*.usda;*.usdc", options={"HIDDEN"})
    scale: bpy.props.FloatProperty(  # type: ignore[valid-type]
        name="Scale", default=1.0, min=1e-9,
        description="The stage's metersPerUnit (Blender 4.2 and 4.3 ignore it)")
    material: bpy.props.BoolProperty(  # type: ignore[valid-type]
        name="Material", default=True, description="A Principled Volume reading density, Cd")

    def execute(self, context: Any) -> set[str]:
        try:
            import_stage(self.filepath, scale=None if self.scale == 1.0 else self.scale,
                         material=self.material)
        except FramesError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}


def _menu(self: Any, context: Any) -> None:
    self.layout.operator(IMPORT_SCENE_OT_clay_vdb.bl_idname, text="Clay VDB Sequence (.vdb)")
    self.layout.operator(IMPORT_SCENE_OT_clay_usd.bl_idname, text="Clay USD Stage (.usd*)")


CLASSES = (IMPORT_SCENE_OT_clay_vdb, IMPORT_SCENE_OT_clay_usd)


def register() -> None:
    for c in CLASSES:
        bpy.utils.register_class(c)
    bpy.types.TOPBAR_MT_file_import.append(_menu)


def unregister() -> None:
    bpy.types.TOPBAR_MT_file_import.remove(_menu)
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)
