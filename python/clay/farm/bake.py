# SPDX-License-Identifier: Apache-2.0
"""``clay farm bake``: a `clay bake` split into chunks of frames, one Dask task each.

An animation (--anim) is simulated once, first, on this machine, into a motion cache beside
the output (the flesh physics is sequential and cheap); every chunk then runs
`clay bake MODEL --motion CACHE --frames A-B --skip-existing ...` with the user's other
bake options, so each chunk starts with a full sample and updates incrementally after it,
and its frames equal those of one plain bake. --usd writes the stage once, after the last
chunk. The bake's own options are taken from clay's option table, so a new `clay bake`
option is a `clay farm bake` option with nothing to edit."""

from __future__ import annotations

import argparse
import json
import os
import subprocess
from typing import Any

from .. import _command_specs, _core
from .._core import EXIT_STATUS
from ..errors import Error, UsageError
from .chunks import Chunk, parse_range
from .outputs import Outputs
from .plan import Plan

#: Who says the errors of this module: what the user ran.
PROGRAM = "clay farm bake"

#: clay bake options that clay farm bake sets or handles itself; the others pass through.
OWN_OPTIONS = {"model", "anim", "set", "knob", "motion", "frames", "voxel", "output",
               "skip_existing", "usd", "quiet"}


def bake_spec() -> _command_specs.Command:
    return _command_specs.load(_core.commands())["bake"]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("model", metavar="MODEL", help="Modelling script (.model)")
    source = p.add_mutually_exclusive_group(required=True)
    source.add_argument("--anim", metavar="ANIM",
                        help="Animation script (.anim): simulated once, first, on this machine "
                             "by `clay animate` into the motion cache MOTION-DIR/STEM.motion."
                             "jsonl beside the output (the pattern's directory and name), which "
                             "every chunk bakes from")
    source.add_argument("--motion", metavar="CACHE",
                        help="Motion cache (clay animate's JSON Lines) to bake from")
    p.add_argument("--set", action="append", default=[], metavar="STATEMENT",
                   help="As clay bake: override a parameter of the animation script "
                        "(repeatable; with --anim)")
    p.add_argument("--knob", action="append", default=[], metavar="NAME=K",
                   help="As clay bake: set a knob (repeatable; with --anim)")
    p.add_argument("--frames", metavar="A-B",
                   help="Frames to bake (default: every frame of the cache, or the animation "
                        "script's frames)")
    p.add_argument("--voxel", required=True, metavar="V", help="Voxel size in world units")
    p.add_argument("-o", "--output", required=True, metavar="PATTERN",
                   help="Output pattern as clay bake takes it (out/dancer.####.vdb), on storage "
                        "every worker can write under the same path")
    p.add_argument("--usd", metavar="STAGE",
                   help="Also write a USD stage (.usda, .usdc, .usd) of every frame, once, "
                        "after the last chunk (as clay usd PATTERN -o STAGE)")
    bake = p.add_argument_group("clay bake options, passed to every chunk (clay bake --help)")
    for o in bake_spec().keywords.values():
        if o.name in OWN_OPTIONS:
            continue
        kwargs: dict[str, Any] = {"dest": o.name, "help": o.description
                  + (f" (clay bake's default {o.default})" if o.default else "")}
        if o.flag:
            kwargs["action"] = "store_true"
        else:
            kwargs["metavar"] = (o.type_name.split(":")[0] or "VALUE").split()[0]
            kwargs["action"] = "append" if o.multiple else "store"
        bake.add_argument(*o.flags, **kwargs)


def passed_options(args: argparse.Namespace) -> list[str]:
    """The passed-through clay bake options as words, in clay bake's own spelling."""
    words: list[str] = []
    for o in bake_spec().keywords.values():
        value = getattr(args, o.name, None)
        if o.name in OWN_OPTIONS or value in (None, False, []):
            continue
        if o.flag:
            words.append(o.cli_name)
        else:
            for v in value if o.multiple else [value]:
                words += [o.cli_name, str(v)]
    return words


def plan(args: argparse.Namespace, clay: str, local_clay: str) -> Plan:
    """Checks the options and prepares the job. `clay` is the binary the workers run,
    `local_clay` this machine's (which simulates the animation)."""
    if (args.set or args.knob) and not args.anim:
        raise UsageError("--set and --knob change an animation script's parameters: give "
                         "--anim", program=PROGRAM)
    if args.usd:
        from ..stage import STAGE_EXTENSIONS

        if not args.usd.endswith(STAGE_EXTENSIONS):
            raise UsageError(f"--usd {args.usd}: expected a .usda, .usdc or .usd file",
                             program=PROGRAM)
    model = os.path.abspath(args.model)
    pattern = os.path.abspath(args.output)
    outputs = Outputs(pattern)
    offset = int(getattr(args, "frame_offset", None) or 0)
    cache = os.path.abspath(args.motion) if args.motion else motion_cache_for(pattern)
    frames = parse_range(args.frames) if args.frames else None

    def file_number(animation_frame: int) -> int:
        return _core.file_number(animation_frame, offset)

    # Without --frames, the cache's frames, read below once it is there.
    result = Plan(frames or Chunk(0, 0), outputs, file_number, lambda chunk: [], clay)

    def simulate() -> None:
        result.notes.append(animate(local_clay, model, os.path.abspath(args.anim), cache,
                                    args.set, args.knob))
        check_within(frames, cache_frames(cache), cache)

    if frames is None:
        if args.anim:
            simulate()
        result.frames = cache_frames(cache)
    elif args.anim:
        result.prepare = simulate
    else:
        result.prepare = lambda: check_within(frames, cache_frames(cache), cache)

    def command_for(chunk: Chunk) -> list[str]:
        return [clay, "bake", model, "--motion", cache, "--frames", chunk.frames,
                "--voxel", str(args.voxel), "-o", pattern, "--skip-existing",
                *passed_options(args)]

    result.command_for = command_for
    if args.usd:
        usd = os.path.abspath(args.usd)

        def write_usd() -> str:
            from ..stage import write_stage

            return write_stage(pattern, usd).describe()

        result.finish = write_usd
    return result


def motion_cache_for(pattern: str) -> str:
    """Where --anim's motion cache goes: beside the frames, named by the pattern's stem
    (out/dancer.####.vdb -> out/dancer.motion.jsonl)."""
    from ..stage import pattern_stem

    return os.path.join(os.path.dirname(pattern), f"{pattern_stem(pattern)}.motion.jsonl")


def animate(clay: str, model: str, anim: str, cache: str, sets: list[str],
            knobs: list[str]) -> str:
    """Runs `clay animate` over all the script's frames into `cache` (written whole,
    replacing an older one); returns its summary line. All of them, whatever --frames says,
    because a plain `clay bake --anim` takes each frame's velocity from its neighbours in the
    whole script: a chunk's first and last frames need theirs. Raises clay.Error with clay's
    message and exit status on failure."""
    command = [clay, "animate", model, anim, "-o", cache, "-q"]
    for s in sets:
        command += ["--set", s]
    for k in knobs:
        command += ["--knob", k]
    os.makedirs(os.path.dirname(cache), exist_ok=True)
    try:
        done = subprocess.run(command, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                              stderr=subprocess.PIPE, text=True)
    except OSError as e:
        raise Error(f"cannot run {clay}: {e.strerror}", exit_code=EXIT_STATUS["io"],
                    program="clay farm") from None
    if done.returncode != 0:
        raise Error(done.stderr.rstrip(), exit_code=done.returncode)
    lines = done.stderr.strip().splitlines()
    return f"simulated once into {cache}: " + (lines[-1] if lines else "done")


def check_within(frames: Chunk | None, cached: Chunk, cache: str) -> None:
    if frames is not None and not (cached.first <= frames.first and frames.last <= cached.last):
        raise UsageError(f"--frames {frames.frames}: past the frames of {cache} "
                         f"({cached.frames})", program=PROGRAM)


def cache_frames(cache: str) -> Chunk:
    """The first and last animation frame of a motion cache (its frame lines are
    consecutive)."""
    first: int | None = None
    last: int | None = None
    try:
        with open(cache, encoding="utf-8") as f:
            next(f, None)  # the header
            for line in f:
                if line.strip():
                    animation_frame: int = json.loads(line)["frame"]
                    first = animation_frame if first is None else first
                    last = animation_frame
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise Error(f"{cache}: cannot read the motion cache's frames: {e}",
                    exit_code=EXIT_STATUS["io" if isinstance(e, OSError) else "input"],
                    program=PROGRAM) from None
    if first is None or last is None:
        raise Error(f"{cache}: the motion cache has no frames", exit_code=EXIT_STATUS["input"],
                    program=PROGRAM)
    return Chunk(first, last)
