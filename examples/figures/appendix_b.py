# SPDX-License-Identifier: Apache-2.0
"""The plots of thesis Appendix B (Figs 4, 6 and 7) from the Markdown tables that
bench/appendix_b_bench.cpp prints: the recorded full run of docs/benchmarks/appendix-b.md
(25 minutes: too long for make-all.sh) or any other run of it (`--quick` included).

  appendix_b.py static RUN.md OUT_PREFIX          Fig 4: time against radius, one panel per
                                                  primitive count (OUT_PREFIX-32.png, ...)
  appendix_b.py animation RUN.md COUNT OUT_PREFIX Figs 6-7: time per frame against the
                                                  number moved, one panel per radius
                                                  (OUT_PREFIX-20.png, ...)

Each panel is SIZE=WxH. Blob mode (the thesis's plain blob sum) is drawn solid, abc mode
(the full ABC field) dashed, and the thesis's own table (copied into appendix-b.md) in
grey, all on one log axis of time relative to the same source's naive time at the first
column (the thesis's times are 1995 units: only ratios compare). Prints the panels
written, one a line, in order.
"""
import re
import sys

from matplotlib.lines import Line2D
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
from plotting import figure, save

# The thesis's own Tables 1-8, as appendix-b.md copies them ahead of Clay's run.
THESIS = re.compile(r"^\| Table (\d+), (\d+) primitives(?:, radius (\d+))?: method")
HEADING = re.compile(r"^#### Table (\d+) \((\w+)\): (static image|animation), (\d+) primitives"
                     r"(?:, radius (\d+))?")
# The bench's row names for the methods, and how the plots name them (the thesis's names
# in brackets: its update method is our full sparse resample in the static experiment and
# our incremental update in the animation).
METHODS = {"naive dense": ("naive dense (naive)", "tab:red"),
           "full sparse (= update, from scratch)": ("full sparse (update)", "tab:blue"),
           "full sparse": ("full sparse", "tab:blue"),
           "incremental": ("incremental (update)", "tab:green")}


def number(cell):
    return float(cell.replace("k", "e3").replace("M", "e6"))


def read_thesis(path):
    """{(kind, count, radius): {"x": [...], "naive": [...], "update": [...]}} of the
    thesis's tables in appendix-b.md (none in a bench run's own output)."""
    tables, key = {}, None
    with open(path) as f:
        text = f.read().split("## Clay's run", 1)[0]
    for line in text.splitlines():
        m = THESIS.match(line)
        if m:
            table, count, radius = m.groups()
            key = ("static" if int(table) <= 2 else "animation", int(count),
                   int(radius) if radius else None)
            tables[key] = {"x": [number(c) for c in line.strip().strip("|").split("|")[1:]]}
        elif key and line.startswith("| naive |") or key and line.startswith("| update |"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            tables[key][cells[0]] = [number(c) for c in cells[1:]]
        elif not line.startswith("|"):
            key = None
    return tables


def read_run(path):
    """{(kind, mode, count, radius): {"x": [...], method: [...]}} of every table in the run
    (radius None for the static tables, whose columns are radii)."""
    tables, key = {}, None
    with open(path) as f:
        text = f.read()
    # The recorded run follows the thesis's own tables in appendix-b.md: read only it.
    text = text.split("## Clay's run", 1)[-1]
    for line in text.splitlines():
        m = HEADING.match(line)
        if m:
            _, mode, kind, count, radius = m.groups()
            key = ("static" if kind == "static image" else "animation", mode, int(count),
                   int(radius) if radius else None)
            tables[key] = {}
            continue
        if key is None or not line.startswith("|"):
            if line.startswith("#"):
                key = None
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[0].startswith("method"):
            tables[key]["x"] = [number(c) for c in cells[1:]]
        elif cells[0] in METHODS:
            tables[key][cells[0]] = [number(c) for c in cells[1:]]
    return tables


def relative(series, thesis):
    """SERIES and THESIS on one scale: each time divided by the same source's naive time
    at the first column (Clay's naive dense of that mode; the thesis's naive), since the
    thesis's times are in the units of 1995 hardware and only ratios compare (appendix-b.md).
    """
    first = {mode: y[0] for mode, method, _, y in series if method == "naive dense"}
    scaled = [(mode, method, x, [v / first[mode] for v in y]) for mode, method, x, y in series]
    if thesis:
        thesis = dict(thesis, **{m: [v / thesis["naive"][0] for v in thesis[m]]
                                 for m in ("naive", "update")})
    return scaled, thesis


def panel(series, thesis, title, xlabel, reference, out):
    """One plot of SERIES [(mode, method, x, y)] and the thesis's table THESIS (or None)
    on one log axis, as times relative to each source's first naive time (REFERENCE, a
    format of the first column's x, names it): Clay's blob solid, abc dashed, the thesis's
    grey with markers."""
    series, thesis = relative(series, thesis)
    fig, ax = figure()
    thesis_handles = []
    if thesis:
        for method, marker in (("naive", "x"), ("update", "+")):
            ax.plot(thesis["x"], thesis[method], color="0.55", lw=1.2, marker=marker,
                    markersize=7, zorder=1)
            thesis_handles.append(Line2D([], [], color="0.55", marker=marker, markersize=7,
                                         label=f"thesis {method}"))
    for mode, method, x, y in series:
        label, colour = METHODS[method]
        ax.plot(x, y, color=colour, ls="-" if mode == "blob" else "--", marker="o",
                markersize=3)
    ax.set_yscale("log")
    ax.set_xticks(series[0][2])  # the tables' columns
    # 1, 2 and 5 times the decades, labelled: the ranges are often under a decade.
    ax.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(NullFormatter())
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi * (hi / lo) ** 0.7)  # the top 40 % for the legend, above the curves
    ax.set_xlabel(xlabel)
    ax.set_ylabel("time / its naive time at " + reference.format(series[0][2][0]))
    ax.set_title(title)
    ax.grid(True, which="both", color="0.92")
    # One entry per method (colour) and per mode (line style), not per curve.
    shown = dict.fromkeys(method for _, method, _, _ in series)
    handles = [Line2D([], [], color=METHODS[m][1], marker="o", markersize=3, label=METHODS[m][0])
               for m in shown]
    handles += [Line2D([], [], color="0.3", ls=ls, label=f"Clay, {mode}")
                for mode, ls in (("blob", "-"), ("abc", "--"))
                if any(s[0] == mode for s in series)]
    ax.legend(handles=handles + thesis_handles, fontsize="small", loc="upper left",
              framealpha=0.8, ncols=2)
    fig.tight_layout()
    save(fig, out)
    print(out)


def series_of(tables, kind, count, radius):
    series = []
    for mode in ("blob", "abc"):
        table = tables.get((kind, mode, count, radius))
        if not table:
            continue
        for method in METHODS:
            if method in table:
                series.append((mode, method, table["x"], table[method]))
    return series


def main(argv):
    if len(argv) == 3 and argv[0] == "static":
        tables, thesis = read_run(argv[1]), read_thesis(argv[1])
        counts = sorted({k[2] for k in tables if k[0] == "static"})
        if not counts:
            sys.exit(f"appendix_b.py: no static tables in {argv[1]}")
        for count in counts:
            panel(series_of(tables, "static", count, None), thesis.get(("static", count, None)),
                  f"Static image, {count} primitives", "radius of the primitives",
                  "radius {:g}", f"{argv[2]}-{count}.png")
    elif len(argv) == 4 and argv[0] == "animation":
        tables, thesis, count = read_run(argv[1]), read_thesis(argv[1]), int(argv[2])
        radii = sorted({k[3] for k in tables if k[0] == "animation" and k[2] == count})
        if not radii:
            sys.exit(f"appendix_b.py: no animation tables of {count} primitives in {argv[1]}")
        for radius in radii:
            panel(series_of(tables, "animation", count, radius),
                  thesis.get(("animation", count, radius)),
                  f"Animation, {count} primitives, radius {radius}",
                  "primitives moved a frame", "{:g} moved", f"{argv[3]}-{radius}.png")
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
