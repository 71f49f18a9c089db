# SPDX-License-Identifier: Apache-2.0
"""Draws the strands of flesh of `clay render` EXR frames in a colour of their own (Figs
4.15 and 4.19): a derived component takes its parent's colour (docs/motion-cache.md), so
the Dancer's hair is as grey as her head and reads as a hood over it. The pixels whose
`id` AOV is a strand (Dancer/head/strand#k) have their shading scaled from the model's
colour to COLOUR; every other pixel is the render's own. Each EXR (premultiplied linear
RGBA) is composited over the background, sRGB-encoded and written as a JPEG of the same
name. The model keeps its colours: this is how the figure is drawn, not what it models.

Usage: strand_colour.py MODEL ANIM [--set S]... --colour R,G,B --background R,G,B FRAME.exr...
"""

import argparse
import subprocess
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image

import clay

GREY = 0.752941  # POV-Ray's Grey, the Dancer's colour (linear, as Clay shades it)


def strand_ids(model: str, anim: str, sets: list[str]) -> list[int]:
    """The component indices of the strands, as the renders' `id` AOV numbers them."""
    scene = clay.Animation(model, anim, sets=sets, frames=0).scene(0)
    return [i for i, c in enumerate(scene.components) if "/strand#" in c.name]


def channels(exr: Path, work: Path) -> dict[str, np.ndarray]:
    """R, G, B, A (linear, premultiplied) and id (-1 on the background) of an EXR, through
    oiiotool's 16-bit PNGs (PIL reads no EXR)."""
    names = ["R", "G", "B", "A"]
    cmd = ["oiiotool", str(exr)]
    for n in names:
        cmd += ["--dup", "--ch", n, "-d", "uint16", "-o", str(work / f"{n}.png"), "--pop"]
    # id + 1 in 1/65535 steps, so that the integers survive the 16-bit quantisation.
    cmd += ["--ch", "id", "--addc", "1", "--mulc", str(1 / 65535), "-d", "uint16",
            "-o", str(work / "id.png")]
    subprocess.run(cmd, check=True)
    out = {n: np.asarray(Image.open(work / f"{n}.png"), dtype=np.float64) / 65535 for n in names}
    out["id"] = np.asarray(Image.open(work / "id.png"), dtype=np.int64) - 1
    return out


def srgb(linear: np.ndarray) -> np.ndarray:
    c = np.clip(linear, 0.0, 1.0)
    return np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("model")
    ap.add_argument("anim")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--colour", required=True)
    ap.add_argument("--background", required=True)
    ap.add_argument("frames", nargs="+", type=Path)
    a = ap.parse_args()
    colour = np.array([float(v) for v in a.colour.split(",")])
    background = np.array([float(v) for v in a.background.split(",")])
    ids = strand_ids(a.model, a.anim, a.set)
    for exr in a.frames:
        with tempfile.TemporaryDirectory() as work:
            ch = channels(exr, Path(work))
        rgb = np.stack([ch["R"], ch["G"], ch["B"]], axis=-1)
        hair = np.isin(ch["id"], ids)
        rgb[hair] *= colour / GREY
        rgb += (1 - ch["A"])[..., None] * background
        pixels = np.round(srgb(rgb) * 255).astype(np.uint8)
        Image.fromarray(pixels).save(exr.with_suffix(".jpg"), quality=95)


if __name__ == "__main__":
    main()
