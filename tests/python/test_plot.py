# SPDX-License-Identifier: Apache-2.0
"""clay.plot, the plot of `clay volume`'s CSV (what `clay volume --plot` and `clay plot`
draw through clay-plot): the Figure inspected through matplotlib's own API (axis labels,
legend texts, one line per object and measure holding the CSV's values, the tolerance band
only when asked), the files it writes (PNG of the size asked, SVG, PDF; whole or not at
all), and its errors with the command line's exit statuses."""

import csv
import os
import subprocess
import sys

import matplotlib.figure
import pytest
from matplotlib.collections import PolyCollection

import clay
from clay.errors import InputError, IoError, UsageError
from clay.plot import read_volume_csv, volume_figure, write_volume_plot
from clay.plot.cli import main as plot_main
from clay_support import SRC, example, png_size

FREE = os.path.join(SRC, "docs", "benchmarks", "volume-samba-free.csv")
HEADER = "frame,object,voxels,voxel_volume,tet_volume,tets,voxel_change,tet_change\n"


def two_objects(tmp_path):
    """A CSV of two objects over frames 3-5, as clay volume writes it."""
    rows = [(3, "Dancer", 10.0, 10.2), (3, "Ball", 2.0, 2.05), (4, "Dancer", 10.5, 10.6),
            (4, "Ball", 1.9, 1.92), (5, "Dancer", 9.8, 9.9), (5, "Ball", 2.1, 2.11)]
    path = tmp_path / "two.csv"
    path.write_text(HEADER + "".join(f"{f},{o},100,{v},{t},500,0,0\n" for f, o, v, t in rows))
    return str(path)


def csv_column(path, name, column):
    with open(path) as f:
        return [float(r[column]) for r in csv.DictReader(f) if r["object"] == name]


def bands(ax):
    return [c for c in ax.collections if isinstance(c, PolyCollection)
            and (c.get_gid() or "").endswith("tolerance")]


def legend_texts(fig):
    return [[t.get_text() for t in legend.get_texts()] for legend in fig.legends]


def test_axes_legends_and_lines_hold_the_csv(tmp_path):
    path = two_objects(tmp_path)
    fig = volume_figure(read_volume_csv(path), title="Volume per frame: dancer.model")
    assert isinstance(fig, matplotlib.figure.Figure)
    (ax, *_) = fig.axes
    assert ax.get_xlabel() == "frame"
    assert ax.get_ylabel() == "volume (world units³)"
    assert ax.get_title() == "Volume per frame: dancer.model"
    # First legend: the objects, in CSV order; second: the two measures' line styles.
    objects, key = legend_texts(fig)
    assert objects == ["Dancer", "Ball"]
    assert key == ["tet mesh (TetGen)", "voxels"]
    lines = {line.get_gid(): line for line in ax.get_lines()}
    assert sorted(lines) == ["Ball:tet_volume", "Ball:voxel_volume", "Dancer:tet_volume",
                             "Dancer:voxel_volume"]
    for gid, line in lines.items():
        name, column = gid.split(":")
        assert list(line.get_xdata()) == [3, 4, 5]
        assert list(line.get_ydata()) == csv_column(path, name, column)
    # One colour per object, shared by its two measures; solid tets, dashed voxels.
    assert lines["Dancer:tet_volume"].get_color() == lines["Dancer:voxel_volume"].get_color()
    assert lines["Dancer:tet_volume"].get_color() != lines["Ball:tet_volume"].get_color()
    assert lines["Ball:tet_volume"].get_linestyle() == "-"
    assert lines["Ball:voxel_volume"].get_linestyle() == "--"
    assert bands(ax) == []


def test_the_tolerance_band_is_drawn_only_when_asked(tmp_path):
    table = read_volume_csv(two_objects(tmp_path))
    assert bands(volume_figure(table).axes[0]) == []
    fig = volume_figure(table, tolerance=0.01)
    ax = fig.axes[0]
    drawn = {b.get_gid(): b for b in bands(ax)}
    assert sorted(drawn) == ["Ball:tolerance", "Dancer:tolerance"]
    # Around each object's first-frame tet volume, over its frames.
    ys = drawn["Dancer:tolerance"].get_paths()[0].vertices
    assert min(ys[:, 1]) == pytest.approx(10.2 * 0.99)
    assert max(ys[:, 1]) == pytest.approx(10.2 * 1.01)
    assert (min(ys[:, 0]), max(ys[:, 0])) == (3, 5)
    assert legend_texts(fig)[1][-1].startswith("±1% of the first frame's")


def test_relative_is_the_change_in_percent_with_one_band(tmp_path):
    path = two_objects(tmp_path)
    fig = volume_figure(read_volume_csv(path), relative=True, tolerance=0.02)
    ax = fig.axes[0]
    assert ax.get_ylabel() == "change from the first frame (%)"
    tets = csv_column(path, "Ball", "tet_volume")
    line = next(x for x in ax.get_lines() if x.get_gid() == "Ball:tet_volume")
    assert list(line.get_ydata()) == pytest.approx([100 * (t / tets[0] - 1) for t in tets])
    (band,) = bands(ax)
    ys = band.get_paths()[0].vertices[:, 1]
    assert (min(ys), max(ys)) == pytest.approx((-2.0, 2.0))


def test_one_object_has_its_change_on_the_right_and_a_csv_with_one_measure(tmp_path):
    path = tmp_path / "tets.csv"
    path.write_text("frame,object,tet_volume\n0,Stickleg,4\n1,Stickleg,5\n")
    fig = volume_figure(read_volume_csv(str(path)))
    ax = fig.axes[0]
    assert [x.get_gid() for x in ax.get_lines()] == ["Stickleg:tet_volume"]
    assert legend_texts(fig) == [["Stickleg"]]  # no key for a single measure
    (right,) = ax.child_axes
    assert right.get_ylabel() == "change from frame 0's tet volume (%)"


def test_files_png_of_the_size_asked_svg_and_pdf(tmp_path):
    for name, magic in (("v.png", b"\x89PNG"), ("v.svg", b"<?xml"), ("v.pdf", b"%PDF")):
        out = tmp_path / name
        write_volume_plot(FREE, str(out), tolerance=0.01)
        assert out.read_bytes()[:len(magic)] == magic, name
    assert png_size(tmp_path / "v.png") == (800, 450)
    write_volume_plot(FREE, str(tmp_path / "big.png"), size=(1200, 600))
    assert png_size(tmp_path / "big.png") == (1200, 600)
    # The same CSV gives the same SVG (no date, fixed ids).
    first = (tmp_path / "v.svg").read_bytes()
    write_volume_plot(FREE, str(tmp_path / "v.svg"), tolerance=0.01)
    assert (tmp_path / "v.svg").read_bytes() == first
    assert sorted(p.name for p in tmp_path.iterdir()) == ["big.png", "v.pdf", "v.png", "v.svg"]


def test_a_failed_write_leaves_the_old_plot_and_no_temporary(tmp_path, monkeypatch):
    out = tmp_path / "v.png"
    out.write_bytes(b"old")

    def broken(self, f, **kwargs):
        f.write(b"half a plot")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", broken)
    with pytest.raises(IoError) as e:
        write_volume_plot(FREE, str(out))
    assert str(e.value) == f"clay plot: cannot write {out}: No space left on device"
    assert e.value.exit_code == 3
    assert out.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["v.png"]


def test_errors_say_where_with_the_command_lines_statuses(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text(HEADER + "0,Stickleg,1,1.5,1.5,9,0,0\nx,Stickleg,1,1.5,1.5,9,0,0\n")
    with pytest.raises(InputError, match=r"bad.csv:3: frame 'x': expected an integer"):
        read_volume_csv(str(bad))
    bad.write_text("frame,volume\n0,1\n")
    with pytest.raises(InputError, match=r"bad.csv:1: no column object, tet_volume or "):
        read_volume_csv(str(bad))
    with pytest.raises(IoError, match="cannot read .*none.csv: No such file"):
        read_volume_csv(str(tmp_path / "none.csv"))
    with pytest.raises(UsageError, match=r"-o '.*v.jpg': expected a .png, .svg or .pdf"):
        write_volume_plot(FREE, str(tmp_path / "v.jpg"))
    with pytest.raises(UsageError, match="--tolerance 1: expected a fraction"):
        volume_figure(read_volume_csv(FREE), tolerance=1.0)
    assert os.listdir(tmp_path) == ["bad.csv"]


def test_the_console_script_exits_with_the_statuses(tmp_path, capsys):
    assert plot_main([FREE, "-o", str(tmp_path / "v.png"), "--tolerance", "0.01"]) == 0
    assert "clay plot: v.png: Stickleg over 20 frames (tet and voxel, ±1% band)" in \
        capsys.readouterr().err
    assert plot_main([str(tmp_path / "none.csv"), "-o", str(tmp_path / "w.png")]) == 3
    assert plot_main([FREE, "-o", str(tmp_path / "v.png" / "w.png")]) == 3
    assert plot_main([FREE, "-o", str(tmp_path / "w.png"), "--size", "10x10"]) == 2
    assert plot_main(["--check"]) == 0
    assert sorted(os.listdir(tmp_path)) == ["v.png"]


def test_without_matplotlib_the_message_names_the_fix(tmp_path):
    # A matplotlib that cannot be imported, first on the path of clay-plot's interpreter.
    fake = tmp_path / "fake" / "matplotlib"
    fake.mkdir(parents=True)
    (fake / "__init__.py").write_text("raise ImportError('No module named matplotlib')\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [str(fake.parent), *filter(None, [os.environ.get("PYTHONPATH")])]))
    r = subprocess.run([sys.executable, "-m", "clay.plot.cli", FREE, "-o",
                        str(tmp_path / "v.png")], capture_output=True, text=True, env=env)
    assert r.returncode == 2, r.stderr
    assert "clay plot: matplotlib is not installed" in r.stderr
    assert "pip install matplotlib" in r.stderr
    assert not (tmp_path / "v.png").exists()


def test_clay_volume_in_process_runs_the_environments_clay_plot(tmp_path):
    # clay.volume runs the command's own code; its --plot finds clay-plot beside this
    # interpreter (the package's console script), and the band comes from --tolerance.
    out, png = tmp_path / "v.csv", tmp_path / "v.png"
    clay.volume(example("collision-two.model"), voxel=0.2, output=str(out), plot=str(png),
                tolerance=0.02, quiet=True, progress=None)
    assert png_size(png) == (800, 450)
    table = read_volume_csv(str(out))
    assert [o.name for o in table.objects] == ["Left", "Right"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["v.csv", "v.png"]
