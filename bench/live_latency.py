#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The live authoring loop's latency (issue 27): `clay view --watch` on a copy of the Dancer,
its script edited as a person would, each save timed to the window that shows it.

For each kind of edit, REPEAT saves: the wall-clock time just before the save is written,
and the time the viewer's render window reports the updated frame drawn (a VTK EndEvent
callback after the update: "...; drawn at T"). Kinds:
  radius     one primitive's radius (the left hand's first point, 2 <-> 2.4)
  component  a whole component moved (every point of the left upper arm, x +-0.5)
  structural a new object added and removed (the component list changes: a resample)
and the fresh load: process start to the first frame drawn, the same window and voxel.

With --anim, the Dancer's jump with hair (examples/dancer-jump-hair.anim) shown at its last
frame, 30, and the animation script edited instead:
  late       the torso's turn of frame 22 (plane torso 20 <-> 25 degrees)
  early      the knees' bend of frames 2-6 (translate waist -1 <-> -1.2)
  parameter  the flesh's damping (a line `damping 0.55` added and removed)
each save simulating the frames from the first one it can change up to 30.

Run under a display:  xvfb-run -a python3 bench/live_latency.py [--voxel 0.05] [--repeat 5]
[--anim] (CLAY: the binary, default build/cli/clay). Prints one line per save and a summary.
"""
import argparse
import os
import queue
import re
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CLAY = os.environ.get("CLAY", os.path.join(ROOT, "build", "cli", "clay"))

BALL = """object Ball colour Red
component ball r (0,0,0)
  point (0,0,0) POV 3 1.2
  blend SUM
anchor ball (16,0,0)
end
"""


def radius_edit(text, k):
    old, new = ("POV 2 1.2", "POV 2.4 1.2") if k % 2 == 0 else ("POV 2.4 1.2", "POV 2 1.2")
    head, hand = text.split("component l_hand", 1)
    return head + "component l_hand" + hand.replace(old, new, 1)


def component_edit(text, k):
    head, arm = text.split("component l_upper_arm", 1)
    arm, tail = arm.split("component", 1)
    dx = 0.5 if k % 2 == 0 else -0.5

    def shift(m):
        return f"point ({float(m[1]) + dx:g},{m[2]},{m[3]})"

    arm = re.sub(r"point \(([-\d.]+),([-\d.]+),([-\d.]+)\)", shift, arm)
    return head + "component l_upper_arm" + arm + "component" + tail


def structural_edit(text, k):
    return text + BALL if k % 2 == 0 else text.replace(BALL, "")


def toggle(old, new):
    """An edit that replaces `old` by `new` on even saves and back on odd ones."""
    return lambda text, k: text.replace(old, new, 1) if k % 2 == 0 else text.replace(new, old, 1)


ANIM_EDITS = [("late", toggle("plane torso (20,45)", "plane torso (25,45)")),
              ("early", toggle("translate waist (0,-1,0)", "translate waist (0,-1.2,0)")),
              ("parameter", toggle("substeps 100\n", "substeps 100\ndamping 0.55\n"))]


class Viewer:
    def __init__(self, model, voxel, saves, extra):
        self.lines = queue.Queue()
        self.started = time.time()
        self.proc = subprocess.Popen(
            [CLAY, "view", model, "--watch", "--voxel", str(voxel), "--size", "1280x800",
             "--exit-after-updates", str(saves), *extra],
            stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True)
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stderr:
            self.lines.put(line.rstrip("\n"))
        self.lines.put(None)

    def drawn(self, timeout=600):
        """The next "drawn at T" line: (T, the line)."""
        while True:
            line = self.lines.get(timeout=timeout)
            if line is None:
                sys.exit("clay view ended early")
            if "error" in line and "drawn" not in line:
                print(line, file=sys.stderr)
            m = re.search(r"drawn at ([\d.]+)", line)
            if m:
                return float(m[1]), line


def summary(name, values):
    ms = sorted(1e3 * v for v in values)
    median = ms[len(ms) // 2]
    return f"{name:<11} {len(ms)} saves: {ms[0]:.0f}-{ms[-1]:.0f} ms (median {median:.0f})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--voxel", type=float, default=0.05)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--anim", action="store_true",
                    help="edit the jump with hair's animation script, at its frame 30")
    args = ap.parse_args()
    edits = [("radius", radius_edit), ("component", component_edit),
             ("structural", structural_edit)]
    with tempfile.TemporaryDirectory() as tmp:
        def copy(name):
            with open(os.path.join(ROOT, "examples", name)) as f:
                text = f.read()
            with open(os.path.join(tmp, name), "w") as f:
                f.write(text)
            return os.path.join(tmp, name), text

        model, text = copy("dancer.model")
        edited, args_extra = model, []
        if args.anim:  # the animation script is the one edited, at its last frame
            edits = ANIM_EDITS
            edited, text = copy("dancer-jump-hair.anim")
            args_extra = ["--anim", edited, "--keys", "End"]
        viewer = Viewer(model, args.voxel, len(edits) * args.repeat, args_extra)
        first, _ = viewer.drawn()
        fresh = first - viewer.started
        if args.anim:
            time.sleep(5)  # the End key's frame 30 simulated and drawn before the first save
        print(f"fresh load: {1e3 * fresh:.0f} ms (process start to the first frame drawn)")
        times = {}
        for name, edit in edits:
            for k in range(args.repeat):
                time.sleep(0.5)  # the window idle, as between a person's saves
                text = edit(text, k)
                saved = time.time()
                with open(edited, "w") as f:
                    f.write(text)
                drawn, line = viewer.drawn()
                times.setdefault(name, []).append(drawn - saved)
                print(f"{name:<11} {1e3 * (drawn - saved):6.0f} ms  {line.split(': ', 1)[-1]}")
        viewer.proc.wait(timeout=120)
    print(f"voxel {args.voxel}, load {os.getloadavg()[0]:.2f}")
    print(f"fresh load  {1e3 * fresh:.0f} ms")
    for name, values in times.items():
        print(summary(name, values))


if __name__ == "__main__":
    main()
