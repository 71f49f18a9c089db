# SPDX-License-Identifier: Apache-2.0
"""What ``clay farm`` says on stderr while a job runs, and its summary: frames done, chunks
running, each worker's throughput and the time left, from the events the workers send
(clay.farm.task) and the chunks' results. Frames are counted by their files' numbers,
which clay's `frame N:` lines carry."""

from __future__ import annotations

import sys
import time
from collections import defaultdict
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, TextIO

from .chunks import Chunk

if TYPE_CHECKING:
    from .task import ChunkResult

#: Seconds between status lines when stderr is not a terminal.
LINE_INTERVAL = 2.0


@dataclass
class WorkerTally:
    chunks: int = 0
    written: int = 0
    busy: float = 0.0  # seconds spent in finished chunks
    first_start: float | None = None

    def rate(self, now: float) -> float:
        """Frames written a second since this worker's first chunk started."""
        span = self.busy if self.busy > 0 else (now - self.first_start if self.first_start else 0)
        return self.written / span if span > 0 else 0.0


@dataclass
class Progress:
    """The tally of one job. `what` names the work (bake, map); `frames` the file numbers of
    every frame of it."""

    what: str
    frames: set[int]
    chunks: int
    quiet: bool = False
    stream: TextIO = field(default_factory=lambda: sys.stderr)
    start: float = field(default_factory=time.time)
    done: set[int] = field(default_factory=set)
    skipped: int = 0
    written: int = 0
    running: set[str] = field(default_factory=set)
    chunks_done: int = 0
    retries: list[str] = field(default_factory=list)
    workers: defaultdict[str, WorkerTally] = field(
        default_factory=lambda: defaultdict(WorkerTally))
    _last_line: float = 0.0
    _status_shown: bool = False

    def __post_init__(self) -> None:
        self.terminal = hasattr(self.stream, "isatty") and self.stream.isatty()

    # -- events ------------------------------------------------------------------------
    def attempt(self, key: str, worker: str, t: float) -> None:
        self.running.add(key)
        tally = self.workers[worker]
        if tally.first_start is None:
            tally.first_start = t

    def frame(self, file_number: int, skipped: bool, worker: str) -> None:
        """The frame whose file has this number is done: written, or skipped (it existed)."""
        if file_number in self.done:
            return  # a rescheduled chunk skipping what its lost attempt wrote
        self.done.add(file_number)
        if skipped:
            self.skipped += 1
        else:
            self.written += 1
            self.workers[worker].written += 1

    def chunk_finished(self, key: str, chunk: Chunk, result: ChunkResult) -> None:
        self.running.discard(key)
        self.chunks_done += 1
        tally = self.workers[result["worker"]]
        tally.chunks += 1
        tally.busy += result["end"] - result["start"]
        self.message(f"frames {chunk.frames} done on {result['worker']} in "
                     f"{result['end'] - result['start']:.1f} s ({result['written']} written, "
                     f"{result['skipped']} skipped)", detail=True)

    def chunk_ended(self, key: str) -> None:
        self.running.discard(key)

    def retry(self, reason: str) -> None:
        self.retries.append(reason)
        self.message(f"retry: {reason}")

    # -- output ------------------------------------------------------------------------
    def message(self, text: str, detail: bool = False) -> None:
        if self.quiet and detail:
            return
        self._clear()
        print(f"clay farm: {text}", file=self.stream, flush=True)

    def status(self) -> str:
        now = time.time()
        parts = [f"{len(self.done)}/{len(self.frames)} frames"
                 + (f" ({self.skipped} skipped)" if self.skipped else ""),
                 f"{len(self.running)} chunk{'s' * (len(self.running) != 1)} running, "
                 f"{self.chunks_done}/{self.chunks} done"]
        rates = [f"{w} {t.rate(now):.2f}" for w, t in sorted(self.workers.items()) if t.written]
        if rates:
            parts.append("frames/s " + " ".join(rates))
        left = self.seconds_left(now)
        if left is not None:
            parts.append(f"{left:.0f} s left")
        return "; ".join(parts)

    def seconds_left(self, now: float) -> float | None:
        starts = [t.first_start for t in self.workers.values() if t.first_start]
        if not self.written or not starts:
            return None
        rate = self.written / max(now - min(starts), 1e-6)
        return (len(self.frames) - len(self.done)) / rate

    def tick(self, force: bool = False) -> None:
        """Shows the status: redrawn in place on a terminal, else a line every few seconds."""
        if self.quiet:
            return
        now = time.time()
        if self.terminal:
            self.stream.write("\r\033[Kclay farm: " + self.status())
            self.stream.flush()
            self._status_shown = True
        elif force or now - self._last_line >= LINE_INTERVAL:
            print(f"clay farm: {self.status()}", file=self.stream, flush=True)
            self._last_line = now

    def _clear(self) -> None:
        if self._status_shown:
            self.stream.write("\r\033[K")
            self._status_shown = False

    def summary(self, outcome: str) -> None:
        """The closing lines: frames, seconds, frames a second per worker, retries."""
        self._clear()
        seconds = time.time() - self.start
        n = len(self.workers)
        head = (f"{outcome} {len(self.done)}/{len(self.frames)} frames ({self.written} "
                f"written, {self.skipped} skipped) in {seconds:.1f} s on {n} worker"
                f"{'s' * (n != 1)}, {self.written / seconds if seconds > 0 else 0:.2f} "
                f"frames/s; {len(self.retries)} "
                f"retr{'ies' if len(self.retries) != 1 else 'y'}")
        print(f"clay farm: {head}", file=self.stream)
        for w, t in sorted(self.workers.items()):
            print(f"clay farm:   {w}: {t.chunks} chunk{'s' * (t.chunks != 1)}, {t.written} "
                  f"frames written, busy {t.busy:.1f} s, {t.rate(time.time()):.2f} frames/s",
                  file=self.stream)
        for r in self.retries:
            print(f"clay farm:   retried: {r}", file=self.stream)
        self.stream.flush()
