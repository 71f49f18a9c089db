# SPDX-License-Identifier: Apache-2.0
"""The diagrams of thesis 3.4.1-3.4.2, coherence between primitives, drawn from Clay's own
values: the connections and their [R_min, R_max] are the header of the motion cache `clay
animate` writes (in-process, plotting.animate), the positions after a push or a pull are
its frames, and the fields and radii are Scene.field of models written here.

  connections.py types MODEL ANIM OUT.png  Fig 3.22: connections within a component
                                           (solid) and between components (dashed)
  connections.py exact OUT.png             Fig 3.23: two primitives at the largest
                                           distance at which they still touch (one point
                                           P0), found by bisection on Clay's field
  connections.py approx OUT.png            Fig 3.24: Clay's d_max (firmness 0 0, so
                                           R_max = d_max), with r_iso and r_iso/2 circles
  connections.py push|pull OUT.png         Fig 3.25: one move of P_m and where coherence
                                           puts P_f, old positions light, new dark

The plane diagrams are at z = 0; every model here lies in it.
"""
import os
import sys
import tempfile

import numpy as np
from matplotlib.patches import Circle

import clay
from plotting import animate, figure, panel_size, primitive_index, save

ISO = 0.5
PAIR = ((1.5, 1.0), "POV")  # the two primitives' radii of influence and potential


def pair_model(tmp, d, name="pair.model"):
    """A model of the two primitives of PAIR, D apart on the x axis."""
    (r1, r2), potential = PAIR
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        f.write(f"iso {ISO}\nobject Pair\n  component c\n"
                f"    point (0,0,0) {potential} {r1} 1\n"
                f"    point ({d!r},0,0) {potential} {r2} 1\nend\n")
    return path


def line_min(scene, d):
    """The lowest field value between the generators, and where."""
    x = np.linspace(0, d, 2001)
    f = scene.field(np.stack([x, 0 * x, 0 * x], axis=1))[0]
    return f.min(), x[f.argmin()]


def radius_at(tmp, value, which):
    """The distance from generator WHICH (0, 1) at which its field alone equals VALUE:
    Clay's field along a ray, the other primitive far away."""
    scene = clay.load_model(pair_model(tmp, 100.0, "far.model"))
    origin = (0.0, 100.0)[which]
    r = np.linspace(0, PAIR[0][which], 4001)
    f = scene.field(np.stack([origin + r, 0 * r + 1e-9, 0 * r], axis=1))[0]
    return r[np.argmin(np.abs(f - value))]


def field_map(ax, scene):
    """The isovolume of SCENE at z = 0 over the axes' limits, filled and outlined."""
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    X, Y = np.meshgrid(np.linspace(x0, x1, 400), np.linspace(y0, y1, 300))
    F = scene.field(np.stack([X.ravel(), Y.ravel(), 0 * X.ravel()], axis=1))[0].reshape(X.shape)
    ax.contourf(X, Y, F, levels=[ISO, F.max() + 1], colors=["#eadcc0"])
    ax.contour(X, Y, F, levels=[ISO], colors="k")


def plane_axes(ax, box):
    """Axes over BOX (x0, x1, y0, y1), widened to the axes' aspect so circles stay round."""
    ax.set_position([0.01, 0.01, 0.98, 0.9])
    w, h = panel_size()
    aspect = (0.98 * w) / (0.9 * h)
    (x0, x1, y0, y1) = box
    cx, cy, hw, hh = (x0 + x1) / 2, (y0 + y1) / 2, (x1 - x0) / 2, (y1 - y0) / 2
    hw, hh = max(hw, hh * aspect), max(hh, hw / aspect)
    ax.set_xlim(cx - hw, cx + hw)
    ax.set_ylim(cy - hh, cy + hh)
    ax.axis("off")


def dimension(ax, a, b, y, text):
    ax.annotate("", (b, y), (a, y), arrowprops=dict(arrowstyle="<->", lw=0.8))
    ax.text((a + b) / 2, y + 0.05, text, ha="center", va="bottom")


def d_max(tmp):
    """Clay's d_max for PAIR: R_max of their connection at f_max = 0 (3.4.2: R_max = d_max
    + f_max (d_init - d_max)); Clay solves 3.4.2's two equations for it (decision 21)."""
    anim = os.path.join(tmp, "pair.anim")
    with open(anim, "w") as f:
        f.write("object Pair\nframes 0 1\nfirmness 0 0\ntimes 1 1\n  move c 1 (0,0,0)\nend\n")
    return animate(pair_model(tmp, 1.2), anim, (0, 0))[0]["connections"][0]["r_max"]


def exact(out):
    """The pair at Clay's d_max; the field's minimum between the generators is read back."""
    with tempfile.TemporaryDirectory() as tmp:
        d = d_max(tmp)
        scene = clay.load_model(pair_model(tmp, d))
        low, x = line_min(scene, d)
    box = (-1.2, d + 1.0, -1.1, 1.1)
    fig, ax = figure()
    plane_axes(ax, box)
    field_map(ax, scene)
    ax.plot([0, d], [0, 0], "k:", lw=0.8)
    ax.plot([0, d, x], [0, 0, 0], "ko", ms=3)
    ax.text(0, -0.12, "G1", ha="center", va="top")
    ax.text(d, -0.12, "G2", ha="center", va="top")
    ax.text(x, 0.08, "P0", ha="center", va="bottom")
    dimension(ax, 0, d, -0.85, f"d_max = {d:.3f}")
    dimension(ax, 0, x, 0.6, f"x = {x:.2f}")
    ax.set_title(f"Clay's d_max: min of F1 + F2 on G1G2 = {low:.3f} at P0 (Iso {ISO:g})",
                 fontsize="small")
    save(fig, out)


def approx(out):
    with tempfile.TemporaryDirectory() as tmp:
        d = d_max(tmp)
        scene = clay.load_model(pair_model(tmp, d))
        iso_r = [radius_at(tmp, ISO, i) for i in (0, 1)]
        half_r = [radius_at(tmp, ISO / 2, i) for i in (0, 1)]
    box = (-1.6, d + 1.2, -1.5, 1.3)
    fig, ax = figure()
    plane_axes(ax, box)
    field_map(ax, scene)
    for c, r_iso, r_half in zip((0, d), iso_r, half_r):
        ax.add_patch(Circle((c, 0), r_iso, fill=False, ls=":", lw=1.2))
        ax.add_patch(Circle((c, 0), r_half, fill=False, ls="--", color="0.5", lw=0.8))
        ax.plot(c, 0, "ko", ms=3)
    ax.plot([iso_r[0], d - iso_r[1]], [0, 0], color="tab:red", lw=2)
    ax.text((iso_r[0] + d - iso_r[1]) / 2, 0.06, "x", color="tab:red", ha="center", va="bottom")
    printed = min(half_r) + sum(iso_r)
    dimension(ax, 0, d, -1.35, f"exact d_max = {d:.3f}; printed approximation {printed:.3f}")
    ax.set_title("dotted: r_iso, dashed: r_Iso/2 (Clay's field alone)", fontsize="small")
    save(fig, out)


def pushpull(kind, out):
    """P_f is primitive 0, P_m primitive 1 moved in one frame by M; firmness 0.5 0.5."""
    move = (0.9, 0.5, 0) if kind == "pull" else (-0.9, 0.4, 0)
    with tempfile.TemporaryDirectory() as tmp:
        anim = os.path.join(tmp, "pair.anim")
        with open(anim, "w") as f:
            f.write("object Pair\nframes 0 1\nfirmness 0.5 0.5\n"
                    "times 1 1\n  move c 1 ({},{},{})\nend\n".format(*move))
        model = pair_model(tmp, 1.2)
        lines = animate(model, anim, (0, 1))
        scene = clay.load_model(model)
    conn = lines[0]["connections"][0]
    limit = conn["r_max" if kind == "pull" else "r_min"]
    pos = [{primitive_index(scene, (p["component"], p["index"])): np.array(p["center"][:2])
            for p in line["primitives"]} for line in lines[1:]]
    (f0, m0), (f1, m1) = (pos[0][0], pos[0][1]), (pos[1][0], pos[1][1])
    fig, ax = figure()
    pts = np.array([f0, m0, f1, m1])
    box = (pts[:, 0].min() - 0.5, pts[:, 0].max() + 0.5, pts[:, 1].min() - 0.5, pts[:, 1].max() + 0.5)
    plane_axes(ax, box)
    for (c, shade, label) in ((f0, "0.8", "P_f0"), (m0, "0.8", "P_m0"),
                              (f1, "0.35", "P_f1"), (m1, "0.35", "P_m1")):
        ax.add_patch(Circle(c, 0.2, color=shade, alpha=0.9, lw=0))
        ax.text(c[0], c[1] - 0.25, label, ha="center", va="top", fontsize="small")
    ax.add_patch(Circle(m1, limit, fill=False, ls="--", lw=0.8))
    ax.annotate("", m1, m0, arrowprops=dict(arrowstyle="->", lw=1.5, color="tab:red"))
    ax.text(*(m0 + m1) / 2, " M", color="tab:red", va="bottom")
    ax.annotate("", f1, f0, arrowprops=dict(arrowstyle="->", lw=1.2))
    name = "R_max" if kind == "pull" else "R_min"
    ax.set_title(f"{kind}: |P_f1 P_m1| = {name} = {np.linalg.norm(m1 - f1):.2f} (dashed)",
                 fontsize="small")
    save(fig, out)


def types(model, anim, out):
    """The model's primitives as dots (in the plane z = 0), each connection of the motion
    cache's header a line: solid in a component, dashed red between two."""
    scene = clay.load_model(model)
    header = animate(model, anim, (0, 0))[0]
    c = scene.primitives.center
    owner = scene.primitives.component
    fig, ax = figure()
    (x0, y0, _), (x1, y1, _) = scene.bounds
    plane_axes(ax, (x0, x1, y0, y1))
    field_map(ax, scene)
    for conn in header["connections"]:
        i, j = primitive_index(scene, conn["a"]), primitive_index(scene, conn["b"])
        within = owner[i] == owner[j]
        ax.plot(c[[i, j], 0], c[[i, j], 1], ls="-" if within else "--",
                color="k" if within else "tab:red", lw=1.4 if within else 1.8)
    ax.plot(c[:, 0], c[:, 1], "ko", ms=3)
    for comp in scene.components:
        k = comp.first_primitive
        centre = c[k:k + comp.primitive_count].mean(axis=0)
        ax.text(centre[0] + 0.5, centre[1], comp.name.split("/")[-1], fontsize="small",
                color="0.3")
    ax.plot([], [], "k-", label="within a component")
    ax.plot([], [], "--", color="tab:red", label="between components")
    ax.legend(loc="upper right", fontsize="small")
    save(fig, out)


def main(argv):
    if len(argv) == 4 and argv[0] == "types":
        types(*argv[1:])
    elif len(argv) == 2 and argv[0] in ("exact", "approx"):
        globals()[argv[0]](argv[1])
    elif len(argv) == 2 and argv[0] in ("push", "pull"):
        pushpull(*argv)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
