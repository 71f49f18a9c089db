# SPDX-License-Identifier: Apache-2.0
"""Fig 4.13, "Lennard-Jones interaction forces between two point masses": the force one
flesh primitive feels from another against their distance D, in units of the pair's
equilibrium distance r_ij, as Clay's flesh simulator applies it
(`clay.lennard_jones_force`, anim/flesh_motion.h): the script's defaults b1 = 10, n = 4,
m = 2 (4.9.2), and the classic 12-6 exponents for comparison. Zero at D = r_ij, repelling
(negative) closer, attracting (positive) beyond, fading to zero at the cut-off (2.5 r_ij);
closer than r_ij / 2 Clay holds the bracket's magnitude (softened, READING-NOTES 9).

  lennard_jones.py OUT.png
"""
import sys

import numpy as np

import clay
from plotting import figure, save


def main(argv):
    if len(argv) != 1:
        sys.exit(__doc__)
    d = np.linspace(0.3, 2.8, 600)
    fig, ax = figure()
    for (n, m), style in (((4, 2), "-"), ((12, 6), "--")):
        f = [clay.lennard_jones_force(x, 1.0, n=n, m=m) for x in d]
        ax.plot(d, f, style, color="k" if n == 4 else "0.45",
                label=f"n = {n}, m = {m}" + (" (Clay's default)" if n == 4 else ""))
    ax.axhline(0, color="0.6", lw=0.6)
    ax.axvline(1.0, color="0.6", lw=0.6, ls=":")
    ax.axvline(2.5, color="0.6", lw=0.6, ls=":")
    ax.text(1.02, 0.9, "equilibrium r_ij", transform=ax.get_xaxis_transform(), fontsize="small")
    ax.text(2.52, 0.9, "cut-off", transform=ax.get_xaxis_transform(), fontsize="small")
    ax.text(0.32, 3, "repulsion", fontsize="small")
    ax.text(0.32, -80, "softened", fontsize="small")
    ax.text(1.5, 3, "attraction", fontsize="small")
    # Repulsion is some 30 times the attraction's peak: linear near zero, logarithmic
    # beyond, so both show.
    ax.set_yscale("symlog", linthresh=2)
    ax.set_ylim(-100, 10)
    ax.set_xlabel("distance D / r_ij")
    ax.set_ylabel("force along the pair (+ attracts; symlog)")
    ax.legend(loc="lower right", fontsize="small")
    fig.tight_layout()
    save(fig, argv[0])


if __name__ == "__main__":
    main(sys.argv[1:])
