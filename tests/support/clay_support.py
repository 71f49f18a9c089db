# SPDX-License-Identifier: Apache-2.0
"""How the Python tests run clay, one way for all of them (tests/cli, tests/figures,
tests/bench, tests/python): the clay binary (CLAY, default the build's build/cli/clay) in
the foreground or in the background until it is interrupted, and reading PNGs and motion
caches, a temporary directory per test or per test class. pytest finds this module through
[tool.pytest.ini_options] pythonpath in pyproject.toml. Not a test module itself."""
import functools
import json
import os
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import zlib

SRC = os.environ.get("CLAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(SRC, "examples")
CLAY = os.environ.get("CLAY", os.path.join(SRC, "build", "cli", "clay"))
#: Seconds any one clay run may take before its test fails.
TIMEOUT = 600


def example(name):
    return os.path.join(EXAMPLES, name)


def run(*command, check=False, cwd=None, env=None, timeout=TIMEOUT):
    """Runs a program (clay, vdb_print, a script, ...) to its end; its output is captured as
    text. With check, a non-zero exit status fails the test with the program's stderr."""
    words = [str(w) for w in command]
    done = subprocess.run(words, capture_output=True, text=True, cwd=cwd, env=env,
                          timeout=timeout)
    if check and done.returncode != 0:
        raise AssertionError(f"{' '.join(words)} exited {done.returncode}:\n{done.stderr}")
    return done


def hold_lock(path):
    """A child process holding flock(LOCK_EX) on `path` (a directory, or a file it creates
    0600 if missing, as clay's writer holds its temporary) until it is killed."""
    code = ("import fcntl,os,sys,time\n"
            "p=sys.argv[1]\n"
            "fd=os.open(p, os.O_RDONLY if os.path.isdir(p) else os.O_RDONLY|os.O_CREAT, 0o600)\n"
            "fcntl.flock(fd, fcntl.LOCK_EX); print('held', flush=True); time.sleep(300)\n")
    holder = subprocess.Popen([sys.executable, "-c", code, str(path)], stdout=subprocess.PIPE,
                              text=True)
    assert holder.stdout.readline().strip() == "held"
    return holder


def clay(*args, check=False, cwd=None, env=None, timeout=TIMEOUT):
    """Runs clay ARGS... (see run)."""
    return run(CLAY, *args, check=check, cwd=cwd, env=env, timeout=timeout)


#: clay ARGS... that must succeed (the Python module's tests compare with its output).
cli = functools.partial(clay, check=True)


def cli_json(*args):
    """What clay ARGS... prints on stdout, as JSON."""
    return json.loads(cli(*args).stdout)


def interrupt(*args, ready, after=0.0, timeout=120):
    """Starts clay ARGS in the background, waits until ready(lines) is true (lines: what it
    has written on stderr so far) or it has ended or TIMEOUT seconds have passed, then AFTER
    seconds more, sends it SIGINT and waits for it to end. Returns (exit status, stderr)."""
    proc = subprocess.Popen([CLAY, *map(str, args)], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    lines = []

    def read():
        for line in proc.stderr:
            lines.append(line)

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    try:
        deadline = time.time() + timeout
        while not ready(list(lines)) and proc.poll() is None and time.time() < deadline:
            time.sleep(0.02)
        time.sleep(after)
        proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    reader.join(timeout=10)
    return code, "".join(lines)


def parse_cache(text):
    """(header, frames) of a motion cache's text: one JSON document a line."""
    lines = [json.loads(line) for line in text.splitlines() if line.strip()]
    return lines[0], lines[1:]


def read_cache(path):
    with open(path) as f:
        return parse_cache(f.read())


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", head[16:24])


def png_pixels(path):
    """(width, height, rows of (r, g, b) tuples) of an 8-bit RGB or RGBA PNG."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width, height, channels = 8, b"", 0, 0, 3
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6), (depth, colour)
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


class Case(unittest.TestCase):
    """A test with its own temporary directory and ok/fails checks on clay's exit status."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="clay-test-")
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    @classmethod
    def class_dir(cls):
        """A temporary directory for the tests of this class (from setUpClass), removed after
        the last of them."""
        tmp = tempfile.TemporaryDirectory(prefix="clay-test-")
        cls.addClassCleanup(tmp.cleanup)
        return tmp.name

    def path(self, name):
        return os.path.join(self.dir, name)

    def write(self, name, text):
        """Writes TEXT into the file NAME of the test's directory; returns its path."""
        p = self.path(name)
        with open(p, "w") as f:
            f.write(text)
        return p

    def leftovers(self, directory=None):
        """Hidden files in DIRECTORY (the test's own by default): the atomic writer's
        temporaries are ".NAME.clay-PID-XXXXXX" beside the file they become."""
        return sorted(f for f in os.listdir(directory or self.dir) if f.startswith("."))

    def ok(self, *args, env=None, timeout=TIMEOUT):
        r = clay(*args, env=env, timeout=timeout)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r

    def fails(self, code, *args, env=None, timeout=TIMEOUT, no_stdout=False):
        """Runs clay, checks it exits with CODE and, with no_stdout, that it wrote nothing on
        stdout (data goes there, never a diagnostic)."""
        r = clay(*args, env=env, timeout=timeout)
        self.assertEqual(r.returncode, code, r.stderr)
        if no_stdout:
            self.assertEqual(r.stdout, "", args)
        return r
