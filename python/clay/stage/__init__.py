# SPDX-License-Identifier: Apache-2.0
"""clay.stage: USD stages of baked Clay sequences, written with usd-core (``pxr``): what
``clay usd`` and ``clay bake --usd`` write, for Houdini Solaris, Blender, usdview, Omniverse
and RenderMan (docs/pipeline.md). (A package named ``clay.usd`` would clash with the
function ``clay.usd``, `clay usd` in-process.)

The stage holds, under its default prim ``/World``:

- ``/World/<name>``, a ``UsdVol.Volume`` whose ``field:<grid>`` relationships point at one
  ``UsdVol.OpenVDBAsset`` per grid the frames hold (``density``, ``surface``, ``field``,
  ``component``, ``Cd``, ``vel``, ...): ``fieldName`` the grid's name, ``fieldDataType`` from
  its value type, ``fieldClass`` for fog volumes and level sets, ``vectorDataRoleHint``
  Vector for ``vel`` and Color for ``Cd``, and ``filePath`` sampled at every frame's time
  code with the frame file's path relative to the stage (``./dancer.0001.vdb``). The
  volume's ``extent`` is sampled per frame from the grids' active bounds.
- with ``meshes``, ``/World/<name>_mesh``, an Xform holding one ``UsdGeom.Mesh`` a frame
  (``frame_0007``), each referencing its own binary layer ``STAGE.meshes/<name>_mesh.0007.usdc``
  with the frame's points, topology, normals, ``displayColor`` (the PLY's colours, linear)
  and ``velocities`` (a PLY's vx vy vz) at its time code and empty arrays at the first and
  the next frame's, so no reader interpolates two frames' points. Each layer has the
  stage's timeCodesPerSecond (pxr retimes a layer whose rate differs by the ratio).
- with ``meshes`` and no frames (``pattern`` None), the mesh sequence alone: the same
  ``/World/<name>_mesh`` and layers, ``<name>`` the mesh pattern's stem, and no Volume.

Time codes are the frame numbers of the files (a lone PLY without one is time code 1);
``startTimeCode``/``endTimeCode`` span the frames present; ``timeCodesPerSecond`` =
``framesPerSecond`` = ``fps`` (given, else the frames' ``fps`` metadata, else 24; a PLY
records none); ``upAxis`` is Y and ``metersPerUnit`` as given (1 by
default: one Clay world unit is a metre, as Houdini and Blender assume).

The stage is written whole or not at all (a temporary beside it renamed over it, mode 0666
less the umask), and scanning the frames plus writing happens under a lock of the stage's
own (``.STAGE.clay-lock`` beside it, removed after), so chunks of a bake finishing together
leave a stage with every frame any of them wrote. Another process holding that lock is
waited for up to 60 seconds (``CLAY_STAGE_LOCK_TIMEOUT``), then the write fails (IoError).
Grids whose names are not UTF-8 are left out (a USD string cannot name them), and paths that
are not UTF-8 are refused (UsageError).
"""

from .summary import StageSummary
from .write import DEFAULT_FPS, STAGE_EXTENSIONS, frames_of, pattern_stem, write_stage

__all__ = ["DEFAULT_FPS", "STAGE_EXTENSIONS", "StageSummary", "frames_of", "pattern_stem",
           "write_stage"]
