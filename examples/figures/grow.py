# SPDX-License-Identifier: Apache-2.0
"""Grows a component by adding primitives (Fig 3.6, Pinocchio's nose): a motion cache whose
frame k holds the model as Clay places it (the `clay` module's world primitives) plus
k * STEP more primitives in COMPONENT, each a copy of its last one moved on by SPACING
along the direction from the centre of the other components' primitives to that last one. The appearance
graph is the model's in every frame: only the component's primitive count changes.

  grow.py MODEL COMPONENT FRAMES STEP SPACING OUT.jsonl
"""
import json
import sys

import numpy as np

import clay


def main(argv):
    if len(argv) != 6:
        sys.exit(__doc__)
    model, name, frames, step, spacing, out = argv
    frames, step, spacing = int(frames), int(step), float(spacing)
    scene = clay.load_model(model)
    prims = scene.primitives
    grown = scene.component_index(name)
    last = np.flatnonzero(prims.component == grown)[-1]
    direction = prims.center[last] - prims.center[prims.component != grown].mean(axis=0)
    direction /= np.linalg.norm(direction)

    def primitive(component, index, centre, i):
        return {"component": scene.components[component].name, "index": int(index),
                "center": [float(v) for v in centre], "radius": float(prims.radius[i]),
                "strength": float(prims.strength[i]), "potential": prims.potential[i]}

    with open(out, "w") as f:
        f.write(json.dumps({"model": model, "iso": scene.iso}) + "\n")
        for frame in range(frames):
            listed, counts = [], {}
            for i, c in enumerate(prims.component):
                listed.append(primitive(c, counts.get(c, 0), prims.center[i], i))
                counts[c] = counts.get(c, 0) + 1
            for k in range(1, frame * step + 1):
                listed.append(primitive(grown, counts[grown] + k - 1,
                                        prims.center[last] + k * spacing * direction, last))
            f.write(json.dumps({"frame": frame, "primitives": listed}) + "\n")


if __name__ == "__main__":
    main(sys.argv[1:])
