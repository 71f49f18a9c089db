# SPDX-License-Identifier: Apache-2.0
"""``clay-usd``, run by ``clay usd`` (an external subcommand, git-style) and by
``clay bake --usd``: a USD stage of baked frames. See clay.stage for what it holds."""

from __future__ import annotations

import argparse
import sys

from .._console import run_guarded

DESCRIPTION = (
    "Write a USD stage (usd-core) of the .vdb frames of PATTERN on disk: a UsdVol.Volume "
    "whose OpenVDBAsset fields (one per grid: density, surface, field, component, Cd, vel, "
    "...) have a filePath sampled at each frame's time code, relative to the stage, and an "
    "extent per frame from the grids' bounds; upAxis Y. With --meshes, also the mesh "
    "sequence of `clay mesh` PLY files: a UsdGeom.Mesh a frame, each in its own binary "
    "layer in STAGE.meshes/ (points, triangles, normals, displayColor from the colours, "
    "velocities from vx vy vz), empty on the other frames so no reader blends two frames. "
    "With --meshes and no PATTERN, a stage of the mesh sequence alone (what `clay mesh "
    "--usd` writes). Load it in Houdini Solaris, Blender or usdview (docs/pipeline.md).")


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="clay usd", description=DESCRIPTION)
    p.add_argument("pattern", metavar="PATTERN", nargs="?",
                   help="The frames: a pattern such as out/dancer.####.vdb (every frame "
                        "present is used) or one .vdb file; may be left out with --meshes "
                        "(a stage of the meshes alone)")
    p.add_argument("-o", "--output", metavar="STAGE", required=True,
                   help="The stage to write: .usda (text), .usdc (binary) or .usd; written "
                        "whole or not at all, best beside the frames")
    p.add_argument("--fps", type=float, metavar="F",
                   help="Frames (and time codes) per second (default: the frames' fps "
                        "metadata, else 24; PLY meshes carry none)")
    p.add_argument("--name", metavar="PRIM",
                   help="The Volume prim's name under /World, and with meshes NAME_mesh "
                        "the mesh sequence's (default: the pattern's stem, e.g. dancer; "
                        "without PATTERN, the mesh pattern's)")
    p.add_argument("--meters-per-unit", type=float, metavar="M",
                   help="The stage's metersPerUnit: metres in one Clay world unit "
                        "(default 1)")
    p.add_argument("--meshes", metavar="MESH_PATTERN",
                   help="Also (or, without PATTERN, only) the mesh sequence of these PLY "
                        "files (out/dancer.####.ply, from clay mesh): a UsdGeom.Mesh a "
                        "frame, in STAGE.meshes/")
    p.add_argument("-q", "--quiet", action="store_true", help="No summary line")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    return run_guarded("clay usd", lambda: _write(args))


def _write(args: argparse.Namespace) -> int:
    from .write import write_stage

    summary = write_stage(args.pattern, args.output, fps=args.fps, name=args.name,
                          meters_per_unit=args.meters_per_unit, meshes=args.meshes)
    for w in summary.warnings:
        print(f"clay usd: warning: {w}", file=sys.stderr)
    if not args.quiet:
        print(f"clay usd: {summary.describe()}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
