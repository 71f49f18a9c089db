# SPDX-License-Identifier: Apache-2.0
"""The top rows of Figs 4.2 and 4.3, "creating flesh primitives": every sample of the
flesh's generation (4.5) as Clay makes it (the `clay` module's Animation.flesh_samples(),
the generation run with a trace), over the components' isocontour on a plane z = const
(Clay's field of the model alone, Scene.field).

  flesh_generation.py MODEL ANIM OUT.png coat     Fig 4.2: the samples of the coats whose
      search lies in the plane of the parents' centres. Each starts on its parent's area
      of influence (grey circle) and migrates towards the parent (thin line) until it
      meets the isosurface, where a flesh primitive is made (dot); crosses mark those
      that reach the parent without meeting it, start inside the isovolume or meet
      another component's surface.
  flesh_generation.py MODEL ANIM OUT.png strand   Fig 4.3: each strand root's migration
      from its attachment point (line) onto the isosurface, the strand's primitives
      (dots), those suppressed inside the isovolume (squares) and invalid roots
      (crosses), projected on the front plane over the model's silhouette.
"""
import sys

import numpy as np
from matplotlib.patches import Circle

import clay
from plotting import figure, save


def main(argv):
    if len(argv) != 4 or argv[3] not in ("coat", "strand"):
        sys.exit(__doc__)
    model, anim, out, kind = argv
    rest = clay.load_model(model)
    samples = [s for s in clay.Animation(rest, anim).flesh_samples()
               if s["strand"] == (kind == "strand")]
    if not samples:
        sys.exit(f"flesh_generation.py: {anim} makes no {kind} on {model}")
    start = np.array([s["start"] for s in samples])
    end = np.array([s["end"] for s in samples])
    parent = np.array([s["parent"] for s in samples])
    outcome = [s["outcome"] for s in samples]
    prims = rest.primitives
    z = float(np.median(start[:, 2]))
    if kind == "coat":  # the searches in the plane: start and end on it
        keep = (np.abs(start[:, 2] - z) < 1e-6 * prims.radius[parent]) & (
            np.abs(end[:, 2] - z) < 1e-6 * prims.radius[parent])
        start, end, parent = start[keep], end[keep], parent[keep]
        outcome = [o for o, k in zip(outcome, keep) if k]
    lo = np.minimum(start, end)[:, :2].min(axis=0)
    hi = np.maximum(start, end)[:, :2].max(axis=0)
    fig, ax = figure()
    ax.set_position([0.02, 0.02, 0.96, 0.96])
    w, h = fig.get_size_inches()
    mid, half = (lo + hi) / 2, max((hi - lo)[0] / 2 * h / w, (hi - lo)[1] / 2) * 1.12
    ax.set_xlim(mid[0] - half * w / h, mid[0] + half * w / h)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    X, Y = np.meshgrid(np.linspace(*ax.get_xlim(), 320), np.linspace(*ax.get_ylim(), 240))
    # Coats: the plane of the searches. Strands grow all round the head: its silhouette
    # from the front, the largest field along z at each point, with the samples projected.
    zs = [z] if kind == "coat" else np.linspace(*np.percentile(start[:, 2], [0, 100]) +
                                                np.array([-1, 1]) * prims.radius.max(), 24)
    F = np.max([rest.field(np.stack([X.ravel(), Y.ravel(), np.full(X.size, zi)], axis=1))[0]
                for zi in zs], axis=0)
    ax.contourf(X, Y, F.reshape(X.shape), levels=[rest.iso, F.max() + 1], colors=["0.85"])
    ax.contour(X, Y, F.reshape(X.shape), levels=[rest.iso], colors="k", linewidths=1)
    if kind == "coat":
        for p in sorted(set(parent)):
            ax.add_patch(Circle(prims.center[p, :2], prims.radius[p], fill=False, ec="0.6",
                                lw=0.5))
    for (a, b), o in zip(zip(start, end), outcome):
        if o in ("kept", "no crossing", "other component"):
            ax.plot([a[0], b[0]], [a[1], b[1]], color="0.45", lw=0.5)
        if o == "kept":
            ax.plot(*b[:2], "o", color=(0.85, 0.4, 0.05), ms=3.5)
        elif o == "suppressed":
            ax.plot(*b[:2], "s", mfc="none", mec="k", ms=4)
        else:  # dropped: a cross where its search began
            ax.plot(*a[:2], "x", color="k", ms=4)
    ax.set_axis_off()
    ax.set_aspect("equal")
    kept = sum(o == "kept" for o in outcome)
    where = f"z = {round(z, 6) + 0:g}" if kind == "coat" else "seen from the front"
    ax.set_title(f"{kept} of {len(outcome)} {kind} samples kept, {where}", fontsize="small",
                 y=0.94)
    save(fig, out)


if __name__ == "__main__":
    main(sys.argv[1:])
