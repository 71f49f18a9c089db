# SPDX-License-Identifier: Apache-2.0
"""`clay usd` on the frames and file systems of issue 24's reliability run (round two):
names and metadata that are not UTF-8, bounds and fps metadata that are no numbers, ten
thousand grids, another process holding the stage's directory or its lock, a full disk, a
read-only or missing directory, a file size limit, the umask. Never exit 70; a file error is
exit 3 naming the stage, with no temporary left behind (docs/reliability.md)."""

import os
import resource
import stat
import subprocess
import sys
import tempfile
import time

import pytest
from pxr import Usd, UsdVol

import clay
from clay_support import CLAY, cli, example, hold_lock
from clay.stage._vdb_header import read_header

MODEL = example("dancer.model")


def usd(*args, env=None, timeout=120, **kwargs):
    return subprocess.run([CLAY, "usd", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, env=env, **kwargs)


def leftovers(d):
    return sorted(n for n in os.listdir(d) if n.startswith("."))


def write_vdb(path, names=("surface",), metadata=None, grid_metadata=None):
    """A small level set per name (pyopenvdb), with file and grid metadata."""
    import pyopenvdb as vdb
    grids = []
    for name in names:
        g = vdb.FloatGrid(1.5)
        g.name = name
        g.gridClass = vdb.GridClass.LEVEL_SET
        g.fill((0, 0, 0), (3, 3, 3), -0.5)
        for k, v in (grid_metadata or {}).items():
            g[k] = v
        grids.append(g)
    vdb.write(str(path), grids=grids, metadata=metadata or {"frame": 1})


def patch(path, old, new):
    """Replaces bytes of the same length everywhere in a file (names and strings keep their
    length prefixes, so the file stays well formed)."""
    assert len(old) == len(new)
    data = open(path, "rb").read()
    assert old in data
    open(path, "wb").write(data.replace(old, new))


@pytest.fixture(scope="module")
def frame(tmp_path_factory):
    """One baked frame (every grid clay writes)."""
    d = tmp_path_factory.mktemp("frame")
    cli("bake", MODEL, "--voxel", "1", "-o", d / "d.vdb", "-q")
    return d / "d.vdb"


# Item 02: names, metadata and paths that are not UTF-8.

def test_a_grid_named_in_latin1_is_left_out_with_a_warning(tmp_path):
    f = tmp_path / "g.vdb"
    write_vdb(f, names=("cafX", "surface"))
    patch(f, b"cafX", b"caf\xe9")
    done = usd(f, "-o", tmp_path / "s.usda")
    assert done.returncode == 0, done.stderr
    assert "caf\\xe9" in done.stderr and "not UTF-8" in done.stderr
    stage = Usd.Stage.Open(str(tmp_path / "s.usda"))
    assert list(UsdVol.Volume(stage.GetPrimAtPath("/World/g")).GetFieldPaths()) == ["surface"]


def test_latin1_metadata_does_not_stop_the_stage(tmp_path):
    f = tmp_path / "m.vdb"
    write_vdb(f, metadata={"frame": 7, "fps": 30.0, "clay_model": "cafX.model"})
    patch(f, b"cafX", b"caf\xe9")
    done = usd(f, "-o", tmp_path / "s.usda")
    assert done.returncode == 0, done.stderr
    stage = Usd.Stage.Open(str(tmp_path / "s.usda"))
    assert stage.GetStartTimeCode() == 7 and stage.GetTimeCodesPerSecond() == 30


def test_the_bake_of_a_latin1_named_model_gets_its_stage(tmp_path):
    model = os.path.join(os.fsencode(tmp_path), b"caf\xe9.model")
    with open(model, "wb") as out, open(MODEL, "rb") as src:
        out.write(src.read())
    done = subprocess.run([os.fsencode(CLAY), b"bake", model, b"--voxel", b"1", b"-o",
                           os.fsencode(tmp_path / "d.####.vdb"), b"--usd",
                           os.fsencode(tmp_path / "d.usda"), b"-q"],
                          capture_output=True, timeout=300)
    assert done.returncode == 0, done.stderr
    stage = Usd.Stage.Open(str(tmp_path / "d.usda"))
    fields = UsdVol.Volume(stage.GetPrimAtPath("/World/d")).GetFieldPaths()
    assert "density" in fields and "surface" in fields


def test_paths_that_are_not_utf8_are_refused_with_exit_2(tmp_path, frame):
    odd = os.path.join(os.fsencode(tmp_path), b"caf\xe9")
    os.mkdir(odd)
    os.link(frame, os.path.join(odd, b"d.vdb"))
    for pattern, stage in ((os.path.join(odd, b"d.vdb"), os.fsencode(tmp_path / "s.usda")),
                           (os.fsencode(frame), os.path.join(odd, b"s.usda"))):
        done = subprocess.run([os.fsencode(CLAY), b"usd", pattern, b"-o", stage],
                              capture_output=True, timeout=120)
        assert done.returncode == 2, done.stderr
        assert b"caf\\xe9" in done.stderr and b"not UTF-8" in done.stderr
    assert sorted(os.listdir(odd)) == [b"d.vdb"]


def test_the_python_header_reader_reads_what_openvdb_reads(frame, tmp_path):
    """The reader for frames clay._core.read_vdb_header cannot convert gives what it gives
    for every other frame."""
    assert read_header(str(frame)) == clay._core.read_vdb_header(str(frame))
    f = tmp_path / "two.vdb"
    write_vdb(f, names=("b", "a"), metadata={"frame": 3, "fps": 25.0, "note": "x"},
              grid_metadata={"vector": (1.0, 2.0, 3.0)})
    assert read_header(str(f)) == clay._core.read_vdb_header(str(f))


# Items 03 and 17: bounds and fps metadata; many grids.

def replace_bbox(path, value):
    """The grid's file_bbox_min becomes a `value_type` metadata value (OpenVDB writes the
    real one; a same-length user key stands in for it, and the names are swapped)."""
    write_vdb(path, grid_metadata={"file_bbox_mXX": value})
    data = open(path, "rb").read()
    assert data.count(b"file_bbox_min") == 1 and data.count(b"file_bbox_mXX") == 1
    data = data.replace(b"file_bbox_min", b"file_bbox_mYY").replace(b"file_bbox_mXX",
                                                                    b"file_bbox_min")
    open(path, "wb").write(data)


@pytest.mark.parametrize("value", ["[0,0,0]", (float("nan"), 0.0, 0.0), (float("inf"), 0.0, 0.0)])
def test_bounds_metadata_that_is_no_finite_numbers_is_ignored(tmp_path, value):
    f = tmp_path / "b.vdb"
    replace_bbox(f, value)
    done = usd(f, "-o", tmp_path / "s.usda")
    assert done.returncode == 0, done.stderr
    assert "bounds" in done.stderr and "left out of the extent" in done.stderr
    stage = Usd.Stage.Open(str(tmp_path / "s.usda"))
    assert UsdVol.Volume(stage.GetPrimAtPath("/World/b")).GetFieldPaths()


@pytest.mark.parametrize("fps", [float("inf"), float("nan"), -24.0, 0.0])
def test_fps_metadata_that_is_not_a_positive_finite_number_is_ignored(tmp_path, fps):
    f = tmp_path / "f.vdb"
    write_vdb(f, metadata={"frame": 1, "fps": fps})
    done = usd(f, "-o", tmp_path / "s.usda")
    assert done.returncode == 0, done.stderr
    assert "fps metadata" in done.stderr and "ignored" in done.stderr
    stage = Usd.Stage.Open(str(tmp_path / "s.usda"))
    assert stage.GetTimeCodesPerSecond() == stage.GetFramesPerSecond() == 24


def test_ten_thousand_grids_take_seconds_not_minutes(tmp_path):
    """Quadratic before: 10,000 grids 48 s, 5,000 7 s; linear now (about 3 s here)."""
    import pyopenvdb as vdb
    grids = []
    for i in range(10000):
        g = vdb.FloatGrid()
        g.name = f"g{i}"
        grids.append(g)
    vdb.write(str(tmp_path / "many.vdb"), grids=grids)
    start = time.monotonic()
    done = usd(tmp_path / "many.vdb", "-o", tmp_path / "s.usdc", "-q")
    took = time.monotonic() - start
    assert done.returncode == 0, done.stderr
    assert took < 25, took
    stage = Usd.Stage.Open(str(tmp_path / "s.usdc"))
    assert len(UsdVol.Volume(stage.GetPrimAtPath("/World/many")).GetFieldPaths()) == 10000


def test_grids_whose_names_make_the_same_identifier_get_numbered_prims(tmp_path):
    f = tmp_path / "n.vdb"
    write_vdb(f, names=("a-1", "a.1", "a+1", "a_1"))
    done = usd(f, "-o", tmp_path / "s.usda")
    assert done.returncode == 0, done.stderr
    stage = Usd.Stage.Open(str(tmp_path / "s.usda"))
    fields = UsdVol.Volume(stage.GetPrimAtPath("/World/n")).GetFieldPaths()
    assert sorted(fields) == ["a_1", "a_1_2", "a_1_3", "a_1_4"]
    names = [UsdVol.OpenVDBAsset(stage.GetPrimAtPath(p)).GetFieldNameAttr().Get()
             for p in fields.values()]
    assert sorted(names) == ["a+1", "a-1", "a.1", "a_1"]


# Item 11: the stage's lock.


def test_a_lock_held_on_the_stages_directory_does_not_block(tmp_path, frame):
    holder = hold_lock(tmp_path)
    try:
        done = usd(frame, "-o", tmp_path / "s.usda", timeout=60)
    finally:
        holder.kill()
        holder.wait()
    assert done.returncode == 0, done.stderr
    assert "waiting" not in done.stderr
    assert leftovers(tmp_path) == []


def test_a_held_stage_lock_is_waited_for_a_bounded_time_then_exit_3(tmp_path, frame):
    lock = tmp_path / ".s.usda.clay-lock"
    holder = hold_lock(lock)
    env = {**os.environ, "CLAY_STAGE_LOCK_TIMEOUT": "1"}
    try:
        start = time.monotonic()
        done = usd(frame, "-o", tmp_path / "s.usda", env=env, timeout=60)
        took = time.monotonic() - start
    finally:
        holder.kill()
        holder.wait()
    assert done.returncode == 3, done.stderr
    assert f"waiting for {lock}" in done.stderr
    assert str(lock) in done.stderr.splitlines()[-1] and "still held" in done.stderr
    assert 1 <= took < 30
    assert not (tmp_path / "s.usda").exists()


def test_a_lock_released_within_the_wait_lets_the_stage_be_written(tmp_path, frame):
    lock = tmp_path / ".s.usda.clay-lock"
    holder = hold_lock(lock)
    env = {**os.environ, "CLAY_STAGE_LOCK_TIMEOUT": "60"}
    proc = subprocess.Popen([CLAY, "usd", str(frame), "-o", str(tmp_path / "s.usda")],
                            stderr=subprocess.PIPE, text=True, env=env)
    try:
        waiting = proc.stderr.readline()
        assert "waiting for" in waiting
        holder.kill()
        holder.wait()
        rest = proc.communicate(timeout=60)[1]
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, rest
    assert (tmp_path / "s.usda").exists() and leftovers(tmp_path) == []


def test_a_link_at_the_lock_name_is_not_followed(tmp_path, frame):
    target = tmp_path / "target"
    target.write_text("keep")
    os.symlink(target, tmp_path / ".s.usda.clay-lock")
    done = usd(frame, "-o", tmp_path / "s.usda")
    assert done.returncode == 3 and "symbolic link" in done.stderr, done.stderr
    assert target.read_text() == "keep" and not (tmp_path / "s.usda").exists()


def test_a_bad_lock_timeout_is_a_usage_error(tmp_path, frame):
    done = usd(frame, "-o", tmp_path / "s.usda", env={**os.environ,
                                                     "CLAY_STAGE_LOCK_TIMEOUT": "soon"})
    assert done.returncode == 2 and "CLAY_STAGE_LOCK_TIMEOUT" in done.stderr


# Item 12 and the umask: write failures.

def mounted_tmpfs(options):
    mnt = tempfile.mkdtemp(prefix="clay-usd-")
    if subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", mnt],
                      capture_output=True).returncode != 0:
        os.rmdir(mnt)
        pytest.skip("cannot mount a tmpfs here")
    return mnt


def unmount(mnt):
    subprocess.run(["umount", mnt], check=True)
    os.rmdir(mnt)


def test_a_full_disk_is_exit_3_naming_the_stage_and_leaves_no_temporary(frame):
    mnt = mounted_tmpfs("size=1m")
    try:
        with open(os.path.join(mnt, "fill"), "wb") as f:
            try:
                while True:
                    f.write(b"\0" * 65536)
            except OSError:
                pass
        stage = os.path.join(mnt, "s.usda")
        done = usd(frame, "-o", stage)
        assert done.returncode == 3, done.stderr
        assert f"cannot write {stage}: No space left on device" in done.stderr
        assert "Traceback" not in done.stderr
        assert sorted(os.listdir(mnt)) == ["fill"]
    finally:
        unmount(mnt)


def test_a_read_only_file_system_is_exit_3(frame):
    mnt = mounted_tmpfs("size=1m,ro")
    try:
        for stage in (os.path.join(mnt, "s.usda"), os.path.join(mnt, "sub", "s.usda")):
            done = usd(frame, "-o", stage)
            assert done.returncode == 3, done.stderr
            assert stage in done.stderr and "Read-only file system" in done.stderr
            assert "Traceback" not in done.stderr
    finally:
        unmount(mnt)


def test_a_stage_under_a_file_is_exit_3(tmp_path, frame):
    (tmp_path / "plain").write_text("x")
    done = usd(frame, "-o", tmp_path / "plain" / "s.usda")
    assert done.returncode == 3, done.stderr
    assert f"cannot write {tmp_path / 'plain' / 's.usda'}" in done.stderr


@pytest.mark.parametrize("ext", ["usda", "usdc"])
def test_a_stage_past_the_file_size_limit_is_exit_3_and_no_temporary(tmp_path, frame, ext):
    stage = tmp_path / f"s.{ext}"
    stage.write_text("previous")

    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (512, 512))

    done = usd(frame, "-o", stage, preexec_fn=limit)
    assert done.returncode == 3, done.stderr
    assert f"cannot write {stage}: File too large" in done.stderr
    assert stage.read_text() == "previous" and leftovers(tmp_path) == []


@pytest.mark.parametrize("umask", [0o022, 0o077, 0o002])
def test_the_stage_is_written_with_the_umask(tmp_path, frame, umask):
    stage = tmp_path / "s.usda"
    done = usd(frame, "-o", stage, preexec_fn=lambda: os.umask(umask))
    assert done.returncode == 0, done.stderr
    assert stat.S_IMODE(os.stat(stage).st_mode) == 0o666 & ~umask
    assert leftovers(tmp_path) == []

