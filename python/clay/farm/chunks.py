# SPDX-License-Identifier: Apache-2.0
"""Frame ranges for ``clay farm``: the range given on the command line, its split into
chunks (one Dask task each) and the placeholders that put a chunk's range into a command.

A chunk is a run of consecutive frames. A bake chunk starts with a full sample and updates
each later frame incrementally, so longer chunks waste less on start-up and shorter ones
spread further over workers (docs/farm.md measures the trade-off)."""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..errors import UsageError

#: Who says the errors of this module: what the user ran.
PROGRAM = "clay farm"

#: The most frames a chunk has when --chunk is not given; docs/farm.md "Chunk size"
#: measures why.
MAX_CHUNK = 8

#: What `clay farm map` replaces in each word of COMMAND, per chunk.
PLACEHOLDERS = {
    "{frames}": "the chunk's range A-B (for --frames)",
    "{first}": "its first frame A",
    "{last}": "its last frame B",
}

_RANGE = re.compile(r"^\s*(\d+)\s*(?:-\s*(\d+)\s*)?$")


@dataclass(frozen=True, order=True)
class Chunk:
    """Frames first..last inclusive, as a command's --frames takes them (for `clay bake`,
    the animation's frames; their files' numbers are clay.farm.plan.Plan.file_number's)."""

    first: int
    last: int

    @property
    def frames(self) -> str:
        return f"{self.first}-{self.last}"

    @property
    def count(self) -> int:
        return self.last - self.first + 1

    def numbers(self) -> range:
        """Every frame of the chunk, ascending."""
        return range(self.first, self.last + 1)


def parse_range(text: str, option: str = "--frames") -> Chunk:
    """`A-B` or `N` (frame numbers ≥ 0) as a Chunk; UsageError otherwise."""
    m = _RANGE.match(text)
    if not m:
        raise UsageError(f"{option} {text}: expected a frame range A-B or a frame N",
                         program=PROGRAM)
    first = int(m.group(1))
    last = int(m.group(2)) if m.group(2) is not None else first
    if last < first:
        raise UsageError(f"{option} {text}: the range is empty ({last} < {first})",
                         program=PROGRAM)
    return Chunk(first, last)


def split(frames: Chunk, size: int) -> list[Chunk]:
    """The consecutive chunks of at most `size` frames (size ≥ 1) that cover `frames`."""
    if size < 1:
        raise UsageError(f"--chunk {size}: expected at least 1 frame a chunk", program=PROGRAM)
    return [Chunk(a, min(a + size - 1, frames.last))
            for a in range(frames.first, frames.last + 1, size)]


def default_chunk(frames: int, slots: int, most: int = MAX_CHUNK) -> int:
    """The chunk size for `frames` frames over `slots` worker threads: at most `most`
    frames, in the fewest rounds of chunks that keep every slot busy to the end (500 frames,
    50 slots: 2 rounds of chunks of 5, not 63 chunks of 8 with a last round on 13)."""
    rounds = -(-frames // (max(1, slots) * most))
    return max(1, -(-frames // (max(1, slots) * rounds)))


def has_placeholder(words: list[str]) -> bool:
    return any(p in w for w in words for p in PLACEHOLDERS)


def substitute(words: list[str], chunk: Chunk) -> list[str]:
    """`words` with every placeholder replaced by the chunk's value."""
    values = {"{frames}": chunk.frames, "{first}": str(chunk.first), "{last}": str(chunk.last)}
    out = []
    for w in words:
        for p, v in values.items():
            w = w.replace(p, v)
        out.append(w)
    return out
