# SPDX-License-Identifier: Apache-2.0
"""clay.blender: Clay's frames in Blender (docs/pipeline.md, "Blender").

Blender's own importers get a Clay bake wrong in ways a shot cannot live with: its OpenVDB
importer (Add > Volume > Import OpenVDB) keeps the files' +Y up (it stands up only files whose
`creator` starts with "Houdini"), starts every sequence at scene frame 1 and measures
velocity per FRAME; its USD importer in Blender 4.2 and 4.3 loads a stage's frames at the
wrong scene frames (no frame offset) and ignores metersPerUnit. clay.blender imports a
sequence so that scene frame F loads the file of frame F, Z up, with `vel` per SECOND and a
Principled Volume reading `density` and `Cd`:

- in Blender, or Python with the `bpy` module: ``python -m clay.blender import
  out/d.####.vdb [--save d.blend]`` (``python -m clay.blender --help``), or
  ``clay.blender.import_sequence(pattern)`` / ``clay.blender.import_stage(stage)``;
- as an add-on: ``python -m clay.blender zip clay_blender.zip`` (any Python, no Blender
  needed) makes the add-on zip to install in Blender (Preferences > Add-ons > Install from
  Disk); it adds File > Import > Clay VDB Sequence and Clay USD Stage.

This package imports nothing outside itself and the standard library (the add-on zip is this
package alone), and `bpy` only where Blender's objects are made.
"""

from __future__ import annotations

from typing import Any

bl_info = {
    "name": "Clay",
    "author": "Clay",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > Clay VDB Sequence / Clay USD Stage",
    "description": "Clay's .vdb sequences and USD stages on the right frames, Z up, with "
                   "motion blur from vel and a Principled Volume reading density and Cd",
    "category": "Import-Export",
}


def import_sequence(pattern: str, **options: Any) -> Any:
    """See clay.blender._scene.import_sequence."""
    from ._scene import import_sequence as run
    return run(pattern, **options)


def import_stage(path: str, **options: Any) -> list[Any]:
    """See clay.blender._scene.import_stage."""
    from ._scene import import_stage as run
    return run(path, **options)


def main(argv: list[str] | None = None) -> int:
    """`python -m clay.blender ARGS`; inside Blender, the words after `--`."""
    from ._cli import main as run
    return run(argv)


def register() -> None:
    from ._addon import register as run
    run()


def unregister() -> None:
    from ._addon import unregister as run
    run()
