#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Writes examples/dancer-sway.motion.jsonl, a small motion cache (docs/motion-cache.md).

Five frames of the Dancer (examples/dancer.model) swinging both arms out and back in the
xy-plane, up to 8 degrees, each arm pivoting about its shoulder joint. Frame 1 is the rest
pose. The world primitives below are those of `clay info examples/dancer.model --json`;
the script reads nothing, so its output is the same on every machine.

usage: make-example-motion.py [OUTPUT]   (default: examples/dancer-sway.motion.jsonl)
"""
import json
import math
import os
import sys

# The Dancer at rest, in world coordinates: component -> [((x, y, z), R, s), ...].
REST = [
    ("head", [((-1.5, 16.5, 0), 5, 1.2), ((1.5, 16.5, 0), 5, 1.2), ((0, 12.5, 0), 5, 1.2)]),
    ("neck", [((0, 8.5, 0), 3, 1.2)]),
    ("torso", [((0, 6.5, 0), 5, 1.2), ((-4, 6.5, 0), 5, 1.2), ((4, 6.5, 0), 5, 1.2),
               ((0, 2, 0), 4, 1.2), ((-2, 2, 0), 4, 1.2), ((2, 2, 0), 4, 1.2),
               ((0, 0, 0), 3, 1.2), ((-2, 3.5, -2.5), 2.5, 1.2), ((2, 3.5, -2.5), 2.5, 1.2)]),
    ("pelvis", [((0, -3, 0), 5, 1.2), ((-1.5, -7.5, 0), 3, 1.2), ((-1.5, -6.5, 0), 3, 1.2),
                ((1.5, -7.5, 0), 3, 1.2), ((1.5, -6.5, 0), 3, 1.2), ((-2.5, -6, 1), 4, 1.2),
                ((2.5, -6, 1), 4, 1.2)]),
    ("l_upper_arm", [((-6, 4.5, 0), 4, 1.2), ((-6.5, 1, 0), 4, 1.2), ((-7, -1, 0), 3, 1.2)]),
    ("l_forearm", [((-7, -3, 0), 3, 1.2), ((-7, -5, 0), 2.5, 1.2), ((-6.5, -6, 0), 1.5, 1.2)]),
    ("l_hand", [((-6.5, -8, 0), 2, 1.2), ((-6, -9.5, 0), 1.5, 1.2)]),
    ("r_upper_arm", [((6, 4.5, 0), 4, 1.2), ((6.5, 1, 0), 4, 1.2), ((7, -1, 0), 3, 1.2)]),
    ("r_forearm", [((7, -3, 0), 3, 1.2), ((7, -5, 0), 2.5, 1.2), ((6.5, -6, 0), 1.5, 1.2)]),
    ("r_hand", [((6.5, -8, 0), 2, 1.2), ((6, -9.5, 0), 1.5, 1.2)]),
    ("l_thigh", [((-3, -8, 0), 5, 1.2), ((-3, -10, 0), 4, 1.2), ((-3, -12.5, 0), 4, 1.2),
                 ((-3, -15.5, 0), 3, 1.2)]),
    ("l_lower_leg", [((-3, -16, 0), 4, 1.2), ((-3, -19.5, 0), 4, 1.2), ((-3, -22.5, 0), 3, 1.2)]),
    ("l_foot", [((-3, -23.5, -1), 2, 1.2), ((-3, -23.5, -3), 2, 1.2), ((-3, -23.5, -4), 1.5, 1.2)]),
    ("r_thigh", [((3, -8, 0), 5, 1.2), ((3, -10, 0), 4, 1.2), ((3, -12.5, 0), 4, 1.2),
                 ((3, -15.5, 0), 3, 1.2)]),
    ("r_lower_leg", [((3, -16, 0), 4, 1.2), ((3, -19.5, 0), 4, 1.2), ((3, -22.5, 0), 3, 1.2)]),
    ("r_foot", [((3, -23.5, -1), 2, 1.2), ((3, -23.5, -3), 2, 1.2), ((3, -23.5, -4), 1.5, 1.2)]),
    ("top_spine", [((0, 10.5, 0), 1.5, 1)]),
    ("low_neck#1", [((0, 6.5, 0), 1, 1)]),
    ("low_neck#2", [((-6, 7, 0), 1, 1)]),
    ("low_neck#3", [((6, 7, 0), 1, 1)]),
    ("waist", [((0, 0, 0), 1, 1)]),
    ("l_elbow", [((-6, -1.5, 0), 1, 1)]),
    ("l_wrist", [((-6, -7, 0), 1, 1)]),
    ("r_elbow", [((6, -1.5, 0), 1, 1)]),
    ("r_wrist", [((6, -7, 0), 1, 1)]),
    ("l_knee", [((-3, -16.5, 0), 1, 1)]),
    ("l_ankle", [((-3, -23.5, 0), 1, 1)]),
    ("groin#1", [((-3, -7.5, 0), 1, 1)]),
    ("groin#2", [((3, -7.5, 0), 1, 1)]),
    ("r_knee", [((3, -16.5, 0), 1, 1)]),
    ("r_ankle", [((3, -23.5, 0), 1, 1)]),
]

# Each arm turns about its shoulder (the low_neck instance joining it to the torso); a
# positive angle swings it away from the body.
ARMS = [
    ((-6, 7), -1, ["l_upper_arm", "l_elbow", "l_forearm", "l_wrist", "l_hand"]),
    ((6, 7), 1, ["r_upper_arm", "r_elbow", "r_forearm", "r_wrist", "r_hand"]),
]
ANGLES = [0, 4, 8, 4, 0]  # degrees, frames 1..5


def rotate(point, pivot, degrees):
    a = math.radians(degrees)
    dx, dy = point[0] - pivot[0], point[1] - pivot[1]
    x = pivot[0] + dx * math.cos(a) - dy * math.sin(a)
    y = pivot[1] + dx * math.sin(a) + dy * math.cos(a)
    # Rounded so the file is short and the same whatever the platform's last bit.
    return [round(x, 6) + 0.0, round(y, 6) + 0.0, point[2]]


def frame(number, angle, moved):
    turn = {}
    for pivot, side, names in ARMS:
        for name in names:
            turn[name] = (pivot, side * angle)
    prims = []
    for name, rest in REST:
        for index, (center, radius, strength) in enumerate(rest):
            c = list(center)
            if name in turn:
                c = rotate(center, *turn[name])
            prims.append({"component": "Dancer/" + name, "index": index, "center": c,
                          "radius": radius, "strength": strength})
    line = {"frame": number, "primitives": prims}
    if moved:
        line["changed"] = [["Dancer/" + name, i] for name, rest in REST if name in turn
                           for i in range(len(rest))]
    return line


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        root, "examples", "dancer-sway.motion.jsonl")
    lines = [{"model": "examples/dancer.model", "iso": 0.8}]
    for k, angle in enumerate(ANGLES):
        lines.append(frame(k + 1, angle, k > 0))
    with open(out, "w", encoding="ascii", newline="\n") as f:
        for line in lines:
            f.write(json.dumps(line) + "\n")


if __name__ == "__main__":
    main()
