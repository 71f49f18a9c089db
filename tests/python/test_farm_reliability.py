# SPDX-License-Identifier: Apache-2.0
"""`clay farm` against issue 24's reliability run (round two): a --scheduler that is not a
Dask scheduler (a peer sending garbage, a peer that accepts and stays silent, an http://
address, a malformed scheduler file) is exit 2 or 3 naming it, in bounded time, never exit
70 or a wait as long as the peer lives; and a temporary that a live process holds locked is
neither removed nor reported as left by lost workers (docs/farm.md, docs/reliability.md)."""

import os
import socket
import subprocess
import sys
import threading
import time

import pytest

from clay.farm.outputs import Outputs, temporary_stem
from clay_support import CLAY, cli, example, hold_lock

MODEL, ANIM = example("dancer.model"), example("dancer-jump.anim")


def farm(*args, env=None, timeout=120, cwd=None):
    return subprocess.run([CLAY, "farm", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, env=env, cwd=cwd, stdin=subprocess.DEVNULL)


@pytest.fixture(scope="module")
def motion(tmp_path_factory):
    d = tmp_path_factory.mktemp("motion")
    cli("animate", MODEL, ANIM, "-o", d / "c.motion.jsonl", "-q")
    return d / "c.motion.jsonl"


class Peer:
    """A TCP server on 127.0.0.1 that accepts and then sends `reply` (None: stays silent,
    holding every connection open) until closed."""

    def __init__(self, reply):
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(16)
        self.address = "tcp://127.0.0.1:%d" % self.sock.getsockname()[1]
        self.reply, self.conns = reply, []
        threading.Thread(target=self.serve, daemon=True).start()

    def serve(self):
        while True:
            try:
                c, _ = self.sock.accept()
            except OSError:
                return
            self.conns.append(c)
            if self.reply is not None:
                try:
                    c.sendall(self.reply)
                except OSError:
                    pass

    def close(self):
        self.sock.close()
        for c in self.conns:
            c.close()


def bake_on(scheduler, motion, tmp_path, timeout_s="3"):
    env = {**os.environ, "CLAY_FARM_CONNECT_TIMEOUT": timeout_s}
    start = time.monotonic()
    done = farm("bake", MODEL, "--motion", motion, "--voxel", "1", "-o",
                tmp_path / "o" / "d.####.vdb", "--scheduler", scheduler, env=env)
    return done, time.monotonic() - start


def test_a_peer_that_sends_garbage_is_exit_3_naming_it(motion, tmp_path):
    peer = Peer(b"HTTP/1.1 200 OK\r\n\r\n" + b"\0" * 1000)
    try:
        done, took = bake_on(peer.address, motion, tmp_path)
    finally:
        peer.close()
    assert done.returncode == 3, done.stderr
    assert peer.address in done.stderr and "Traceback" not in done.stderr
    assert took < 60


def test_a_silent_peer_is_given_up_on_after_the_connect_timeout(motion, tmp_path):
    peer = Peer(None)
    try:
        done, took = bake_on(peer.address, motion, tmp_path, timeout_s="2")
    finally:
        peer.close()
    assert done.returncode == 3, done.stderr
    assert peer.address in done.stderr and "no answer" in done.stderr
    assert took < 30, took


def test_an_http_address_is_a_usage_error(motion, tmp_path):
    done, _ = bake_on("http://127.0.0.1:8786", motion, tmp_path)
    assert done.returncode == 2, done.stderr
    assert "http://127.0.0.1:8786" in done.stderr and "tcp://" in done.stderr


@pytest.mark.parametrize("text", ['{"address": 12', '{"x": 1}', '[1, 2]', '{"address": 7}',
                                  "\xff\xfe"])
def test_a_malformed_scheduler_file_is_exit_3_naming_it(motion, tmp_path, text):
    path = tmp_path / "bad.json"
    path.write_bytes(text.encode("latin-1"))
    done, _ = bake_on(path, motion, tmp_path)
    assert done.returncode == 3, done.stderr
    assert f"--scheduler {path}: not a scheduler file" in done.stderr
    assert "Traceback" not in done.stderr


def test_a_bad_connect_timeout_is_a_usage_error(motion, tmp_path):
    done, _ = bake_on("tcp://127.0.0.1:9", motion, tmp_path, timeout_s="never")
    assert done.returncode == 2 and "CLAY_FARM_CONNECT_TIMEOUT" in done.stderr


# Item 14: temporaries of live writers.

def dead_pid():
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid



def test_only_unlocked_temporaries_of_dead_writers_are_removed(tmp_path):
    outputs = Outputs(str(tmp_path / "d.####.vdb"))
    dead = dead_pid()
    stale = tmp_path / f".d.0001.vdb.clay-{dead}-AbCdEf"
    stale.write_bytes(b"partial")
    locked = tmp_path / f".d.0002.vdb.clay-{dead}-GhIjKl"  # the name's PID is gone, not its lock
    live = tmp_path / f".d.0003.vdb.clay-{os.getpid()}-MnOpQr"  # a live PID here
    live.write_bytes(b"partial")
    target = tmp_path / "target"
    target.write_bytes(b"keep")
    link = tmp_path / f".d.0004.vdb.clay-{dead}-StUvWx"
    os.symlink(target, link)
    other = tmp_path / f".e.0001.vdb.clay-{dead}-YzAbCd"  # another pattern's
    other.write_bytes(b"x")
    odd = tmp_path / ".d.0001.vdb.clay-lock"  # not a temporary's name
    odd.write_bytes(b"")
    holder = hold_lock(locked)
    try:
        removed = outputs.remove_temporaries([1, 2, 3, 4])
    finally:
        holder.kill()
        holder.wait()
    assert removed == [str(stale)]
    assert not stale.exists()
    for kept in (locked, live, other, odd):
        assert kept.exists(), kept
    assert os.path.islink(link) and target.read_bytes() == b"keep"
    # Once its holder is gone, the locked one is a lost worker's: removed next time.
    assert outputs.remove_temporaries([2]) == [str(locked)]


def test_a_zombie_writers_temporary_is_a_lost_workers(tmp_path):
    """A killed worker's clay, reparented, may stay a zombie for a while: it writes no
    more, and its temporary goes."""
    child = subprocess.Popen([sys.executable, "-c", "pass"])
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        with open(f"/proc/{child.pid}/stat") as f:
            if f.read().rsplit(")", 1)[1].split()[0] == "Z":
                break
        time.sleep(0.01)
    try:
        temp = tmp_path / f".d.0001.vdb.clay-{child.pid}-AbCdEf"
        temp.write_bytes(b"partial")
        assert Outputs(str(tmp_path / "d.####.vdb")).remove_temporaries([1]) == [str(temp)]
    finally:
        child.wait()


def test_the_temporary_of_a_long_name_carries_a_shortened_stem(tmp_path):
    name = "x" * 240 + ".0001.vdb"
    stem = temporary_stem(name)
    assert len(stem) == 255 - 21 and name.startswith(stem)
    outputs = Outputs(str(tmp_path / ("x" * 240 + ".####.vdb")))
    temp = tmp_path / f".{stem}.clay-{dead_pid()}-AbCdEf"
    temp.write_bytes(b"partial")
    assert outputs.remove_temporaries([1]) == [str(temp)]


def test_a_farm_bake_leaves_a_temporary_a_live_process_holds(motion, tmp_path):
    out = tmp_path / "o"
    out.mkdir()
    held = out / f".d.0002.vdb.clay-{dead_pid()}-AbCdEf"
    holder = hold_lock(held)
    try:
        done = farm("bake", MODEL, "--motion", motion, "--frames", "0-3", "--voxel", "1",
                    "-o", out / "d.####.vdb", "--workers", "1", timeout=300)
        assert held.exists()
    finally:
        holder.kill()
        holder.wait()
    assert done.returncode == 0, done.stderr
    assert "lost workers" not in done.stderr
    assert sorted(os.listdir(out)) == [held.name] + [f"d.{n:04d}.vdb" for n in range(4)]

