"""What runs on a Dask worker for ``clay farm``: one chunk = one clay command as a child
process, and the check that a worker can run clay at all.

The child is tied to the worker: it gets PR_SET_PDEATHSIG (a SIGKILLed worker takes its
bake with it, so a rescheduled copy never races an orphan) and its own process group (a
cancel or Ctrl-C stops it and any children). Its output goes to a file, never a pipe (a
pipe we poll without draining would block a chatty child); frame lines (`frame N: ...`)
are read from that file as they come and sent to the client as worker events, which is how
the client counts frames while chunks run.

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

#: Worker events (Worker.log_event topics) the client subscribes to.
ATTEMPT_TOPIC = "clay-farm-attempt"
FRAME_TOPIC = "clay-farm-frame"

#: clay exit statuses that say the job itself is wrong: rerunning cannot help. 1 invalid
#: input, 2 bad command line, 4 refused over a limit, 70 internal error.
FINAL_EXIT_CODES = (1, 2, 4, 70)

_PR_SET_PDEATHSIG = 1
_FRAME_LINE = re.compile(r"^frame (-?\d+): ")
_POLL_SECONDS = 0.2


def _tie_to_worker() -> None:
    # In the child between fork and exec: die with the thread that forked (the worker's
    # executor thread, which blocks in run_chunk for the child's whole life).
    libc = ctypes.CDLL("libc.so.6", use_errno=True)
    if libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) != 0 or os.getppid() == 1:
        os._exit(120)


def _stop_requested(worker, key) -> bool:
    """The scheduler cancelled or released this task, or the worker is shutting down."""
    from distributed.core import Status

    if worker.status in (Status.closing, Status.closed, Status.failed):
        return True
    ts = worker.state.tasks.get(key)
    return ts is None or ts.state in ("cancelled", "released", "forgotten")


def _stop(proc: subprocess.Popen, grace: float = 3.0) -> None:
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
    """Reads the child's log as it grows and reports each complete `frame N:` line."""

    def __init__(self, log, report) -> None:
        self.log, self.report, self.pending, self.lines = log, report, b"", []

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


def run_chunk(command: list[str], chunk: str, cwd: str) -> dict:
    """Runs `command` (a clay command for frames `chunk`, A-B) in directory `cwd` on this
    worker. Returns
    {"status": "ok" | "failed" | "missing" | "cancelled", "worker", "host", "start",
    "end", "written", "skipped", "exit_code", "output"}: "failed" has clay's exit status
    and the last lines of its stderr; "missing" means the program is not on this worker."""
    from distributed import get_worker
    from distributed.worker import thread_state

    worker, key = get_worker(), thread_state.key
    name = worker_name(worker)
    result = {"worker": name, "host": socket.gethostname(), "address": worker.address,
              "start": time.time(), "written": 0, "skipped": 0, "exit_code": None,
              "output": ""}
    worker.log_event(ATTEMPT_TOPIC, {"key": key, "chunk": chunk, "worker_name": name})

    def frame_done(frame: int, skipped: bool) -> None:
        result["skipped" if skipped else "written"] += 1
        worker.log_event(FRAME_TOPIC, {"key": key, "frame": frame, "skipped": skipped,
                                       "worker_name": name, "t": time.time()})

    # The child writes through its own descriptor; we read through another open of the same
    # file (its own offset), as `tail -f` would.
    if not os.path.isdir(cwd):
        return dict(result, status="missing", end=time.time(),
                    output=f"no directory {cwd} there (the job's files must be on storage "
                           "every worker sees under the same path)")
    with tempfile.NamedTemporaryFile(dir=worker.local_directory, prefix="clay-farm-") as log, \
            open(log.name, "rb") as reader:
        try:
            proc = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=log,
                                    stderr=subprocess.STDOUT, cwd=cwd, start_new_session=True,
                                    preexec_fn=_tie_to_worker)
        except (FileNotFoundError, PermissionError) as e:
            return dict(result, status="missing", end=time.time(),
                        output=f"cannot run {command[0]}: {e.strerror}")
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
                        return dict(result, status="cancelled", end=time.time())
        except BaseException:
            _stop(proc)
            raise
        lines.poll()
        code = proc.returncode
        result.update(end=time.time(), exit_code=code if code >= 0 else 128 - code,
                      output=lines.tail())
    return dict(result, status="ok" if code == 0 else "failed")


def worker_name(worker) -> str:
    """A worker's name for people: `dask worker --name`, else local-N in a LocalCluster."""
    return worker.name if isinstance(worker.name, str) else f"local-{worker.name}"


def check_program(program: str, dask_worker=None) -> dict:
    """Run by client.run on every worker before any chunk: can this worker run `program`
    (a path, or a name looked up on the worker's PATH)? Returns {"worker", "host", "path",
    "version", "error"}."""
    w = dask_worker
    found = program if os.sep in program else shutil.which(program)
    report = {"worker": worker_name(w), "host": socket.gethostname(), "path": found,
              "version": "", "error": ""}
    if not found or not os.access(found, os.X_OK):
        where = "is not an executable file" if os.sep in program else "is not on its PATH"
        return dict(report, error=f"{program} {where}")
    try:
        done = subprocess.run([found, "--version"], capture_output=True, text=True,
                              timeout=60, stdin=subprocess.DEVNULL)
    except (OSError, subprocess.TimeoutExpired) as e:
        return dict(report, error=f"{found} --version failed: {e}")
    if done.returncode != 0:
        return dict(report, error=f"{found} --version exited {done.returncode}: "
                                  f"{done.stderr.strip()[-300:]}")
    return dict(report, version=done.stdout.strip().splitlines()[0] if done.stdout else "")
