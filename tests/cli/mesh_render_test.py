# SPDX-License-Identifier: Apache-2.0
"""`clay mesh`, `clay tet`, `clay volume` and `clay render` on models, animations and
.vdb frames: outputs exist and say what they should, bad input fails cleanly.

Run by CTest with CLAY (the binary) and CLAY_SOURCE_DIR in the environment.
"""
import csv
import os
import unittest

from clay_support import EXAMPLES, Case, png_pixels, png_size

TWO = os.path.join(EXAMPLES, "collision-two.model")
STICKLEG = os.path.join(EXAMPLES, "stickleg.model")
SAMBA = os.path.join(EXAMPLES, "stickleg-samba.anim")
# The earlier samba (decision 70), whose volume drifts furthest in its first frames; the
# measurements of docs/benchmarks/volume.md were made on it.
SAMBA_EXTREMES = os.path.join(EXAMPLES, "stickleg-samba-extremes.anim")
CHUNK = os.path.join(EXAMPLES, "clay-chunk.model")
CHAIN = os.path.join(EXAMPLES, "chunk-pull-chain.anim")


def ply_counts(path):
    with open(path, "rb") as f:
        header = b""
        while not header.endswith(b"end_header\n"):
            header += f.read(1)
    counts = {}
    for line in header.decode().splitlines():
        parts = line.split()
        if parts[:1] == ["element"]:
            counts[parts[1]] = int(parts[2])
        if parts[:1] == ["format"]:
            counts["format"] = parts[1]
    return counts


class Mesh(Case):
    def test_model_to_binary_ply(self):
        out = self.path("two.ply")
        r = self.ok("mesh", TWO, "--voxel", "0.1", "-o", out)
        self.assertIn("closed and oriented", r.stderr)
        c = ply_counts(out)
        self.assertEqual(c["format"], "binary_little_endian")
        self.assertGreater(c["vertex"], 1000)
        self.assertGreater(c["face"], 2000)

    def test_vdb_frames_convert_frame_by_frame(self):
        self.ok("bake", STICKLEG, "--anim", SAMBA, "--frames", "2-4", "--voxel", "0.2", "-o",
                self.path("v/s.####.vdb"), "-q")
        self.ok("mesh", self.path("v/s.####.vdb"), "-o", self.path("m/s.####.obj"), "-q")
        self.assertEqual(sorted(os.listdir(self.path("m"))),
                         ["s.0002.obj", "s.0003.obj", "s.0004.obj"])
        with open(self.path("m/s.0003.obj")) as f:
            kinds = [line.split()[0] for line in f if line.strip()]
        self.assertGreater(kinds.count("f"), 100)
        self.assertEqual(kinds.count("v"), kinds.count("vn"))

    def test_bad_output_and_missing_voxel_are_usage_errors(self):
        self.fails(2, "mesh", TWO, "--voxel", "0.1", "-o", self.path("two.stl"))
        self.fails(2, "mesh", TWO, "-o", self.path("two.ply"))
        self.fails(2, "mesh", self.path("none.####.vdb"), "-o", self.path("x.####.ply"))
        self.assertEqual(os.listdir(self.dir), [])


class Tet(Case):
    def test_tets_and_their_volume(self):
        r = self.ok("tet", TWO, "--voxel", "0.15", "-o", self.path("two.vtu"), "--tetgen-files")
        for name in ("two.vtu", "two.node", "two.ele"):
            self.assertTrue(os.path.exists(self.path(name)), name)
        with open(self.path("two.vtu"), "rb") as f:
            head = f.read().split(b"<AppendedData", 1)[0].decode()
        self.assertIn("UnstructuredGrid", head)
        # Labels as Int32 with their names in the field data; the gradient at the points.
        for array in ('type="Int32" Name="component"', 'type="Int32" Name="object"',
                      'Name="component_names"', 'Name="object_names"',
                      'type="Float64" Name="gradient" NumberOfComponents="3"'):
            self.assertIn(array, head)
        self.assertLess(head.index("<FieldData>"), head.index("<Piece"))
        self.assertIn("<PointData>", head)
        self.assertIn(" tets, ", r.stderr)

    def test_a_closed_ply_is_accepted_as_input(self):
        self.ok("mesh", TWO, "--voxel", "0.15", "-o", self.path("two.ply"), "-q")
        self.ok("tet", self.path("two.ply"), "-o", self.path("fromply.vtu"), "-q")
        self.assertTrue(os.path.exists(self.path("fromply.vtu")))


class Volume(Case):
    def test_voxel_and_tet_volumes_agree(self):
        out = self.path("vol.csv")
        self.ok("volume", STICKLEG, "--anim", SAMBA, "--frames", "0-2", "--voxel", "0.2", "-o",
                out, "--plot", self.path("vol.png"), "-q")
        with open(out) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([r["frame"] for r in rows], ["0", "1", "2"])
        for r in rows:
            self.assertEqual(r["object"], "Stickleg")
            self.assertAlmostEqual(float(r["tet_volume"]) / float(r["voxel_volume"]), 1.0,
                                   delta=0.03)
        self.assertEqual(float(rows[0]["tet_change"]), 0.0)
        # The plot is matplotlib's (clay-plot, beside clay); tests/python/test_plot.py
        # inspects its figure.
        self.assertEqual(png_size(self.path("vol.png")), (800, 450))
        self.assertEqual(self.leftovers(), [])

    def svg_texts(self, path):
        # matplotlib's SVG has every text in a comment before its glyphs, and the gid of
        # each line and band as an id.
        with open(path) as f:
            svg = f.read()
        self.assertTrue(svg.startswith("<?xml"))
        return svg

    def test_the_plot_has_the_tolerance_band_of_preserve_volume(self):
        r = self.ok("volume", STICKLEG, "--anim", SAMBA_EXTREMES, "--set", "preserve volume 0.02",
                    "--frames", "0-1", "--voxel", "0.2", "-o", self.path("v.csv"), "--plot",
                    self.path("v.svg"))
        svg = self.svg_texts(self.path("v.svg"))
        for text in ("Volume per frame: stickleg.model, stickleg-samba-extremes.anim", "frame",
                     "volume (world units³)", "Stickleg", "tet mesh (TetGen)", "voxels",
                     "±2% of the first frame's", 'id="Stickleg:tet_volume"',
                     'id="Stickleg:voxel_volume"', 'id="Stickleg:tolerance"'):
            self.assertIn(text, svg)
        self.assertIn("clay plot: v.svg: Stickleg over 2 frames (tet and voxel, ±2% band)",
                      r.stderr)
        # Without preserve volume, no band; --tolerance draws one (a motion cache's).
        self.ok("volume", TWO, "--voxel", "0.2", "-o", self.path("w.csv"), "--plot",
                self.path("w.pdf"), "-q")
        with open(self.path("w.pdf"), "rb") as f:
            self.assertEqual(f.read(5), b"%PDF-")
        self.ok("volume", TWO, "--voxel", "0.2", "-o", "-", "--plot", self.path("w.svg"), "-q")
        self.assertNotIn("tolerance", self.svg_texts(self.path("w.svg")))
        r = self.ok("volume", TWO, "--voxel", "0.2", "-o", "-", "--plot", self.path("w.svg"),
                    "--tolerance", "0.05", "--relative", "-q")
        self.assertTrue(r.stdout.startswith("frame,object,voxels,voxel_volume,tet_volume,"))
        svg = self.svg_texts(self.path("w.svg"))
        self.assertIn('id="tolerance"', svg)
        self.assertIn("change from the first frame (%)", svg)
        self.assertEqual(sorted(os.listdir(self.dir)), ["v.csv", "v.svg", "w.csv", "w.pdf",
                                                        "w.svg"])

    def test_plot_errors_come_before_the_work(self):
        csv_out = self.path("v.csv")
        r = self.fails(2, "volume", TWO, "--voxel", "0.2", "-o", csv_out, "--plot",
                       self.path("v.jpg"))
        self.assertIn("--plot '", r.stderr)
        self.assertIn("expected a .png, .svg or .pdf file", r.stderr)
        r = self.fails(2, "volume", TWO, "--voxel", "0.2", "-o", csv_out, "--tolerance", "0.01")
        self.assertIn("--tolerance goes with --plot", r.stderr)
        r = self.fails(2, "volume", TWO, "--voxel", "0.2", "-o", csv_out, "--plot",
                       self.path("v.png"), "--tolerance", "1.5")
        self.assertIn("--tolerance 1.5: expected a fraction in (0, 1)", r.stderr)
        self.write("file", "")
        r = self.fails(3, "volume", TWO, "--voxel", "0.2", "-o", csv_out, "--plot",
                       self.path("file/v.png"))
        self.assertIn("cannot write", r.stderr)
        # No matplotlib in clay-plot's Python: the message says how to install it.
        fake = os.path.join(self.dir, "fake", "matplotlib")
        os.makedirs(fake)
        with open(os.path.join(fake, "__init__.py"), "w") as f:
            f.write("raise ImportError('No module named matplotlib')\n")
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(
            [os.path.dirname(fake), *filter(None, [os.environ.get("PYTHONPATH")])]))
        r = self.fails(2, "volume", TWO, "--voxel", "0.2", "-o", csv_out, "--plot",
                       self.path("v.png"), env=env)
        self.assertIn("clay plot: matplotlib is not installed", r.stderr)
        self.assertIn("pip install matplotlib", r.stderr)
        self.assertEqual(sorted(os.listdir(self.dir)), ["fake", "file"])


    def voxel_volumes(self, path):
        with open(path) as f:
            return {int(r["frame"]): float(r["voxel_volume"]) for r in csv.DictReader(f)}

    def test_preserve_volume_keeps_the_samba_within_one_percent(self):
        # The earlier samba's first frames drift from -9% to +15% of the rest volume (frame
        # 0); under `preserve volume` (1%) the motion cache's frames keep it, measured
        # independently by clay volume's voxels inside the isosurface (through the command:
        # frames 0-4 at voxel 0.1; every frame of the retimed samba is
        # tests/anim/volume_keeper_test.cpp's, the full form docs/benchmarks/volume.md's).
        cache = self.path("samba.jsonl")
        r = self.ok("animate", STICKLEG, SAMBA_EXTREMES, "--set", "preserve volume",
                    "--frames", "0-4", "-o", cache)
        self.assertIn("(corrected from", r.stderr)
        kept = self.path("kept.csv")
        self.ok("volume", STICKLEG, "--motion", cache, "--voxel", "0.1", "-o", kept, "-q")
        volumes = self.voxel_volumes(kept)
        self.assertEqual(sorted(volumes), [0, 1, 2, 3, 4])
        for frame, v in volumes.items():
            self.assertLessEqual(abs(v / volumes[0] - 1), 0.01, f"frame {frame}")
        # Without it, frame 4 is far off (the check can fail).
        free = self.path("free.csv")
        self.ok("volume", STICKLEG, "--anim", SAMBA_EXTREMES, "--frames", "4", "--voxel", "0.1",
                "-o", free, "-q")
        self.assertGreater(self.voxel_volumes(free)[4] / volumes[0] - 1, 0.1)

    def test_a_bad_volume_tolerance_is_an_error_at_its_place(self):
        r = self.fails(1, "animate", STICKLEG, SAMBA, "--set", "preserve volume 2", "-o",
                       self.path("x.jsonl"))
        self.assertIn("--set:1:17: the volume tolerance must be greater than 0", r.stderr)
        self.assertIn("^", r.stderr)
        self.assertFalse(os.path.exists(self.path("x.jsonl")))


class Render(Case):
    def test_png_and_exr(self):
        self.ok("render", TWO, "--voxel", "0.15", "-o", self.path("two.png"), "--width", "160",
                "--height", "120", "-q")
        self.assertEqual(png_size(self.path("two.png")), (160, 120))
        self.ok("render", TWO, "--voxel", "0.15", "-o", self.path("two.exr"), "--width", "64",
                "--height", "48", "--spp", "4", "-q")
        with open(self.path("two.exr"), "rb") as f:
            self.assertEqual(f.read(4), b"\x76\x2f\x31\x01")

    def test_exact_method_on_a_model_and_not_on_vdb_frames(self):
        # No --voxel: the exact method samples no grid.
        self.ok("render", TWO, "--method", "exact", "-o", self.path("exact.png"), "--width",
                "80", "--height", "60", "-q")
        self.assertEqual(png_size(self.path("exact.png")), (80, 60))
        # Given anyway, it is named as unused rather than silently ignored.
        r = self.ok("render", TWO, "--voxel", "0.3", "--method", "exact", "-o",
                    self.path("exact2.png"), "--width", "80", "--height", "60", "-q")
        self.assertIn("--voxel is not used", r.stderr)
        with open(self.path("exact.png"), "rb") as a, open(self.path("exact2.png"), "rb") as b:
            self.assertEqual(a.read(), b.read())
        # The mesh method still needs one.
        r = self.fails(2, "render", TWO, "-o", self.path("m.png"))
        self.assertIn("--voxel", r.stderr)
        self.ok("bake", TWO, "--voxel", "0.3", "-o", self.path("two.vdb"), "-q")
        r = self.fails(2, "render", self.path("two.vdb"), "--method", "exact", "-o",
                       self.path("x.png"))
        self.assertIn("--method mesh", r.stderr)

    def test_the_default_camera_frames_every_frame_of_a_sequence(self):
        # Issue 17: the camera was fitted to the first frame, so a primitive pulled far
        # left of the chunk left the picture. Over a black background, every frame's
        # subject (lit at least by the ambient light) must be inside, off the border.
        for method in (["--method", "exact"], ["--voxel", "0.1"]):
            out = self.path(f"{method[1]}.####.png")
            self.ok("render", CHUNK, "--anim", CHAIN, "--frames", "0-10", *method, "--width",
                    "80", "--height", "60", "--background", "0,0,0", "--no-shadows", "-o", out,
                    "-q")
            for f in (0, 10):
                w, h, rows = png_pixels(out.replace("####", f"{f:04d}"))
                subject = [(x, y) for y in range(h) for x in range(w) if max(rows[y][x]) > 0]
                self.assertGreater(len(subject), 200, (method, f))
                border = [(x, y) for x, y in subject if x in (0, w - 1) or y in (0, h - 1)]
                self.assertEqual(border, [], (method, f))

    def test_pngs_are_opaque_unless_alpha_is_asked_for(self):
        def colour_type(path):
            with open(path, "rb") as f:
                return f.read(26)[25]  # IHDR: 2 RGB, 6 RGBA
        self.ok("render", TWO, "--method", "exact", "-o", self.path("o.png"), "--width", "40",
                "--height", "30", "--background", "1,1,1", "-q")
        self.assertEqual(colour_type(self.path("o.png")), 2)
        self.assertEqual(png_pixels(self.path("o.png"))[2][0][0], (255, 255, 255))
        self.ok("render", TWO, "--method", "exact", "-o", self.path("a.png"), "--width", "40",
                "--height", "30", "--alpha", "-q")
        self.assertEqual(colour_type(self.path("a.png")), 6)

    def test_lights_change_the_picture(self):
        a, b = self.path("a.png"), self.path("b.png")
        self.ok("render", TWO, "--voxel", "0.3", "-o", a, "--width", "48", "--height", "36",
                "-q")
        self.ok("render", TWO, "--voxel", "0.3", "-o", b, "--width", "48", "--height", "36",
                "--light", "1,0,0,0.5", "--light", "0,1,1", "-q")
        with open(a, "rb") as fa, open(b, "rb") as fb:
            self.assertNotEqual(fa.read(), fb.read())
        self.fails(2, "render", TWO, "--voxel", "0.3", "-o", self.path("c.png"), "--light",
                   "0,0,0")

    def test_a_floor_is_drawn_below_the_subject_by_both_methods(self):
        # The two balls are centred on y = 0 with r_iso 2.17: a floor at y = -2.5 seen from
        # the front and above fills the bottom rows, opaque grey, where the bare picture
        # has the background; it is refused without a normal or with a zero one.
        view = ("--view", "0,-0.5,-1", "--width", "48", "--height", "36", "--background",
                "1,1,1", "-q")
        for method in ("exact", "mesh"):
            with self.subTest(method=method):
                bare, floored = self.path(f"bare-{method}.png"), self.path(f"floor-{method}.png")
                common = ("render", TWO, "--method", method, "--voxel", "0.2")
                self.ok(*common, "-o", bare, *view)
                self.ok(*common, "-o", floored, "--floor", "0,1,0,-2.5", *view)
                bottom_bare, bottom = png_pixels(bare)[2][-1], png_pixels(floored)[2][-1]
                self.assertTrue(all(p == (255, 255, 255) for p in bottom_bare))
                self.assertTrue(all(p != (255, 255, 255) and max(p) - min(p) < 3
                                    for p in bottom), bottom[:4])
        for bad in ("0,0,0,1", "0,1,0"):
            self.fails(2, "render", TWO, "--method", "exact", "-o", self.path("f.png"),
                       "--floor", bad)
        self.assertFalse(os.path.exists(self.path("f.png")))

    def test_fit_surface_frames_the_subject_larger_and_every_frame_still_fits(self):
        # --fit surface frames the isosurface's box instead of the areas of influence: the
        # balls cover more of the picture, and Stickleg's jump stays inside every frame.
        def covered(path):
            rows = png_pixels(path)[2]
            return sum(min(p) < 250 for row in rows for p in row)
        size = ("--width", "64", "--height", "48", "--background", "1,1,1", "-q")
        for fit in ("influence", "surface"):
            self.ok("render", TWO, "--method", "exact", "--fit", fit, "-o",
                    self.path(f"{fit}.png"), *size)
        self.assertGreater(covered(self.path("surface.png")),
                           1.3 * covered(self.path("influence.png")))
        self.ok("render", os.path.join(EXAMPLES, "stickleg.model"), "--anim",
                os.path.join(EXAMPLES, "stickleg-jump.anim"), "--frames", "0-20", "--method",
                "exact", "--fit", "surface", "-o", self.path("jump.####.png"), *size)
        for f in range(21):
            rows = png_pixels(self.path(f"jump.{f:04d}.png"))[2]
            border = rows[0] + rows[-1] + [row[0] for row in rows] + [row[-1] for row in rows]
            self.assertTrue(all(min(p) >= 250 for p in border), f"frame {f} is cut")
        self.fails(2, "render", TWO, "--method", "exact", "--fit", "tight", "-o",
                   self.path("x.png"))

    def test_bad_camera_is_a_usage_error(self):
        self.fails(2, "render", TWO, "--voxel", "0.15", "-o", self.path("x.png"), "--eye",
                   "0,0,0", "--target", "0,0,0")
        self.fails(2, "render", TWO, "--voxel", "0.15", "-o", self.path("x.png"), "--eye", "1,2")
        self.assertFalse(os.path.exists(self.path("x.png")))


if __name__ == "__main__":
    unittest.main()
