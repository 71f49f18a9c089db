# SPDX-License-Identifier: Apache-2.0
"""The middle panel of Figs 4.2 and 4.3: a model's components with the flesh primitives
that an animation script generates for them (coats or strands, 4.7), "represented by
spheres". The primitives are frame 0 of the animation as Clay makes it (the `clay`
module's Animation.scene(0): flesh generated, strands settled under gravity); each is a
sphere of the radius at which it would reach the isovalue alone, found on Clay's field of
the primitive alone along a ray (no potential formula re-typed).

  flesh_spheres.py MODEL ANIM OUT.png            the spheres seen from the front
  flesh_spheres.py MODEL ANIM OUT.png section    Fig 4.1's three layers on the plane z = 0:
                                                 the spheres' sections, and the skin, the
                                                 isocontour of Clay's field of the frame

Seen from the front (Clay's default view: along -z, y up). Flesh primitives are orange and
translucent, component primitives grey with black outlines, drawn over them.
"""
import os
import sys
import tempfile

import numpy as np
from matplotlib.patches import Circle

import clay
from plotting import figure, save


def iso_radius(potential, radius, strength, iso, tmp, cache={}):
    """Where one primitive's field falls to iso, on a ray: Clay's field, bisected."""
    key = (potential, radius, strength)
    if key not in cache:
        path = os.path.join(tmp, "one.model")
        with open(path, "w") as f:
            f.write(f"iso {iso}\nobject One\n  component c\n"
                    f"    point (0,0,0) {potential} {radius!r} {strength!r}\nend\n")
        scene = clay.load_model(path)
        r = np.linspace(0, radius, 4001)
        values = scene.field(np.stack([r, 0 * r, 0 * r], axis=1))[0]
        inside = np.flatnonzero(values >= iso)
        cache[key] = r[inside[-1]] if len(inside) else 0.0
    return cache[key]


def main(argv):
    if len(argv) not in (3, 4) or argv[3:] not in ([], ["section"]):
        sys.exit(__doc__)
    model, anim, out = argv[:3]
    section = len(argv) == 4
    rest = clay.load_model(model)
    scene = clay.Animation(rest, anim).scene(0)
    prims = scene.primitives
    own = len(rest.components)  # derived flesh components follow the model's (motion-cache.md)
    with tempfile.TemporaryDirectory() as tmp:
        radii = np.array([iso_radius(p, r, s, scene.iso, tmp) for p, r, s in
                          zip(prims.potential, prims.radius, prims.strength)])
    fig, ax = figure()
    ax.set_position([0.02, 0.02, 0.96, 0.9])
    flesh = prims.component >= own
    # Back to front (painter's order along -z, the view direction), as circles in the
    # x-y plane: spheres seen from the front; the components' outlines on top, since a coat
    # of many translucent layers hides what it covers.
    order = np.argsort(prims.center[:, 2])
    if section:  # each sphere's circle on z = 0, where the plane cuts it
        dz = prims.center[:, 2]
        cut = np.abs(dz) < radii
        radii = np.where(cut, np.sqrt(np.maximum(radii ** 2 - dz ** 2, 0)), 0)
        order = order[cut[order]]
    for i in order[flesh[order]]:
        ax.add_patch(Circle(prims.center[i, :2], radii[i], facecolor=(1.0, 0.6, 0.25),
                            edgecolor=(0.55, 0.3, 0.1), lw=0.3, alpha=0.35))
    for i in order[~flesh[order]]:
        ax.add_patch(Circle(prims.center[i, :2], radii[i], facecolor=(0.62, 0.62, 0.62, 0.5),
                            edgecolor="k", lw=1.2))
    lo = (prims.center[:, :2] - radii[:, None]).min(axis=0)
    hi = (prims.center[:, :2] + radii[:, None]).max(axis=0)
    mid, half = (lo + hi) / 2, (hi - lo).max() / 2 * (1.2 if section else 1.05)  # the skin lies outside
    w, h = fig.get_size_inches()
    ax.set_xlim(mid[0] - half * w / h, mid[0] + half * w / h)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    if section:
        xs = np.linspace(*ax.get_xlim(), 400)
        ys = np.linspace(*ax.get_ylim(), 300)
        X, Y = np.meshgrid(xs, ys)
        values = scene.field(np.stack([X.ravel(), Y.ravel(), 0 * X.ravel()], axis=1))[0]
        ax.contour(X, Y, values.reshape(X.shape), levels=[scene.iso], colors="k",
                   linewidths=2)
    ax.set_aspect("equal")
    ax.set_axis_off()
    if section:
        ax.set_title("z = 0: components (grey), flesh (orange), skin (black)", fontsize="small")
    else:
        ax.set_title(f"{int((~flesh).sum())} component primitives (grey), "
                     f"{int(flesh.sum())} flesh primitives", fontsize="small")
    save(fig, out)


if __name__ == "__main__":
    main(sys.argv[1:])
