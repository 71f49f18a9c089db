# SPDX-License-Identifier: Apache-2.0
"""``clay-plot``, run by ``clay plot`` (an external subcommand, git-style) and by
``clay volume --plot``: the plot of a ``clay volume`` CSV (see clay.plot)."""

from __future__ import annotations

import argparse
import os
import sys

from .._console import run_guarded
from ..errors import UsageError

DESCRIPTION = (
    "Plot the CSV of `clay volume` with matplotlib: each object's volume per frame (world "
    "units³, or with --relative its change from the first frame in %), one colour per "
    "object with a legend of their names, the tet mesh's volumes solid and the voxels' "
    "dashed; with --tolerance, the ±tolerance band `preserve volume` keeps around each "
    "object's first-frame volume. Written whole or not at all as PNG, SVG or PDF.")

PROGRAM = "clay plot"


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=PROGRAM, description=DESCRIPTION)
    p.add_argument("csv", metavar="CSV", nargs="?", help="The CSV clay volume wrote")
    p.add_argument("-o", "--output", metavar="PLOT",
                   help="The plot to write: .png, .svg or .pdf (by the extension)")
    p.add_argument("--title", help="The title (default: 'Volume per frame: ' and CSV's name)")
    p.add_argument("--tolerance", type=float, metavar="FRACTION",
                   help="Draw the band first-frame volume × (1 ± FRACTION), e.g. 0.01: "
                        "preserve volume's tolerance")
    p.add_argument("--relative", action="store_true",
                   help="The change from the first frame in %% rather than the volume")
    p.add_argument("--size", default="800x450", metavar="WxH",
                   help="Pixels of the PNG (at 100 dpi; SVG and PDF: the same in inches "
                        "/ 100) (default 800x450)")
    p.add_argument("--check", action="store_true",
                   help="Only check that matplotlib can be imported (clay volume does, "
                        "before its work)")
    p.add_argument("-q", "--quiet", action="store_true", help="No summary line")
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    return run_guarded(PROGRAM, lambda: _run(args))


def _size(text: str) -> tuple[int, int]:
    w, x, h = text.partition("x")
    try:
        size = (int(w), int(h)) if x else (0, 0)
    except ValueError:
        size = (0, 0)
    if not (100 <= size[0] <= 10000 and 100 <= size[1] <= 10000):
        raise UsageError(f"--size '{text}': expected WxH in pixels, 100 to 10000 each",
                         program=PROGRAM)
    return size


def _require_matplotlib() -> None:
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise UsageError(
            f"matplotlib is not installed in {sys.executable}'s environment, and the plot "
            "needs it: pip install matplotlib (or pip install 'clay[plot]')",
            program=PROGRAM) from None


def _run(args: argparse.Namespace) -> int:
    _require_matplotlib()
    if args.check:
        return 0
    if args.csv is None or args.output is None:
        raise UsageError("expected CSV and -o PLOT (clay plot --help)", program=PROGRAM)
    from .volume import write_volume_plot

    table = write_volume_plot(args.csv, args.output, title=args.title,
                              tolerance=args.tolerance, relative=args.relative,
                              size=_size(args.size))
    if not args.quiet:
        names = ", ".join(o.name for o in table.objects)
        band = f", ±{100 * args.tolerance:g}% band" if args.tolerance is not None else ""
        print(f"clay plot: {os.path.basename(args.output)}: {names} over "
              f"{len({f for o in table.objects for f in o.frames})} frames"
              f" ({' and '.join(m.split('_')[0] for m in table.measures)}{band})",
              file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
