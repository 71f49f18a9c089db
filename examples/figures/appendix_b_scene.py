"""The test scene of thesis Appendix B (Figs 3 and 5) for Clay to render: COUNT point
primitives of radius RADIUS (POV, strength 1, iso 0.5, all one component: the blob mode
of bench/appendix_b_bench.cpp) placed uniformly at random in the central [25,75]³ of the
100³ world, and an animation of FRAMES frames in which MOVED random primitives a frame
move in a random direction by a length uniform in [1, 2], as a motion cache.

  appendix_b_scene.py COUNT RADIUS MOVED FRAMES DIR   writes DIR/scene.model and
                                                      DIR/scene.motion.jsonl

The construction is the bench's; the draw is not (NumPy's generator, not the bench's
std::mt19937_64, which cannot write its scenes out), so this is a scene like the one
timed, not the same one.
"""
import json
import os
import sys

import numpy as np

SEED = 19950328  # the bench's scene seed (the conference's first day)


def main(argv):
    if len(argv) != 5:
        sys.exit(__doc__)
    count, radius, moved, frames = int(argv[0]), float(argv[1]), int(argv[2]), int(argv[3])
    out = argv[4]
    rng = np.random.default_rng(SEED)
    centres = rng.uniform(25.0, 75.0, size=(count, 3))
    with open(os.path.join(out, "scene.model"), "w") as f:
        f.write("iso 0.5\nobject Blob colour (0.55,0.6,0.8)\n  component c\n")
        for x, y, z in centres:
            f.write(f"    point ({x:.4f},{y:.4f},{z:.4f}) POV {radius:g} 1\n")
        f.write("end\n")
    with open(os.path.join(out, "scene.motion.jsonl"), "w") as f:
        f.write(json.dumps({"model": "scene.model", "iso": 0.5}) + "\n")
        for frame in range(frames + 1):
            if frame > 0:
                which = rng.choice(count, size=min(moved, count), replace=False)
                direction = rng.normal(size=(len(which), 3))
                direction /= np.linalg.norm(direction, axis=1, keepdims=True)
                centres[which] += direction * rng.uniform(1.0, 2.0, size=(len(which), 1))
            prims = [{"component": "Blob/c", "index": i, "center": [round(v, 4) for v in c],
                      "radius": radius, "strength": 1} for i, c in enumerate(centres)]
            f.write(json.dumps({"frame": frame, "primitives": prims}) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
