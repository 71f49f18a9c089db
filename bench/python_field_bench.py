# SPDX-License-Identifier: Apache-2.0
"""Evaluation throughput of clay.Scene.field (in-process, NumPy in and out, TBB over the
points, no GIL) against `clay field --points` (the command line: parse a text file, print
17-digit text or JSON) on the Dancer. Prints a Markdown table; docs/benchmarks/python.md
has the figures and the machine.

    .venv/bin/python bench/python_field_bench.py [--repeat 5] [--points 1000000] [--quick]
"""

import argparse
import os
import subprocess
import tempfile
import time

import numpy as np

import clay

SRC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
MODEL = os.path.join(SRC, "examples", "dancer.model")
CLAY = os.environ.get("CLAY", os.path.join(SRC, "build", "cli", "clay"))


def best_and_worst(run, repeat):
    """(best, worst) wall seconds and the best CPU seconds of this process (0 for the
    command line, which runs in a child)."""
    times, cpu = [], []
    for _ in range(repeat):
        start, start_cpu = time.perf_counter(), time.process_time()
        run()
        times.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    return min(times), max(times), min(cpu)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--cli-points", type=int, default=100_000)
    parser.add_argument("--quick", action="store_true", help="a smoke run (CTest)")
    args = parser.parse_args()
    if args.quick:
        args.repeat, args.points, args.cli_points = 1, 20_000, 2_000

    scene = clay.load_model(MODEL)
    lo, hi = scene.bounds
    rng = np.random.default_rng(20240611)
    points = lo + (hi - lo) * rng.random((args.points, 3))
    cli_points = points[: args.cli_points]
    rows = []

    def add(case, n, seconds):
        best, worst, cpu = seconds
        per_cpu = f"{n / cpu / 1e6:.3g}" if cpu > 0.01 * best else "-"
        rows.append(f"| {case} | {n:,} | {best:.3f}-{worst:.3f} | "
                    f"{n / worst / 1e6:.3g}-{n / best / 1e6:.3g} | {per_cpu} |")

    # Each rule's field (its spatial index) is built on first use: outside the timing.
    scene.field(points[:1000])
    scene.field(points[:1000], blending="naive")
    add("Scene.field (value, component, gradient)", args.points,
        best_and_worst(lambda: scene.field(points), args.repeat))
    add("Scene.field, naive blending", args.points,
        best_and_worst(lambda: scene.field(points, blending="naive"), args.repeat))
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "points.txt")
        with open(path, "w") as f:
            f.writelines(f"{x!r} {y!r} {z!r}\n" for x, y, z in cli_points)
        for form in ([], ["--json"]):
            def run():
                subprocess.run([CLAY, "field", MODEL, "--points", path, *form], check=True,
                               stdout=subprocess.DEVNULL)
            add(f"clay field --points{' --json' if form else ''} (process, parse, print)",
                args.cli_points, best_and_worst(run, args.repeat))
    print(f"Dancer ({len(scene.components)} components, {len(scene.primitives)} primitives), "
          f"points uniform in its bounds, {args.repeat} runs, {os.cpu_count()} CPUs\n")
    print("| case | points | wall seconds (best-worst) | Mevals/s (wall) | Mevals per CPU s |")
    print("|---|---:|---:|---:|---:|")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
