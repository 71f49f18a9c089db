# SPDX-License-Identifier: Apache-2.0
"""A prepared ``clay farm`` job, as clay.farm.bake and clay.farm.map make it and
clay.farm.cli runs it."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from .chunks import Chunk
from .outputs import Outputs


def _nothing() -> None:
    return None


@dataclass
class Plan:
    """A prepared job: every frame, where its file goes, each chunk's command, and what runs
    once the chunks are done. `frames` are the frames of the command's --frames (a bake's
    animation frames); `file_number` gives the number of each one's file, which the files'
    names and clay's `frame N:` progress lines carry."""

    frames: Chunk
    outputs: Outputs | None
    file_number: Callable[[int], int]     # a frame of `frames` -> its file's number
    command_for: Callable[[Chunk], list[str]]
    program: str                          # what every worker must be able to run
    notes: list[str] = field(default_factory=list)
    prepare: Callable[[], None] = _nothing           # before any chunk, when one must run
    finish: Callable[[], str | None] = _nothing      # after all chunks
