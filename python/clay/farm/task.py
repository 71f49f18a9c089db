# SPDX-License-Identifier: Apache-2.0
"""What runs on a Dask worker for ``clay farm``: one chunk = one clay command as a child
process, and the check that a worker can run clay at all.

The child is tied to the worker: it gets PR_SET_PDEATHSIG (a SIGKILLed worker takes its
bake with it, so a rescheduled copy never races an orphan) and its own process group (a
cancel or Ctrl-C stops it and any children). Its output goes to a file, never a pipe (a
pipe we poll without draining would block a chatty child); frame lines (`frame N: ...`,
N the file's number) are read from that file as they come and sent to the client as worker
events, which is how the client counts frames while chunks run.

Results are plain dicts with a ``status``; the task never raises for a failed command, so
Dask's own retries are never spent on an input error. A lost worker is the only failure
Dask retries by itself (up to the scheduler's ``allowed-failures``)."""

from __future__ import annotations

import ctypes
import os
import re
import shutil
import signal
import socket
import subprocess
import tempfile
import time
from collections.abc import Callable
from typing import IO, TYPE_CHECKING, Literal, TypedDict

from .._core import EXIT_STATUS, FRAME_PROGRESS_PATTERN

if TYPE_CHECKING:
    from distributed import Worker

#: Worker events (Worker.log_event topics) the client subscribes to.
ATTEMPT_TOPIC = "clay-farm-attempt"
FRAME_TOPIC = "clay-farm-frame"

#: clay exit statuses that say the job itself is wrong: rerunning cannot help. Invalid
#: input, bad command line, refused over a limit, internal error.
FINAL_EXIT_CODES = tuple(EXIT_STATUS[k] for k in ("input", "usage", "refused", "internal"))

_PR_SET_PDEATHSIG = 1
#: The start of clay's per-frame progress line, capturing the file's number.
_FRAME_LINE = re.compile(FRAME_PROGRESS_PATTERN)
_POLL_SECONDS = 0.2


class ChunkResult(TypedDict):
    """What run_chunk returns (see there)."""

    status: Literal["ok", "failed", "missing", "cancelled"]
    worker: str
    host: str
    address: str
    start: float
    end: float
    written: int
    skipped: int
    exit_code: int | None
    output: str


class ProgramCheck(TypedDict):
    """What check_program returns (see there)."""

    worker: str
    host: str
    path: str | None
    version: str
    error: str


def _tie_to_worker() -> None:
    # In the child between fork and exec: die with the thread that forked (the worker's
    # executor thread, which blocks in run_chunk for the child's whole life).
    libc = ctypes.CDLL("libc.so.6", use_errno=True)
    if libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) != 0 or os.getppid() == 1:
        os._exit(120)


def _stop_requested(worker: Worker, key: str) -> bool:
    """The scheduler cancelled or released this task, or the worker is shutting down."""
    from distributed.core import Status

    if worker.status in (Status.closing, Status.closed, Status.failed):
        return True
    ts = worker.state.tasks.get(key)
    return ts is None or ts.state in ("cancelled", "released", "forgotten")


def _stop(proc: subprocess.Popen[bytes], grace: float = 3.0) -> None:
    """SIGTERM the child's group (clay removes its unfinished temporary), then SIGKILL."""
    try:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait(timeout=grace)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    except ProcessLookupError:
        pass


class _FrameLines:
    """Reads the child's log as it grows and reports each complete `frame N:` line: the
    file's number N, and whether the frame was skipped (its file existed)."""

    def __init__(self, log: IO[bytes], report: Callable[[int, bool], None]) -> None:
        self.log, self.report = log, report
        self.pending = b""
        self.lines: list[str] = []

    def poll(self) -> None:
        chunk = self.log.read()
        if not chunk:
            return
        *complete, self.pending = (self.pending + chunk).split(b"\n")
        for raw in complete:
            line = raw.decode(errors="replace")
            self.lines.append(line)
            m = _FRAME_LINE.match(line)
            if m:
                self.report(int(m.group(1)), "exists, skipped" in line)

    def tail(self, n: int = 40) -> str:
        lines = self.lines + ([self.pending.decode(errors="replace")] if self.pending else [])
        return "\n".join(lines[-n:])


def run_chunk(command: list[str], chunk: str, cwd: str) -> ChunkResult:
    """Runs `command` (a clay command for frames `chunk`, A-B) in directory `cwd` on this
    worker. Returns
    {"status": "ok" | "failed" | "missing" | "cancelled", "worker", "host", "start",
    "end", "written", "skipped", "exit_code", "output"}: "failed" has clay's exit status
    and the last lines of its stderr; "missing" means the program is not on this worker."""
    from distributed import get_worker
    from distributed.worker import thread_state  # type: ignore[attr-defined]  # dask's

    worker, key = get_worker(), thread_state.key
    name = worker_name(worker)
    result: ChunkResult = {"status": "ok", "worker": name, "host": socket.gethostname(),
                           "address": worker.address, "start": time.time(), "end": 0.0,
                           "written": 0, "skipped": 0, "exit_code": None, "output": ""}
    worker.log_event(ATTEMPT_TOPIC, {"key": key, "chunk": chunk, "worker_name": name})

    def frame_done(file_number: int, skipped: bool) -> None:
        result["skipped" if skipped else "written"] += 1
        worker.log_event(FRAME_TOPIC, {"key": key, "file_number": file_number,
                                       "skipped": skipped, "worker_name": name,
                                       "t": time.time()})

    def ended(status: Literal["ok", "failed", "missing", "cancelled"],
              output: str | None = None) -> ChunkResult:
        done = result.copy()
        done["status"], done["end"] = status, time.time()
        if output is not None:
            done["output"] = output
        return done

    # The child writes through its own descriptor; we read through another open of the same
    # file (its own offset), as `tail -f` would.
    if not os.path.isdir(cwd):
        return ended("missing", f"no directory {cwd} there (the job's files must be on "
                                "storage every worker sees under the same path)")
    with tempfile.NamedTemporaryFile(dir=worker.local_directory, prefix="clay-farm-") as log, \
            open(log.name, "rb") as reader:
        try:
            proc = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=log,
                                    stderr=subprocess.STDOUT, cwd=cwd, start_new_session=True,
                                    preexec_fn=_tie_to_worker)
        except (FileNotFoundError, PermissionError) as e:
            return ended("missing", f"cannot run {command[0]}: {e.strerror}")
        lines = _FrameLines(reader, frame_done)
        try:
            while True:
                try:
                    proc.wait(timeout=_POLL_SECONDS)
                    break
                except subprocess.TimeoutExpired:
                    lines.poll()
                    if _stop_requested(worker, key):
                        _stop(proc)
                        return ended("cancelled")
        except BaseException:
            _stop(proc)
            raise
        lines.poll()
        code = proc.returncode
        result["exit_code"] = code if code >= 0 else 128 - code
    return ended("ok" if code == 0 else "failed", lines.tail())


def worker_name(worker: Worker) -> str:
    """A worker's name for people: `dask worker --name`, else local-N in a LocalCluster."""
    return worker.name if isinstance(worker.name, str) else f"local-{worker.name}"


def check_program(program: str, dask_worker: Worker | None = None) -> ProgramCheck:
    """Run by client.run on every worker before any chunk (client.run passes the worker as
    `dask_worker`): can this worker run `program` (a path, or a name looked up on the
    worker's PATH)? Returns {"worker", "host", "path", "version", "error"}."""
    assert dask_worker is not None, "run by client.run, which passes dask_worker"
    found = program if os.sep in program else shutil.which(program)
    report: ProgramCheck = {"worker": worker_name(dask_worker), "host": socket.gethostname(),
                            "path": found, "version": "", "error": ""}
    if not found or not os.access(found, os.X_OK):
        where = "is not an executable file" if os.sep in program else "is not on its PATH"
        report["error"] = f"{program} {where}"
        return report
    try:
        done = subprocess.run([found, "--version"], capture_output=True, text=True,
                              timeout=60, stdin=subprocess.DEVNULL)
    except (OSError, subprocess.TimeoutExpired) as e:
        report["error"] = f"{found} --version failed: {e}"
        return report
    if done.returncode != 0:
        report["error"] = (f"{found} --version exited {done.returncode}: "
                           f"{done.stderr.strip()[-300:]}")
        return report
    report["version"] = done.stdout.strip().splitlines()[0] if done.stdout else ""
    return report
