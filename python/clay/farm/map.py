# SPDX-License-Identifier: Apache-2.0
"""``clay farm map``: any frame command run over chunks of a frame range, one Dask task a
chunk: `clay farm map --frames 1-240 --chunk 10 -- clay mesh out/d.####.vdb --frames {frames}
-o out/d.####.ply`. Each chunk's command is COMMAND with the chunk's range put in place of
the placeholders (clay.farm.chunks.PLACEHOLDERS); a first word `clay` is the workers' clay
binary. With --outputs naming the files the command writes, a rerun only runs the frames
whose file is missing."""

from __future__ import annotations

import argparse
import os

from ..errors import UsageError
from .chunks import PLACEHOLDERS, has_placeholder, parse_range, substitute
from .outputs import Outputs
from .plan import Plan

#: Who says the errors of this module: what the user ran.
PROGRAM = "clay farm map"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--frames", required=True, metavar="A-B",
                   help="The frames to cover, split into chunks")
    p.add_argument("--outputs", metavar="PATTERN",
                   help="The files COMMAND writes, one per frame numbered as --frames "
                        "(out/dancer.####.ply): frames whose file exists are not run again "
                        "(resume), and a lost worker's unfinished temporaries are removed")
    p.add_argument("command", nargs=argparse.REMAINDER, metavar="-- COMMAND ...",
                   help="The command for one chunk, after `--`, with "
                        + ", ".join(f"{k} ({v})" for k, v in PLACEHOLDERS.items())
                        + " replaced per chunk; a first word `clay` runs the workers' clay "
                          "(--clay). Runs in the current directory's path on the workers")


def plan(args: argparse.Namespace, clay: str) -> Plan:
    words = list(args.command)
    if words and words[0] == "--":
        words = words[1:]
    if not words:
        raise UsageError("no COMMAND: give it after `--`, e.g. -- clay mesh IN.####.vdb "
                         "--frames {frames} -o OUT.####.ply", program=PROGRAM)
    if not has_placeholder(words):
        raise UsageError("COMMAND has no placeholder: put {frames} (or {first} and {last}) "
                         "where the chunk's frames go, or every chunk would run the whole "
                         "range", program=PROGRAM)
    if words[0] == "clay":
        words[0] = clay
    outputs = Outputs(os.path.abspath(args.outputs), "--outputs") if args.outputs else None
    # --outputs are numbered as --frames: a frame's file number is the frame.
    return Plan(parse_range(args.frames), outputs, lambda frame: frame,
                lambda chunk: substitute(words, chunk), words[0])
