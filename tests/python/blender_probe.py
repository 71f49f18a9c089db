# SPDX-License-Identifier: Apache-2.0
"""Runs in Blender (the bpy module of .venv-blender, scripts/setup-blender.sh), for
tests/python/test_blender.py: `python blender_probe.py JOBS.json OUT.json`. Each job imports
something the way a user would (Blender's own OpenVDB or USD importer, clay.blender, the
add-on zip), in a fresh empty scene, and reports what Blender made of it: the Volume's
sequence settings, which file each scene frame loads and its grids, the world box, velocity
settings, the material's attributes, a mesh's vertices and colours per frame, and optionally
a tiny render's alpha and colour. Not a test module itself (pytest collects test_*.py)."""

import json
import os
import sys

import bpy
from mathutils import Vector


def fresh():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def frame_report(obj, frame):
    scene = bpy.context.scene
    scene.frame_set(frame)
    depsgraph = bpy.context.evaluated_depsgraph_get()
    grids = obj.evaluated_get(depsgraph).data.grids
    grids.load()
    box = None
    if grids.is_loaded and len(grids):
        bpy.context.view_layer.update()
        corners = [obj.matrix_world @ Vector(c) for c in obj.bound_box]
        box = [[min(c[i] for c in corners) for i in range(3)],
               [max(c[i] for c in corners) for i in range(3)]]
    return {"file": os.path.basename(grids.frame_filepath) if grids.frame_filepath else None,
            "loaded": bool(grids.is_loaded and len(grids)), "error": grids.error_message,
            "grids": sorted(g.name for g in grids) if grids.is_loaded else [], "box": box}


def material_report(volume):
    if not volume.materials or volume.materials[0] is None:
        return None
    tree = volume.materials[0].node_tree
    nodes = [n for n in tree.nodes if n.bl_idname == "ShaderNodeVolumePrincipled"]
    if not nodes:
        return {"principled": False}
    node = nodes[0]
    linked = any(link.from_node == node and link.to_node.bl_idname == "ShaderNodeOutputMaterial"
                 and link.to_socket.name == "Volume" for link in tree.links)
    return {"principled": True, "linked": linked,
            "density_attribute": node.inputs["Density Attribute"].default_value,
            "color_attribute": node.inputs["Color Attribute"].default_value,
            "color": list(node.inputs["Color"].default_value)}


def volume_report(obj, frames):
    v = obj.data
    out = {"name": obj.name, "filepath": os.path.basename(bpy.path.abspath(v.filepath)),
           "is_sequence": v.is_sequence, "frame_start": v.frame_start,
           "frame_duration": v.frame_duration, "frame_offset": v.frame_offset,
           "sequence_mode": v.sequence_mode, "rotation": list(obj.matrix_world.to_euler()),
           "scale": list(obj.matrix_world.to_scale()),
           "velocity_grid": getattr(v, "velocity_grid", None),
           "velocity_unit": getattr(v, "velocity_unit", None),
           "velocity_scale": getattr(v, "velocity_scale", None),
           "material": material_report(v)}
    out["frames"] = {str(f): frame_report(obj, f) for f in frames}
    return out


def mesh_report(obj, frames):
    out = {"name": obj.name, "modifiers": [m.type for m in obj.modifiers], "frames": {}}
    for f in frames:
        bpy.context.scene.frame_set(f)
        mesh = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).to_mesh()
        colours = {a.name: [a.domain, a.data_type] for a in mesh.color_attributes}
        first = None
        for name in colours:
            data = mesh.color_attributes[name].data
            if len(data):
                first = list(data[0].color)
                break
        out["frames"][str(f)] = {"vertices": len(mesh.vertices), "colours": colours,
                                 "first_colour": first}
        obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).to_mesh_clear()
    return out


def render(obj, job):
    """A Cycles render of the volume, orthographic along +Y (Blender's front view), with a
    transparent film: its alpha and colour per pixel, rows from the top."""
    scene = bpy.context.scene
    r = job["render"]
    cam_data = bpy.data.cameras.new("cam")
    cam_data.type = "ORTHO"
    cam_data.ortho_scale = r["size"]
    cam = bpy.data.objects.new("cam", cam_data)
    scene.collection.objects.link(cam)
    cx, cz = r["centre"]
    cam.location = (cx, -200.0, cz)
    cam.rotation_euler = (1.5707963267948966, 0.0, 0.0)
    cam_data.clip_end = 1000.0
    scene.camera = cam
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = r.get("samples", 4)
    scene.cycles.use_denoising = False
    scene.cycles.volume_step_rate = r.get("step_rate", 4.0)
    scene.render.resolution_x = scene.render.resolution_y = r["pixels"]
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = True
    scene.render.use_motion_blur = r.get("motion_blur", False)
    scene.render.motion_blur_shutter = r.get("shutter", 0.5)
    scene.render.fps = r.get("fps", 24)
    world = bpy.data.worlds.new("w")
    world.color = (0.0, 0.0, 0.0)
    scene.world = world
    # Light from the camera's side, so colour shows.
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    sun.data.energy = 5.0
    sun.rotation_euler = (1.5707963267948966, 0.0, 0.0)
    scene.collection.objects.link(sun)
    scene.frame_set(r["frame"])
    path = os.path.join(job["dir"], f"render-{job['index']}.png")
    scene.render.filepath = path
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    bpy.ops.render.render(write_still=True)
    image = bpy.data.images.load(path)
    w, h = image.size
    px = list(image.pixels)
    rows = []
    for y in range(h - 1, -1, -1):  # Blender's pixels start at the bottom row
        rows.append([px[4 * (y * w + x):4 * (y * w + x) + 4] for x in range(w)])
    return {"path": path, "rgba": rows}


def run(job):
    fresh()
    kind = job["kind"]
    before = set(bpy.data.objects)
    result = {"kind": kind, "version": list(bpy.app.version)}
    if kind == "native":  # Add > Volume > Import OpenVDB, the files of the sequence selected
        files = job["files"]
        bpy.ops.object.volume_import(
            filepath=files[0], directory=os.path.dirname(files[0]) + os.sep,
            files=[{"name": os.path.basename(f)} for f in files])
    elif kind == "usd":  # File > Import > Universal Scene Description, as it is
        result["ok"] = sorted(bpy.ops.wm.usd_import(filepath=job["path"]))
    elif kind == "clay":
        sys.path.insert(0, job["package"])
        import clay.blender
        clay.blender.import_sequence(job["path"], **job.get("options", {}))
    elif kind == "clay-usd":
        sys.path.insert(0, job["package"])
        import clay.blender
        clay.blender.import_stage(job["path"], **job.get("options", {}))
    elif kind == "addon":
        result["install"] = sorted(bpy.ops.preferences.addon_install(filepath=job["zip"]))
        result["enable"] = sorted(bpy.ops.preferences.addon_enable(module="clay_blender"))
        import clay_blender
        result["module"] = os.path.relpath(clay_blender.__file__,
                                           os.environ["BLENDER_USER_SCRIPTS"])
        result["import"] = sorted(bpy.ops.import_scene.clay_vdb(filepath=job["path"]))
    elif kind == "load":  # a .blend that python -m clay.blender --save wrote
        bpy.ops.wm.open_mainfile(filepath=job["path"])
        before = set()
    new = [o for o in bpy.data.objects if o not in before]
    for o in new:  # settings changed after the import, to show what they do
        if o.type == "VOLUME":
            for name, value in job.get("set", {}).items():
                setattr(o.data, name, value)
    result["objects"] = sorted(o.name for o in new)
    result["volumes"] = [volume_report(o, job["frames"]) for o in new if o.type == "VOLUME"]
    result["meshes"] = [mesh_report(o, job["frames"]) for o in new if o.type == "MESH"]
    if "render" in job:
        vols = [o for o in new if o.type == "VOLUME"]
        result["render"] = render(vols[0], job)
    return result


def main():
    with open(sys.argv[1]) as f:
        jobs = json.load(f)
    results = [run({**job, "index": i}) for i, job in enumerate(jobs)]
    with open(sys.argv[2], "w") as f:
        json.dump(results, f)


if __name__ == "__main__":
    main()
