# SPDX-License-Identifier: Apache-2.0
"""POV-Ray as an independent reference for the blob potential.

POV-Ray 3.7's `blob { threshold T sphere { <c>, R, s } ... }` sums s (1 - r²/R²)², the
thesis's POV potential. For scenes where every component blends with every other (the
ABC field is then the plain blob sum) and every generator lies in the plane z = 0, an
orthographic view along z shows the silhouette {(x, y) : F(x, y, 0) >= Iso}: each
primitive's field falls off with |z|, so the sum is largest at z = 0. POV-Ray renders that
silhouette; `clay field` evaluates it at the same pixel centres; the two masks must agree.
"""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

CLAY = os.environ.get("CLAY", "clay")
SRC = os.environ.get("CLAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SIZE = 160  # pixels per side


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    # Header: P6 <w> <h> <max>, whitespace separated, possibly with comments.
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    w, h = int(fields[1]), int(fields[2])
    pixels = data[pos + 1:]
    return w, h, [pixels[3 * i] for i in range(w * h)]


class PovRayBlobReference(unittest.TestCase):
    def check(self, model):
        info = json.loads(subprocess.check_output([CLAY, "info", os.path.join(SRC, model),
                                                   "--json"]))
        prims = [p for o in info["objects"] for c in o["components"] for p in c["primitives"]]
        for p in prims:
            self.assertEqual(p["potential"], "pov")
            self.assertNotIn("segment_end", p)
            self.assertAlmostEqual(p["center"][2], 0.0, places=12)
        names = {c["name"] for o in info["objects"] for c in o["components"]}
        n = len(names)
        self.assertEqual(len(info["blendable"]), n * (n - 1) // 2, "needs a blend-all model")
        lo, hi = info["bounds"]["min"], info["bounds"]["max"]
        half = max(hi[0] - lo[0], hi[1] - lo[1]) / 2
        cx, cy = (hi[0] + lo[0]) / 2, (hi[1] + lo[1]) / 2
        with tempfile.TemporaryDirectory() as tmp:
            spheres = "\n".join(
                f"  sphere {{ <{p['center'][0]!r}, {p['center'][1]!r}, 0>, {p['radius']!r}, "
                f"{p['strength']!r} }}" for p in prims)
            pov = os.path.join(tmp, "scene.pov")
            with open(pov, "w") as f:
                f.write(f"""#version 3.7;
global_settings {{ assumed_gamma 1.0 }}
camera {{ orthographic location <{cx!r}, {cy!r}, -100> look_at <{cx!r}, {cy!r}, 0>
         right <{2 * half!r}, 0, 0> up <0, {2 * half!r}, 0> }}
background {{ rgb 0 }}
blob {{ threshold {info['iso']!r}
{spheres}
  pigment {{ rgb 1 }} finish {{ ambient 1 diffuse 0 }}
}}
""")
            out = os.path.join(tmp, "out.ppm")
            r = subprocess.run(["povray", f"+I{pov}", f"+O{out}", f"+W{SIZE}", f"+H{SIZE}",
                                "-D", "+FP", "-A", "-GA", "+L/usr/share/povray-3.7/include"],
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr[-2000:])
            w, h, red = read_ppm(out)
            self.assertEqual((w, h), (SIZE, SIZE))
            pts = os.path.join(tmp, "pts.txt")
            step = 2 * half / SIZE
            with open(pts, "w") as f:
                for j in range(SIZE):
                    for i in range(SIZE):
                        f.write(f"{cx - half + (i + 0.5) * step!r} "
                                f"{cy + half - (j + 0.5) * step!r} 0\n")
            values = [s["value"] for s in json.loads(subprocess.check_output(
                [CLAY, "field", os.path.join(SRC, model), "--points", pts, "--json"]))]
        ours = [v >= info["iso"] for v in values]
        theirs = [v > 127 for v in red]
        inside = sum(ours)
        self.assertGreater(inside, SIZE * SIZE // 20)
        # Disagreement is allowed only on the boundary: a pixel whose 3x3 neighbourhood in
        # our mask is mixed.
        bad = 0
        for j in range(SIZE):
            for i in range(SIZE):
                k = j * SIZE + i
                if ours[k] == theirs[k]:
                    continue
                hood = {ours[jj * SIZE + ii] for jj in range(max(0, j - 1), min(SIZE, j + 2))
                        for ii in range(max(0, i - 1), min(SIZE, i + 2))}
                if len(hood) == 1:
                    bad += 1
        self.assertEqual(bad, 0)
        # Both sample the pixel centres, so the masks agree exactly but for centres that
        # lie on the surface to rounding; a 1% change of the isovalue moves ~20 pixels.
        differ = sum(1 for a, b in zip(ours, theirs) if a != b)
        self.assertLessEqual(differ, 3)

    @unittest.skipUnless(shutil.which("povray"), "povray is not installed")
    def test_hip_and_legs_blending_all(self):
        self.check("examples/hip-legs-blend-all.model")

    @unittest.skipUnless(shutil.which("povray"), "povray is not installed")
    def test_arm_blending_all(self):
        self.check("examples/arm-blend-all.model")


if __name__ == "__main__":
    unittest.main()
