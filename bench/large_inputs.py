#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Generates the large inputs of docs/benchmarks/large-inputs.md into a directory:

  one-component-100k.model  one component of 100,000 point primitives (a 100 x 1000 sheet)
  one-component-65k.model   the largest component the grid sampler takes: 65,535 primitives
  objects-10k.model         10,000 objects of 10 point primitives each (a 100 x 100 grid)
  chain-5000.model          a chain of 5,000 links of 19 points, joined by 4,999 one-point
                            joints (99,999 primitives)

Usage: bench/large_inputs.py DIR
"""
import os
import sys


def sheet(f, count, columns, spacing, radius):
    for k in range(count):
        x, y = (k % columns) * spacing, (k // columns) * spacing
        f.write(f"    point ({x:g},{y:g},0) POV {radius:g} 1\n")


def one_component(path, count=100_000):
    with open(path, "w") as f:
        f.write("iso 0.5\nobject Sheet\n  component sheet\n")
        sheet(f, count, 1000, 0.5, 0.6)
        f.write("  anchor sheet (0,0,0)\nend\n")


def objects(path):
    with open(path, "w") as f:
        f.write("iso 0.5\n")
        for k in range(10_000):
            x, y = (k % 100) * 6.0, (k // 100) * 6.0
            f.write(f"object O{k}\n  component c\n")
            for p in range(10):
                f.write(f"    point ({0.4 * p:g},0,0) POV 0.8 1\n")
            f.write(f"  anchor c ({x:g},{y:g},0)\nend\n")


def chain(path, links=5000):
    with open(path, "w") as f:
        f.write("iso 0.5\nobject Chain\n")
        for k in range(links):
            f.write(f"  component link{k}\n")
            for p in range(19):
                f.write(f"    point ({0.2 * p:g},0,0) POV 0.5 1\n")
        for k in range(links - 1):
            f.write(f"  component joint{k}\n    point (0,0,0) POV 0.5 1\n")
        for k in range(links - 1):
            f.write(f"  joint joint{k} between link{k} (3.8,0,0) link{k + 1} (0,0,0)\n")
        f.write("  anchor link0 (0,0,0)\nend\n")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    one_component(os.path.join(out, "one-component-100k.model"))
    one_component(os.path.join(out, "one-component-65k.model"), 65_535)
    objects(os.path.join(out, "objects-10k.model"))
    chain(os.path.join(out, "chain-5000.model"))


if __name__ == "__main__":
    main()
