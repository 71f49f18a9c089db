# SPDX-License-Identifier: Apache-2.0
"""The plot of ``clay volume``'s CSV (see clay.plot): reading the CSV, the figure, and
writing it atomically."""

from __future__ import annotations

import csv
import math
import os
import secrets
import string
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from .._durable import publish
from ..errors import InputError, IoError, UsageError

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from numpy.typing import ArrayLike

#: Who says the errors of this module: what the user ran.
PROGRAM = "clay plot"

#: The formats written, by extension (matplotlib's backends: Agg, SVG, PDF).
PLOT_EXTENSIONS = {".png": "png", ".svg": "svg", ".pdf": "pdf"}

#: The measures a CSV may hold: (column, legend label, line style).
MEASURES = (("tet_volume", "tet mesh (TetGen)", "-"), ("voxel_volume", "voxels", "--"))

#: Tableau's first colours (matplotlib's default cycle), one per object in CSV order.
COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
           "#7f7f7f", "#bcbd22", "#17becf")

#: The default size: 800 x 450 pixels for PNG (8 x 4.5 inches at 100 dpi).
DEFAULT_SIZE = (800, 450)
DPI = 100


@dataclass
class ObjectVolumes:
    """One object's rows of the CSV, in file order: ``volumes[column][i]`` is the volume
    (world units³) at ``frames[i]``, for each measure column the CSV has."""

    name: str
    frames: list[int] = field(default_factory=list)
    volumes: dict[str, list[float]] = field(default_factory=dict)


@dataclass
class VolumeTable:
    """A ``clay volume`` CSV: its objects in order of first appearance, and the measure
    columns it has (``tet_volume``, ``voxel_volume``), in MEASURES' order."""

    path: str
    objects: list[ObjectVolumes]
    measures: list[str]


def read_volume_csv(path: str) -> VolumeTable:
    """Reads a ``clay volume`` CSV: it needs the columns ``frame`` and ``object`` and at
    least one of ``tet_volume`` and ``voxel_volume`` (others are ignored). Raises IoError
    when it cannot be read, InputError (``path:line: message``) for a malformed row."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise IoError(f"cannot read {path}: {e.strerror or e}", program=PROGRAM) from None
    except (UnicodeDecodeError, csv.Error) as e:
        raise InputError(f"{path}: not a CSV file: {e}", program=PROGRAM) from None
    if not rows:
        raise InputError(f"{path}: empty, expected clay volume's CSV header", program=PROGRAM)
    header = [h.strip() for h in rows[0]]
    measures = [m for m, _, _ in MEASURES if m in header]
    missing = [c for c in ("frame", "object") if c not in header]
    if missing or not measures:
        need = ", ".join(missing + ([] if measures else ["tet_volume or voxel_volume"]))
        raise InputError(f"{path}:1: no column {need} (clay volume's CSV has frame,object,"
                         "voxels,voxel_volume,tet_volume,...)", program=PROGRAM)
    column = {name: i for i, name in enumerate(header)}
    objects: dict[str, ObjectVolumes] = {}
    for line, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != len(header):
            raise InputError(f"{path}:{line}: {len(row)} fields, the header has "
                             f"{len(header)}", program=PROGRAM)
        try:
            frame = int(row[column["frame"]])
        except ValueError:
            raise InputError(f"{path}:{line}: frame '{row[column['frame']]}': expected an "
                             "integer", program=PROGRAM) from None
        name = row[column["object"]]
        o = objects.setdefault(name, ObjectVolumes(name, [], {m: [] for m in measures}))
        if o.frames and frame <= o.frames[-1]:
            raise InputError(f"{path}:{line}: frame {frame} of {name} after frame "
                             f"{o.frames[-1]}: expected increasing frames", program=PROGRAM)
        o.frames.append(frame)
        for m in measures:
            text = row[column[m]]
            try:
                value = float(text)
            except ValueError:
                value = math.nan
            if not math.isfinite(value) or value < 0:
                raise InputError(f"{path}:{line}: {m} '{text}': expected a volume >= 0",
                                 program=PROGRAM)
            o.volumes[m].append(value)
    if not objects:
        raise InputError(f"{path}: no rows, nothing to plot", program=PROGRAM)
    return VolumeTable(path, list(objects.values()), measures)


def _first(o: ObjectVolumes, measure: str) -> float:
    return o.volumes[measure][0]


def _relative(values: Sequence[float], first: float) -> list[float]:
    return [100.0 * (v / first - 1.0) if first > 0 else math.nan for v in values]


def _band(ax: Axes, frames: Sequence[int], lo: float, hi: float, colour: str,
          gid: str) -> None:
    x0, x1 = float(frames[0]), float(frames[-1])
    if x0 == x1:
        x0, x1 = x0 - 0.5, x1 + 0.5
    ax.fill_between([x0, x1], [lo, lo], [hi, hi], color=colour, alpha=0.15, linewidth=0,
                    gid=gid)


def volume_figure(table: VolumeTable, *, title: str | None = None,
                  tolerance: float | None = None, relative: bool = False,
                  size: tuple[int, int] = DEFAULT_SIZE) -> Figure:
    """The plot of `table` as a matplotlib Figure (no pyplot): x "frame"; y "volume (world
    units³)", or with `relative` the change from each object's first frame in %. Every
    object has its colour and an entry of the first legend (its name); each measure of the
    table has its line style (tet mesh solid, voxels dashed) and an entry of the second
    legend when there are two. `tolerance` (a fraction, as `preserve volume`'s): the band
    first-frame volume × (1 ± tolerance) of each object's main measure (the tet mesh's if
    the table has it) as a translucent patch labelled in the second legend. `title`: the
    default is "Volume per frame: " and the CSV's name. `size`: pixels at 100 dpi."""
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    from matplotlib.ticker import MaxNLocator

    if tolerance is not None and not 0 < tolerance < 1:
        raise UsageError(f"--tolerance {tolerance:g}: expected a fraction in (0, 1), e.g. "
                         "0.01 for 1%", program=PROGRAM)
    fig = Figure(figsize=(size[0] / DPI, size[1] / DPI), dpi=DPI, layout="constrained")
    ax = fig.add_subplot()
    main = table.measures[0]
    # A frame alone has no line to show: its marker says the measure.
    styles = {m: (label, style, "o" if m == "tet_volume" else "x")
              for m, label, style in MEASURES}
    object_handles: list[Line2D] = []
    for i, o in enumerate(table.objects):
        colour = COLOURS[i % len(COLOURS)]
        for m in table.measures:
            values = o.volumes[m]
            y = _relative(values, _first(o, m)) if relative else values
            marker = styles[m][2] if len(o.frames) == 1 else None
            (line,) = ax.plot(o.frames, y, styles[m][1], color=colour, linewidth=1.8,
                              marker=marker, label=o.name, gid=f"{o.name}:{m}")
            if m == main:
                object_handles.append(line)
        if tolerance is not None and not relative:
            first = _first(o, main)
            _band(ax, o.frames, first * (1 - tolerance), first * (1 + tolerance), colour,
                  f"{o.name}:tolerance")
    if tolerance is not None and relative:  # one band for all: around 0%
        frames = sorted({f for o in table.objects for f in o.frames})
        _band(ax, frames, -100.0 * tolerance, 100.0 * tolerance, "0.3", "tolerance")
    ax.set_xlabel("frame")
    ax.set_ylabel("change from the first frame (%)" if relative
                  else "volume (world units³)")
    if not relative and len(table.objects) == 1:
        # One object: its change in % on the right, against the same data.
        first = _first(table.objects[0], main)
        if first > 0:
            def change(v: ArrayLike) -> ArrayLike:
                return 100.0 * (np.asarray(v, dtype=float) / first - 1.0)

            def volume(p: ArrayLike) -> ArrayLike:
                return first * (1.0 + np.asarray(p, dtype=float) / 100.0)

            right = ax.secondary_yaxis("right", functions=(change, volume))
            what = "tet" if main == "tet_volume" else "voxel"
            right.set_ylabel(f"change from frame {table.objects[0].frames[0]}'s {what} "
                             "volume (%)")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True, min_n_ticks=1))
    ax.grid(True, color="0.9")
    ax.set_axisbelow(True)
    if title is None:
        title = f"Volume per frame: {os.path.basename(table.path)}"
    ax.set_title(title)
    # Beside the axes, so that they never hide a curve.
    fig.legend(handles=object_handles, title="object", loc="outside right upper",
               fontsize="small", title_fontsize="small")
    key: list[Line2D | Patch] = []
    if len(table.measures) > 1:
        alone = any(len(o.frames) == 1 for o in table.objects)
        key += [Line2D([], [], color="0.3", linestyle=styles[m][1], label=styles[m][0],
                       marker=styles[m][2] if alone else None)
                for m in table.measures]
    if tolerance is not None:
        key.append(Patch(color="0.3", alpha=0.15, label=f"±{100 * tolerance:g}% of the "
                         "first frame's\nvolume (preserve volume)"))
    if key:
        fig.legend(handles=key, loc="outside right lower", fontsize="small")
    return fig


def write_volume_plot(csv_path: str, output: str, *, title: str | None = None,
                      tolerance: float | None = None, relative: bool = False,
                      size: tuple[int, int] = DEFAULT_SIZE) -> VolumeTable:
    """Reads `csv_path` (read_volume_csv) and writes its volume_figure to `output`, whose
    extension picks the format (.png, .svg, .pdf), whole or not at all: a temporary beside
    it, flushed to disk, renamed over it. Returns the table. Raises UsageError for another
    extension, IoError when `output` cannot be written (no temporary is left)."""
    fmt = _format_of(output)
    table = read_volume_csv(csv_path)
    fig = volume_figure(table, title=title, tolerance=tolerance, relative=relative, size=size)
    _save_atomically(fig, output, fmt)
    return table


def _format_of(output: str) -> str:
    ext = os.path.splitext(output)[1].lower()
    if ext not in PLOT_EXTENSIONS:
        raise UsageError(f"-o '{output}': expected a .png, .svg or .pdf file", program=PROGRAM)
    return PLOT_EXTENSIONS[ext]


_METADATA: dict[str, dict[str, str | None]] = {
    "png": {"Software": "clay plot (matplotlib)"},
    "svg": {"Creator": "clay plot (matplotlib)", "Date": None},
    "pdf": {"Creator": "clay plot (matplotlib)", "CreationDate": None},
}

_ALNUM = string.ascii_letters + string.digits


def _temporary(directory: str, base: str) -> tuple[int, str]:
    """Creates clay's temporary for `base` in `directory`, named as clay's own writer names
    them (``.NAME.clay-PID-XXXXXX``, so clay farm knows it), mode 0600."""
    from .. import _core

    stem = os.fsdecode(_core.temporary_stem(os.fsencode(base)))
    for _ in range(100):
        suffix = "".join(secrets.choice(_ALNUM) for _ in range(6))
        temp = os.path.join(directory, f".{stem}.clay-{os.getpid()}-{suffix}")
        try:
            return os.open(temp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o600), temp
        except FileExistsError:
            continue
    raise FileExistsError(f"no free temporary name for {base} in {directory}")


def _save_atomically(fig: Figure, output: str, fmt: str) -> None:
    from matplotlib import rc_context

    directory, base = os.path.split(os.path.abspath(output))
    temp = None
    try:
        os.makedirs(directory, exist_ok=True)
        fd, temp = _temporary(directory, base)
        with os.fdopen(fd, "wb") as f:
            # No date or random ids: the same CSV gives the same file.
            with rc_context({"svg.hashsalt": "clay", "pdf.compression": 6}):
                fig.savefig(f, format=fmt, dpi=DPI, metadata=_METADATA[fmt])
            f.flush()
            os.fsync(f.fileno())
        publish(temp, output)
        temp = None
    except OSError as e:
        raise IoError(f"cannot write {output}: {e.strerror or e}", program=PROGRAM) from None
    finally:
        if temp is not None:
            try:
                os.unlink(temp)
            except OSError:
                pass

