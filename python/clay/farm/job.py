# SPDX-License-Identifier: Apache-2.0
"""One ``clay farm`` job on a Dask cluster: every chunk's command submitted as a task,
at most as many in flight as the workers have threads (so a lost worker holds only the chunk
it was running, and the others go to whoever is free next), results checked as they come.

Faults: Dask itself reruns a chunk whose worker was lost (the scheduler's allowed-failures);
a chunk whose clay failed for a reason that may pass (a file error, a signal, workers lost
too often) is resubmitted up to `retries` times; an input error (clay's exit 1, 2, 4 or 70)
ends the job at once: its message is reported once and the other chunks are cancelled. So
is Ctrl-C. Frames are written whole by clay (renamed into place) and chunks run with
--skip-existing or equivalent, so a rerun never loses or duplicates one."""

from __future__ import annotations

import queue
import time
import uuid
from collections import Counter, deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from .._core import EXIT_STATUS
from .chunks import Chunk
from .progress import Progress
from .task import ATTEMPT_TOPIC, FINAL_EXIT_CODES, FRAME_TOPIC, ChunkResult, run_chunk

if TYPE_CHECKING:
    from distributed import Client, Future

#: Seconds at most between looks at the tasks (and status updates).
POLL_SECONDS = 0.5
#: Seconds the workers get to stop cancelled chunks before the job returns.
CANCEL_GRACE = 1.5


@dataclass
class Failure:
    chunk: Chunk
    text: str           # what to tell the user: clay's own message, or what went wrong
    exit_code: int      # what clay farm exits with


@dataclass
class JobResult:
    failure: Failure | None = None
    interrupted: bool = False
    results: list[ChunkResult] = field(default_factory=list)


def run_job(client: Client, chunks: list[Chunk], command_for: Callable[[Chunk], list[str]],
            progress: Progress, retries: int, cwd: str) -> JobResult:
    """Runs every chunk's command, in directory `cwd` on the workers, on the cluster;
    returns when all succeeded, one failed for good, or Ctrl-C (KeyboardInterrupt) came."""
    job = _Job(client, command_for, progress, retries, cwd)
    client.subscribe_topic(ATTEMPT_TOPIC, job.events.put)
    client.subscribe_topic(FRAME_TOPIC, job.events.put)
    try:
        job.run(deque(chunks))
    except KeyboardInterrupt:
        job.result.interrupted = True
        job.cancel_all()
    finally:
        for topic in (ATTEMPT_TOPIC, FRAME_TOPIC):
            client.unsubscribe_topic(topic)
        job.drain()
    return job.result


class _Job:
    def __init__(self, client: Client, command_for: Callable[[Chunk], list[str]],
                 progress: Progress, retries: int, cwd: str) -> None:
        self.client, self.command_for, self.progress = client, command_for, progress
        self.retries, self.cwd = retries, cwd
        self.prefix = f"clay-farm-{uuid.uuid4().hex[:8]}-"
        # Filled on the client's event-loop thread: (time, event) of the workers.
        self.events: queue.Queue[tuple[float, dict[str, Any]]] = queue.Queue()
        self.inflight: dict[Future[ChunkResult], Chunk] = {}
        self.tries: Counter[Chunk] = Counter()    # submissions per chunk
        self.attempts: Counter[str] = Counter()   # runs started per task key
        self.result = JobResult()

    def run(self, todo: deque[Chunk]) -> None:
        while todo or self.inflight:
            capacity = max(1, sum(w["nthreads"] for w in
                                  self.client.scheduler_info()["workers"].values()))
            while todo and len(self.inflight) < capacity:
                self.submit(todo.popleft())
            self.wait()
            self.drain()
            for future in [f for f in self.inflight if f.done()]:
                chunk = self.inflight.pop(future)
                again = self.settle(future, chunk)
                future.release()
                if self.result.failure:
                    self.cancel_all()
                    return
                if again:
                    todo.appendleft(chunk)
            self.progress.tick()

    def wait(self) -> None:
        """Returns when a task finishes, or after POLL_SECONDS for a status update: the
        next chunk goes out at once, with no idle poll interval on the worker."""
        from distributed import wait

        try:
            wait(list(self.inflight), timeout=POLL_SECONDS, return_when="FIRST_COMPLETED")
        except TimeoutError:
            pass

    def submit(self, chunk: Chunk) -> None:
        self.tries[chunk] += 1
        key = f"{self.prefix}{chunk.first:06d}-{chunk.last:06d}-try{self.tries[chunk]}"
        future = self.client.submit(run_chunk, self.command_for(chunk), chunk.frames, self.cwd,
                                    key=key,
                                    pure=False, retries=0)
        self.inflight[future] = chunk

    def settle(self, future: Future[ChunkResult], chunk: Chunk) -> bool:
        """Takes a finished task's outcome; True when the chunk must be submitted again."""
        self.drain()
        key = str(future.key)  # submit's own key, a str
        self.progress.chunk_ended(key)
        if future.status == "finished":
            r: ChunkResult = future.result()
            status = r["status"]
            if status == "ok":
                self.result.results.append(r)
                self.progress.chunk_finished(key, chunk, r)
                return False
            if status == "missing":
                return self.fail(chunk, f"worker {r['worker']} on {r['host']} "
                                 f"({r['address']}) cannot run the chunk: {r['output']}",
                                 EXIT_STATUS["io"])
            code = r["exit_code"]
            if status == "failed" and code is not None and code in FINAL_EXIT_CODES:
                return self.fail(chunk, _clay_message(r["output"]), code)
            reason = (f"frames {chunk.frames} on {r['worker']}: exit status {r['exit_code']}: "
                      f"{_clay_message(r['output'])}" if status == "failed" else
                      f"frames {chunk.frames} were cancelled on {r['worker']}")
        elif future.status == "cancelled":
            reason = f"frames {chunk.frames}: the scheduler dropped the task"
        else:
            e = future.exception()
            reason = f"frames {chunk.frames}: {type(e).__name__}: {e}"
        if self.tries[chunk] > self.retries:
            return self.fail(chunk, f"{reason} (given up after {self.tries[chunk]} tries)",
                             EXIT_STATUS["input"])
        self.progress.retry(reason)
        return True

    def fail(self, chunk: Chunk, text: str, code: int) -> bool:
        self.result.failure = Failure(chunk, text, code)
        return False

    def drain(self) -> None:
        """Hands the workers' events of this job to the progress tally."""
        while True:
            try:
                _, msg = self.events.get_nowait()
            except queue.Empty:
                return
            key = msg.get("key") or ""
            if not key.startswith(self.prefix):
                continue  # another job on the same scheduler
            if "file_number" in msg:
                self.progress.frame(msg["file_number"], msg["skipped"], msg["worker_name"])
                continue
            self.attempts[key] += 1
            if self.attempts[key] > 1:  # Dask reran it: the worker running it was lost
                self.progress.retry(f"frames {msg['chunk']}: a worker was lost while running "
                                    f"them; rerun on {msg['worker_name']}")
            self.progress.attempt(key, msg["worker_name"], time.time())

    def cancel_all(self) -> None:
        """Cancels every chunk in flight and gives the workers a moment to stop their clay
        (which removes its unfinished frame's temporary)."""
        if not self.inflight:
            return
        self.client.cancel(list(self.inflight), force=True)
        deadline = time.time() + CANCEL_GRACE
        while time.time() < deadline and any(f.status == "pending" for f in self.inflight):
            time.sleep(0.05)
        time.sleep(CANCEL_GRACE)
        self.inflight.clear()


def _clay_message(output: str) -> str:
    """clay's own message from a chunk's output: the lines that are not per-frame progress
    (a script error's file:line:column line, its source line and caret)."""
    lines = [line for line in output.splitlines()
             if line.strip() and not line.startswith("frame ")]
    return "\n".join(lines[-12:]) if lines else output.strip()[-500:]
