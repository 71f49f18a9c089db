# SPDX-License-Identifier: Apache-2.0
"""clay farm on a real Dask cluster: a `dask scheduler` and two `dask worker` processes on
127.0.0.1 started and stopped by these tests (dask_cluster.py), and a local cluster. A farm
bake in chunks equals one plain `clay bake` file for file (every byte but the file's random
UUID) and, read back by pyopenvdb, value for value; a worker SIGKILLed mid-chunk, Ctrl-C and
bad input leave only whole frames; a rerun resumes; `clay farm map` meshes equal `clay mesh`."""

import os
import signal
import subprocess
import time

import numpy as np
import psutil
import pytest

from clay_support import CLAY, cli, example
from dask_cluster import DaskCluster

MODEL, ANIM = example("tripod.model"), example("tripod.anim")
VOXEL = "0.1"
FRAMES = range(1, 13)
TIMEOUT = 300  # seconds any one farm command may take before the test fails


def farm(*args, timeout=TIMEOUT):
    return subprocess.run([CLAY, "farm", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, stdin=subprocess.DEVNULL)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    c = DaskCluster(tmp_path_factory.mktemp("dask"), workers=2).start()
    yield c
    c.stop()


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """One plain clay bake of frames 1-12, and the animation's motion cache."""
    d = tmp_path_factory.mktemp("reference")
    cli("bake", MODEL, "--anim", ANIM, "--frames", "1-12", "--voxel", VOXEL,
        "-o", d / "t.####.vdb", "-q")
    cli("animate", MODEL, ANIM, "-o", d / "tripod.jsonl", "-q")
    return d


def frame(d, n):
    return os.path.join(d, f"t.{n:04d}.vdb")


# An OpenVDB file: magic (8 bytes), file version, library major and minor (4 each), the
# grid-offsets flag (1), then the file's UUID (36 characters), random per file.
UUID = slice(21, 57)


def assert_same_frame(a, b):
    with open(a, "rb") as f:
        x = bytearray(f.read())
    with open(b, "rb") as f:
        y = bytearray(f.read())
    x[UUID], y[UUID] = b"", b""
    assert x == y, f"{b} differs from {a}"
    import pyopenvdb as vdb
    for name in ("density", "surface", "Cd", "vel"):  # not int32 `component`; no `field` by default
        ga, gb = vdb.read(a, name), vdb.read(b, name)
        assert ga.activeVoxelCount() == gb.activeVoxelCount() > 0
        lo, hi = ga.evalActiveVoxelBoundingBox()
        assert (lo, hi) == gb.evalActiveVoxelBoundingBox()
        shape = tuple(h - l + 1 for l, h in zip(lo, hi)) + ((3,) if name in ("Cd", "vel") else ())
        va, vb = np.zeros(shape, np.float32), np.ones(shape, np.float32)
        ga.copyToArray(va, ijk=lo)
        gb.copyToArray(vb, ijk=lo)
        assert np.array_equal(va, vb), (b, name)


def assert_whole_frames(out, reference, frames=FRAMES):
    assert [f for f in os.listdir(out) if f.startswith(".")] == []  # no temporaries
    for n in frames:
        assert_same_frame(frame(reference, n), frame(out, n))


@pytest.fixture(scope="module")
def baked(cluster, reference, tmp_path_factory):
    out = tmp_path_factory.mktemp("farm")
    done = farm("bake", MODEL, "--anim", ANIM, "--frames", "1-12", "--voxel", VOXEL,
                "-o", out / "t.####.vdb", "--chunk", "4", "--scheduler", cluster.scheduler_file)
    assert done.returncode == 0, done.stderr
    return out, done


def test_a_chunked_bake_on_two_workers_equals_one_plain_bake(baked, reference):
    out, done = baked
    assert_whole_frames(out, reference)
    assert os.path.exists(out / "t.motion.jsonl")  # simulated once, beside the frames
    assert "simulated once" in done.stderr
    assert "baked 12/12 frames (12 written, 0 skipped)" in done.stderr
    assert "0 retries" in done.stderr
    assert done.stderr.count("done on w") == 3  # three chunks of 4
    assert "frames/s" in done.stderr and ("w1: " in done.stderr or "w2: " in done.stderr)
    assert done.stdout == ""


def test_a_second_run_skips_every_frame(baked, cluster):
    out, _ = baked
    before = {n: os.stat(frame(out, n)).st_mtime_ns for n in FRAMES}
    done = farm("bake", MODEL, "--anim", ANIM, "--frames", "1-12", "--voxel", VOXEL,
                "-o", out / "t.####.vdb", "--chunk", "4", "--scheduler", cluster.scheduler_file)
    assert done.returncode == 0, done.stderr
    assert "12/12 frames (0 written, 12 skipped)" in done.stderr
    assert {n: os.stat(frame(out, n)).st_mtime_ns for n in FRAMES} == before


def running_bake(cluster, out):
    """(worker process, clay bake process) of a chunk that has written some of its frames
    and not all, or None."""
    for name, worker in cluster.worker_processes().items():
        for child in worker.children():
            words = child.cmdline()
            if "bake" in words and "--frames" in words:
                a, b = map(int, words[words.index("--frames") + 1].split("-"))
                written = sum(os.path.exists(frame(out, n)) for n in range(a, b + 1))
                if 0 < written < b - a + 1:
                    return worker, child
    return None


def test_a_worker_killed_mid_chunk_loses_no_frame(cluster, reference, tmp_path):
    out = tmp_path / "killed"
    job = subprocess.Popen([CLAY, "farm", "bake", MODEL, "--motion", reference / "tripod.jsonl",
                            "--frames", "1-12", "--voxel", VOXEL, "-o", out / "t.####.vdb",
                            "--chunk", "6", "--threads", "1",
                            "--scheduler", cluster.scheduler_file],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline, found = time.monotonic() + TIMEOUT, None
        while found is None and job.poll() is None and time.monotonic() < deadline:
            with _ignore_vanished():
                found = running_bake(cluster, out)
            time.sleep(0.01)
        assert found is not None, "no chunk was caught running: " + job.communicate()[1]
        worker, bake = found
        worker.send_signal(signal.SIGKILL)
        psutil.wait_procs([bake], timeout=10)
        assert not bake.is_running()  # PR_SET_PDEATHSIG: no orphan bakes the same frames
        stdout, stderr = job.communicate(timeout=TIMEOUT)
    finally:
        if job.poll() is None:
            job.kill()
            job.wait()
    assert job.returncode == 0, stderr
    assert "a worker was lost" in stderr
    assert "1 retry" in stderr
    assert "12/12 frames" in stderr
    assert_whole_frames(out, reference)
    cluster.wait_for_workers(2)  # the nanny restarts the killed worker


class _ignore_vanished:
    """Processes come and go while we look: one gone is not an error."""

    def __enter__(self):
        return self

    def __exit__(self, kind, value, tb):
        return kind is not None and issubclass(kind, (psutil.NoSuchProcess,
                                                      psutil.AccessDenied, ValueError))


def test_ctrl_c_leaves_whole_frames_and_a_rerun_resumes(cluster, reference, tmp_path):
    out = tmp_path / "interrupted"
    args = ["bake", MODEL, "--motion", reference / "tripod.jsonl", "--frames", "1-12",
            "--voxel", VOXEL, "-o", out / "t.####.vdb", "--chunk", "3", "--threads", "1",
            "--scheduler", cluster.scheduler_file]
    job = subprocess.Popen([CLAY, "farm", *map(str, args)], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + TIMEOUT
        while not os.path.exists(frame(out, 1)) and not os.path.exists(frame(out, 4)):
            assert job.poll() is None and time.monotonic() < deadline, job.stderr.read()
            time.sleep(0.01)
        job.send_signal(signal.SIGINT)
        _, stderr = job.communicate(timeout=60)
    finally:
        if job.poll() is None:
            job.kill()
            job.wait()
    assert job.returncode == 130, stderr
    assert "interrupted" in stderr and "run the same command again to resume" in stderr
    time.sleep(1)  # nothing may still be writing
    present = [n for n in FRAMES if os.path.exists(frame(out, n))]
    assert 0 < len(present) < 12
    assert_whole_frames(out, reference, present)
    done = farm(*args)
    assert done.returncode == 0, done.stderr
    assert f"({12 - len(present)} written, {len(present)} skipped)" in done.stderr
    assert_whole_frames(out, reference)


def test_a_bad_model_fails_fast_with_its_location_and_no_retries(cluster, reference, tmp_path):
    with open(MODEL) as f:
        text = f.read()
    bad = tmp_path / "bad.model"
    bad.write_text(text.replace("point (0,0,2.4) POV 2 1", "point (0,0,2.4) POV 2 one"))
    done = farm("bake", bad, "--motion", reference / "tripod.jsonl", "--frames", "1-12",
                "--voxel", VOXEL, "-o", tmp_path / "out" / "t.####.vdb", "--chunk", "4",
                "--scheduler", cluster.scheduler_file)
    assert done.returncode == 1, done.stderr
    assert done.stderr.count(f"{bad}:19:27: expected the strength s (a number), found 'one'") == 1
    assert done.stderr.count("^") == 1  # the caret under the column, once
    assert "retry" not in done.stderr.replace("0 retries", "")
    assert not os.path.exists(tmp_path / "out" / "t.0001.vdb")


def test_a_worker_without_clay_is_named(cluster, tmp_path):
    done = farm("bake", MODEL, "--anim", ANIM, "--frames", "1-2", "--voxel", VOXEL,
                "-o", tmp_path / "t.####.vdb", "--clay", "/nowhere/clay",
                "--scheduler", cluster.scheduler_file)
    assert done.returncode == 3, done.stderr
    assert "2 workers cannot run /nowhere/clay" in done.stderr
    for name in ("w1", "w2"):
        assert f"worker {name} on " in done.stderr
    assert "/nowhere/clay is not an executable file" in done.stderr


def test_map_meshes_equal_clay_mesh_run_locally(cluster, reference, tmp_path):
    meshes = tmp_path / "m.####.ply"
    done = farm("map", "--frames", "1-12", "--chunk", "4", "--scheduler",
                cluster.scheduler_file, "--outputs", meshes, "--", "clay", "mesh",
                reference / "t.####.vdb", "--frames", "{frames}", "-o", meshes)
    assert done.returncode == 0, done.stderr
    assert "12/12 frames (12 written, 0 skipped)" in done.stderr
    cli("mesh", reference / "t.####.vdb", "--frames", "1-12", "-o", tmp_path / "l.####.ply",
        "-q")
    for n in FRAMES:
        with open(tmp_path / f"m.{n:04d}.ply", "rb") as a, \
                open(tmp_path / f"l.{n:04d}.ply", "rb") as b:
            assert a.read() == b.read(), n
    again = farm("map", "--frames", "1-12", "--scheduler", cluster.scheduler_file,
                 "--outputs", meshes, "--", "clay", "mesh", reference / "t.####.vdb",
                 "--frames", "{frames}", "-o", meshes)
    assert again.returncode == 0, again.stderr
    assert "(0 written, 12 skipped)" in again.stderr


def test_a_local_cluster_of_two_workers_and_its_usd_stage(reference, tmp_path):
    done = farm("bake", MODEL, "--motion", reference / "tripod.jsonl", "--frames", "1-6",
                "--voxel", VOXEL, "-o", tmp_path / "t.####.vdb", "--chunk", "3",
                "--workers", "2", "--usd", tmp_path / "t.usda")
    assert done.returncode == 0, done.stderr
    assert "a local cluster of 2 worker processes" in done.stderr
    assert "6/6 frames (6 written, 0 skipped)" in done.stderr
    assert_whole_frames(tmp_path, reference, range(1, 7))
    from pxr import Usd
    stage = Usd.Stage.Open(str(tmp_path / "t.usda"))
    assert (stage.GetStartTimeCode(), stage.GetEndTimeCode()) == (1, 6)


def test_command_line_errors(reference, tmp_path):
    done = farm("map", "--frames", "1-4", "--", "clay", "mesh", "x.####.vdb", "-o", "y.ply")
    assert done.returncode == 2 and "no placeholder" in done.stderr
    done = farm("bake", MODEL, "--motion", reference / "tripod.jsonl", "--voxel", "0.1",
                "-o", tmp_path / "t.####.vdb", "--frames", "1-4",
                "--scheduler", tmp_path / "none.json")
    assert done.returncode == 3 and "no such scheduler file" in done.stderr
    done = farm("bake", "--help")
    assert done.returncode == 0
    for option in ("--chunk", "--scheduler", "--workers", "--retries", "--clay", "--usd",
                   "--grids", "--threads", "--frame-offset"):
        assert option in done.stdout, option
    assert "{frames}" in farm("map", "--help").stdout


def test_the_default_chunk_fills_every_worker_to_the_end():
    from clay.farm.chunks import Chunk, default_chunk, split
    assert default_chunk(24, 1) == 8       # three chunks of the most, 8
    assert default_chunk(24, 2) == 6       # two rounds of 2 chunks, not 8 8 8
    assert default_chunk(500, 50) == 5     # 100 chunks: 2 full rounds, not 63 of 8
    assert default_chunk(12, 16) == 1      # more threads than frames: a frame each
    assert split(Chunk(3, 12), 4) == [Chunk(3, 6), Chunk(7, 10), Chunk(11, 12)]
