# SPDX-License-Identifier: Apache-2.0
"""The command line of clay.blender (`python -m clay.blender`, or clay.blender.main inside
Blender): `import` a .vdb sequence, `import-usd` a stage, `zip` the add-on. A user's error
(no frames, a bad number, no bpy) is one line on stderr and exit status 2, an error Blender
reports (an unwritable --save) exit status 3; no traceback."""

from __future__ import annotations

import argparse
import os
import sys
import zipfile

from ._frames import FramesError

PROG = "clay.blender"
#: The add-on's package name inside the zip (Blender's add-on modules are top-level).
ADDON = "clay_blender"


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not value > 0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"must be a positive number: {text!r}")
    return value


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=PROG, description=(
        "Clay's frames in Blender: a .vdb sequence (or a USD stage) on the scene frames its "
        "files name, stood up Z-up, with vel as the velocity grid in units per second and a "
        "Principled Volume reading density and Cd. Run it in Blender (blender -b "
        "--python-expr 'import clay.blender; clay.blender.main()' -- ARGS) or in a Python "
        "with the bpy module; without --save the import lasts as long as the session."))
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    imp = sub.add_parser("import", help="import a .vdb sequence as a Volume object",
                         description="Import the .vdb sequence PATTERN as a Volume object.")
    imp.add_argument("pattern", metavar="PATTERN",
                     help="the frames: out/d.####.vdb (or #, %%04d), or one of its files")
    imp.add_argument("--name", help="the object's name (default: the files' stem)")
    imp.add_argument("--meters-per-unit", type=_positive, default=1.0, metavar="M",
                     help="the object's scale: metres in one Clay unit (default 1; what "
                          "clay usd --meters-per-unit takes)")
    imp.add_argument("--set-frame-range", action="store_true",
                     help="also set the scene's frame range to the sequence's, and its fps "
                          "to the files' fps metadata")
    usd = sub.add_parser("import-usd", help="Blender's USD importer on a Clay stage, fixed up",
                         description="Import a Clay USD stage with Blender's USD importer, then "
                                     "give each Volume the frame offset Blender 4.2/4.3 leave "
                                     "out, vel as velocity per second and the material.")
    usd.add_argument("stage", metavar="STAGE", help="the .usda/.usdc/.usd stage")
    usd.add_argument("--scale", type=_positive, metavar="S",
                     help="scale the import by S: give the stage's metersPerUnit in Blender "
                          "4.2 and 4.3, which ignore it (4.4 and later apply it themselves "
                          "when this is not given)")
    for cmd in (imp, usd):
        cmd.add_argument("--no-material", action="store_true",
                         help="no Principled Volume material")
        cmd.add_argument("--save", metavar="FILE.blend",
                         help="save the scene as FILE.blend afterwards")
    z = sub.add_parser("zip", help="write the Blender add-on zip (needs no Blender)",
                       description="Write the add-on zip, to install in Blender with "
                                   "Preferences > Add-ons > Install from Disk.")
    z.add_argument("output", metavar="OUT.zip")
    return p


def write_zip(output: str) -> list[str]:
    """The add-on zip: this package's modules under clay_blender/. Returns its names."""
    here = os.path.dirname(os.path.abspath(__file__))
    names = []
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    with zipfile.ZipFile(output, "w", zipfile.ZIP_DEFLATED) as z:
        for name in sorted(os.listdir(here)):
            if name.endswith(".py"):
                z.write(os.path.join(here, name), f"{ADDON}/{name}")
                names.append(f"{ADDON}/{name}")
    return names


def _argv(argv: list[str] | None) -> list[str]:
    if argv is not None:
        return argv
    if "--" in sys.argv:  # inside Blender: its own arguments come first
        return sys.argv[sys.argv.index("--") + 1:]
    return sys.argv[1:]


def main(argv: list[str] | None = None) -> int:
    p = _parser()
    args = p.parse_args(_argv(argv))
    try:
        if args.command == "zip":
            names = write_zip(args.output)
            print(f"{PROG}: wrote {args.output} ({len(names)} files); install it in Blender "
                  "with Preferences > Add-ons > Install from Disk", file=sys.stderr)
            return 0
        try:
            import bpy
        except ImportError:
            print(f"{PROG}: {args.command} runs in Blender, or a Python with the bpy module "
                  "(pip install bpy); this Python has no bpy", file=sys.stderr)
            return 2
        from . import _scene
        if args.command == "import":
            obj = _scene.import_sequence(args.pattern, name=args.name,
                                         meters_per_unit=args.meters_per_unit,
                                         material=not args.no_material,
                                         set_frame_range=args.set_frame_range)
            v = obj.data
            print(f"{PROG}: imported {obj.name}: scene frames {v.frame_start}-"
                  f"{v.frame_start + v.frame_duration - 1} load {bpy.path.abspath(v.filepath)}"
                  " and the rest of the sequence", file=sys.stderr)
        else:
            objs = _scene.import_stage(args.stage, scale=args.scale,
                                       material=not args.no_material)
            print(f"{PROG}: imported {len(objs)} objects from {args.stage}", file=sys.stderr)
        if args.save:
            bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args.save))
            print(f"{PROG}: saved {args.save}", file=sys.stderr)
    except (FramesError, OSError) as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    except RuntimeError as e:  # an operator's error (bpy.ops raises it): Blender's words
        lines = [line.strip() for line in str(e).splitlines() if line.strip()]
        print(f"{PROG}: Blender: {lines[-1] if lines else e}", file=sys.stderr)
        return 3
    return 0
