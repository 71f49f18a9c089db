# SPDX-License-Identifier: Apache-2.0
"""``clay-farm``, run by ``clay farm`` (an external subcommand, git-style): clay's frame
work as chunks on a Dask cluster (docs/farm.md). `clay farm bake` splits a bake; `clay farm
map` runs any frame command over chunks. Both share the cluster, fault, resume and progress
rules of clay.farm.job."""

from __future__ import annotations

import argparse
import os
import shutil
import signal
import sys
from types import FrameType
from typing import TYPE_CHECKING

from .._console import run_guarded
from .._core import EXIT_STATUS
from ..errors import Error, UsageError
from . import bake as farm_bake
from . import map as farm_map
from .chunks import MAX_CHUNK, Chunk, default_chunk, split
from .plan import Plan
from .progress import Progress

if TYPE_CHECKING:
    from .job import JobResult

#: Who says the errors of this module: what the user ran.
PROGRAM = "clay farm"

DESCRIPTION = (
    "Run clay's frame work as chunks of frames on a Dask cluster (the distributed scheduler): "
    "an existing one (--scheduler, e.g. `dask scheduler` and `dask worker` on a studio's "
    "machines, or SLURM/PBS/Kubernetes through dask-jobqueue or dask-kubernetes), or a local "
    "cluster of --workers processes on this machine. Every chunk is one Dask task running a "
    "clay command on a worker; frames are written whole, a chunk whose worker is lost is run "
    "again elsewhere, an input error stops the job at once, Ctrl-C cancels it, and running "
    "the same command again resumes. Input and output files must be on storage every worker "
    "sees under the same path (docs/farm.md).")

EPILOG = ("Exit status: 0 success; 1 invalid input (clay's message says file:line:column); "
          "2 bad command line; 3 a file, the scheduler or clay on a worker could not be "
          "reached; 4 refused, over a size limit; 70 internal error; 130 interrupted.")


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="clay farm", description=DESCRIPTION, epilog=EPILOG)
    verbs = p.add_subparsers(dest="verb", required=True, metavar="{bake,map}")
    bake = verbs.add_parser(
        "bake", help="clay bake in chunks on the cluster", epilog=EPILOG,
        description="Bake an animation's frames as clay bake does, in chunks of --chunk "
                    "frames, one Dask task each. With --anim the animation is simulated once, "
                    "first, into a motion cache beside the output; every chunk runs `clay "
                    "bake MODEL --motion CACHE --frames A-B --skip-existing` with the other "
                    "options, so the frames equal one plain clay bake's, bit for bit.")
    farm_bake.add_arguments(bake)
    add_cluster_arguments(bake)
    map_ = verbs.add_parser(
        "map", help="any frame command over chunks of frames on the cluster", epilog=EPILOG,
        description="Run a frame command (clay mesh, render, tet, slice, volume, ...) over "
                    "chunks of --frames, one Dask task each, with the chunk's range put "
                    "in place of {frames} (A-B), {first} and {last} in COMMAND. Example: "
                    "clay farm map --frames 1-240 --outputs out/d.####.ply -- clay mesh "
                    "out/d.####.vdb --frames {frames} -o out/d.####.ply")
    add_cluster_arguments(map_)
    farm_map.add_arguments(map_)
    return p


def add_cluster_arguments(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("cluster and job")
    where = g.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="The Dask scheduler: an address (tcp://host:8786) or the file "
                            "`dask scheduler --scheduler-file FILE` writes (default: a local "
                            "cluster)")
    where.add_argument("--workers", type=int, metavar="K",
                       help="Without --scheduler: a local cluster of K worker processes "
                            "(default: one per core of this machine), each chunk's clay "
                            "limited to cores/K threads unless --threads says otherwise")
    g.add_argument("--chunk", type=int, metavar="N",
                   help=f"Frames per chunk (default: at most {MAX_CHUNK}, in the fewest equal "
                        "rounds over the workers' threads, e.g. 500 frames on 50 workers: "
                        "chunks of 5). Each bake chunk starts with a full sample and a clay "
                        "process: longer chunks waste less on that, shorter ones spread over "
                        "more workers (docs/farm.md measures it)")
    g.add_argument("--retries", type=int, default=3, metavar="N",
                   help="Times a chunk is run again after a failure that may pass (its worker "
                        "lost more often than the scheduler's allowed-failures, a file error, "
                        "clay killed by a signal); default 3. Input errors are never retried. "
                        "On a local cluster, also how many lost workers a chunk survives")
    g.add_argument("--clay", metavar="PATH",
                   help="The clay binary on the workers: a path, or a name looked up on each "
                        "worker's PATH (default: the clay that runs clay farm)")
    g.add_argument("-q", "--quiet", action="store_true",
                   help="No status lines or per-chunk lines (errors, retries and the summary "
                        "still)")


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    # A farm manager stops a job with SIGTERM: the same as Ctrl-C, whole frames only.
    signal.signal(signal.SIGTERM, _interrupt)
    return run_guarded(PROGRAM, lambda: run(args), say_interrupted=True)


def _interrupt(signum: int, frame: FrameType | None) -> None:
    raise KeyboardInterrupt


def run(args: argparse.Namespace) -> int:
    plan = _plan(args)
    file_numbers = [plan.file_number(f) for f in plan.frames.numbers()]
    progress = Progress(args.verb, set(file_numbers), 0, quiet=args.quiet)
    result = None
    if plan.outputs is None or plan.outputs.missing(file_numbers):
        plan.prepare()
        for note in plan.notes:
            progress.message(note)
        result = _run_on_cluster(args, plan, progress)
        if plan.outputs is not None:
            removed = plan.outputs.remove_temporaries(file_numbers)
            if removed:
                progress.message(f"removed {len(removed)} unfinished temporar"
                                 f"{'ies' if len(removed) != 1 else 'y'} left by lost workers")
    else:
        for n in file_numbers:
            progress.frame(n, True, "")
        progress.message("every frame's file exists: nothing to run", detail=True)
    return _conclude(plan, result, progress, args.verb)


def _plan(args: argparse.Namespace) -> Plan:
    local_clay = os.environ.get("CLAY_BINARY") or shutil.which("clay") or ""
    clay = args.clay or local_clay
    if not clay:
        raise UsageError("no clay binary: run it as `clay farm`, put clay on PATH or give "
                         "--clay PATH", program=PROGRAM)
    for option in ("workers", "chunk"):
        value = getattr(args, option)
        if value is not None and value < 1:
            raise UsageError(f"--{option} {value}: expected at least 1", program=PROGRAM)
    if args.verb == "bake":
        return farm_bake.plan(args, clay, local_clay or clay)
    return farm_map.plan(args, clay)


def _run_on_cluster(args: argparse.Namespace, plan: Plan, progress: Progress) -> JobResult:
    from .cluster import check_here, check_workers, connect, machine_cores, wait_for_workers
    from .job import run_job

    workers = args.workers or machine_cores()
    if args.verb == "bake" and args.scheduler is None and getattr(args, "threads", None) is None:
        args.threads = max(1, machine_cores() // workers)
    with connect(args.scheduler, workers, args.retries) as (client, where):
        joined = wait_for_workers(client)
        versions: set[str] = set()
        if args.scheduler is None:
            problems = check_here(plan.program)
        else:
            problems, versions = check_workers(client, plan.program)
        if problems:
            raise Error(f"{len(problems)} worker{'s' * (len(problems) != 1)} cannot run "
                        f"{plan.program}:\n  " + "\n  ".join(problems),
                        exit_code=EXIT_STATUS["io"], program=PROGRAM)
        if len(versions) > 1:
            progress.message("warning: the workers run different clay versions: "
                             + ", ".join(sorted(versions)))
        slots = sum(w["nthreads"] for w in joined.values())
        size = args.chunk or default_chunk(plan.frames.count, slots)
        chunks = _still_to_run(plan, split(plan.frames, size), progress)
        progress.chunks = len(chunks)
        progress.message(f"{len(chunks)} chunk{'s' * (len(chunks) != 1)} of up to {size} "
                         f"frames on {where}, {len(joined)} worker{'s' * (len(joined) != 1)}",
                         detail=True)
        return run_job(client, chunks, plan.command_for, progress, args.retries, os.getcwd())


def _still_to_run(plan: Plan, chunks: list[Chunk], progress: Progress) -> list[Chunk]:
    """The chunks with frames whose files are missing, each narrowed to start at its first
    missing frame; frames with files count as skipped."""
    if plan.outputs is None:
        return chunks
    todo = []
    for chunk in chunks:
        missing = [f for f in chunk.numbers()
                   if plan.outputs.missing([plan.file_number(f)])]
        for f in chunk.numbers():
            if not missing or f < missing[0]:
                progress.frame(plan.file_number(f), True, "")
        if missing:
            todo.append(Chunk(missing[0], missing[-1]))
    return todo


def _conclude(plan: Plan, result: JobResult | None, progress: Progress, verb: str) -> int:
    if result is not None and result.interrupted:
        progress.summary("interrupted:")
        progress.message("the running chunks were cancelled; every frame written is whole; "
                         "run the same command again to resume")
        return EXIT_STATUS["interrupted"]
    if result is not None and result.failure is not None:
        f = result.failure
        progress.summary("failed:")
        print(f"clay farm: frames {f.chunk.frames} failed (the other chunks were "
              f"cancelled):\n{f.text}", file=sys.stderr)
        return f.exit_code
    progress.summary("baked" if verb == "bake" else "done:")
    stage = plan.finish()
    if stage:
        progress.message(stage)
    return 0


if __name__ == "__main__":
    sys.exit(main())
