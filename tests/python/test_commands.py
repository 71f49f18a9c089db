# SPDX-License-Identifier: Apache-2.0
"""clay.bake, clay.mesh, ... run the CLI's own commands in-process with its options as
keyword arguments: the same outputs and messages as the clay binary, progress through a
callback or logging, Ctrl-C stopping the work without partial files."""

import inspect
import json
import logging
import os
import signal
import threading

import pytest

import clay
from clay_support import cli, cli_json, example

MODEL = example("dancer.model")
ANIM = example("dancer-jump.anim")  # frames 0-7
HAIR = example("dancer-jump-hair.anim")  # frames 0-30


def frame_summary(path):
    info = cli_json("info", path, "--json")
    info.pop("file")
    return info


def test_info_and_help_are_the_clis_stdout():
    assert clay.info(MODEL) == cli("info", MODEL).stdout
    assert json.loads(clay.info(MODEL, json=True)) == cli_json("info", MODEL, "--json")
    assert clay.run("bake", "--help") == cli("bake", "--help").stdout
    assert clay.run("--version") == cli("--version").stdout


def test_bake_writes_what_the_cli_writes(tmp_path):
    lines = []
    out = clay.bake(MODEL, anim=ANIM, frames=(0, 3), voxel=0.5, output=tmp_path / "py.####.vdb",
                    grids=["density", "surface", "Cd"], progress=lines.append)
    assert out == ""
    cli("bake", MODEL, "--anim", ANIM, "--frames", "0-3", "--voxel", "0.5",
        "-o", tmp_path / "cli.####.vdb", "--grids", "density,surface,Cd")
    for f in range(4):
        assert frame_summary(tmp_path / f"py.{f:04d}.vdb") == \
            frame_summary(tmp_path / f"cli.{f:04d}.vdb")
    steps = [line for line in lines if line.step]
    assert [line.text.split(":")[0] for line in steps] == [f"frame {f}" for f in range(4)]
    assert [(line.done, line.total) for line in steps] == [(f + 1, 4) for f in range(4)]
    assert lines[-1].text.startswith("baked 4 frames") and not lines[-1].step
    stderr = cli("bake", MODEL, "--anim", ANIM, "--frames", "0-3", "--voxel", "0.5",
                 "-o", tmp_path / "cli.####.vdb").stderr.splitlines()
    def shape(text):  # the line without its figures (times, sizes)
        return " ".join(text.split(":")[0].split()[:2])

    assert [shape(s) for s in stderr] == [shape(line.text) for line in lines]


def test_progress_goes_to_logging_by_default(tmp_path, caplog):
    with caplog.at_level(logging.INFO, logger="clay"):
        clay.bake(MODEL, voxel=0.5, output=tmp_path / "d.vdb")
    texts = [r.getMessage() for r in caplog.records if r.name == "clay"]
    assert texts and texts[-1].startswith("baked 1 frame")


def test_progress_none_writes_stderr_as_the_cli_does(tmp_path, capfd):
    clay.bake(MODEL, voxel=0.5, output=tmp_path / "d.vdb", progress=None)
    assert "baked 1 frame" in capfd.readouterr().err


def test_mesh_and_render_from_python(tmp_path):
    clay.mesh(MODEL, voxel=0.5, output=tmp_path / "d.ply")
    with open(tmp_path / "d.ply", "rb") as f:
        header = f.read(400).decode("latin-1")
    assert "element vertex" in header and "element face" in header
    # The image plugin is found beside the package (CLAY_PLUGIN_DIR).
    clay.render(MODEL, voxel=0.5, output=tmp_path / "d.png", width=64, height=48)
    with open(tmp_path / "d.png", "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"


def no_partial_files(directory):
    return [n for n in os.listdir(directory) if n.startswith(".") or ".tmp" in n]


def test_an_exception_in_the_callback_stops_the_bake_cleanly(tmp_path):
    def stop(line):
        if line.step and line.done == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        clay.bake(MODEL, anim=ANIM, frames=(0, 7), voxel=0.5, output=tmp_path / "d.####.vdb",
                  progress=stop)
    assert sorted(os.listdir(tmp_path)) == ["d.0000.vdb", "d.0001.vdb"]
    for f in (0, 1):
        frame_summary(tmp_path / f"d.{f:04d}.vdb")  # whole, readable


def test_ctrl_c_stops_the_bake_with_keyboard_interrupt(tmp_path):
    started = threading.Event()

    def line(progress_line):
        if progress_line.step:
            started.set()

    sender = threading.Thread(target=lambda: started.wait(60) and os.kill(os.getpid(),
                                                                          signal.SIGINT))
    sender.start()
    with pytest.raises(KeyboardInterrupt):
        clay.bake(MODEL, anim=HAIR, frames=(0, 30), voxel=0.25, output=tmp_path / "d.####.vdb",
                  progress=line)
    sender.join()
    written = sorted(os.listdir(tmp_path))
    assert 1 <= len(written) < 31 and not no_partial_files(tmp_path)


def test_functions_have_the_clis_options_as_signature_and_docs():
    sig = inspect.signature(clay.bake)
    assert list(sig.parameters)[0] == "model"
    assert sig.parameters["model"].kind is inspect.Parameter.POSITIONAL_ONLY
    for name in ("voxel", "output", "max_voxels", "skip_existing", "usd", "progress"):
        assert sig.parameters[name].kind is inspect.Parameter.KEYWORD_ONLY, name
    assert "--max-voxels" in clay.bake.__doc__ and "--skip-existing" in clay.bake.__doc__
    for name in ("info", "field", "bake", "animate", "mesh", "render", "slice", "view", "tet",
                 "volume"):
        assert callable(getattr(clay, name)), name


def test_unknown_subcommands_say_so():
    with pytest.raises(clay.UsageError, match="'bkae' is not a clay command; did you mean 'bake'"):
        clay.run("bkae")


def test_runs_in_threads_keep_their_own_output():
    """Each run's stdout is captured for its own thread (cli/output_capture.h)."""
    from concurrent.futures import ThreadPoolExecutor

    models = [MODEL, example("tripod.model"), example("stickleg.model")] * 4
    with ThreadPoolExecutor(4) as pool:
        outputs = list(pool.map(lambda m: clay.info(m, json=True), models))
    expected = {m: cli("info", m, "--json").stdout for m in set(models)}
    assert outputs == [expected[m] for m in models]
