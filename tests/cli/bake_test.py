# SPDX-License-Identifier: Apache-2.0
"""`clay bake` and `clay info FILE.vdb`, checked with OpenVDB's own clients: vdb_print,
vdb_tool and the Python module (Debian's python3-openvdb for /usr/bin/python3).

Run by CTest with CLAY (the binary) and CLAY_SOURCE_DIR in the environment.
"""
import glob
import json
import math
import os
import random
import signal
import unittest

import pyopenvdb as vdb

from clay_support import EXAMPLES, Case, clay, interrupt, run

DANCER = os.path.join(EXAMPLES, "dancer.model")
COLLISION = os.path.join(EXAMPLES, "collision-two.model")
STICKLEG = os.path.join(EXAMPLES, "stickleg.model")
JUMP = os.path.join(EXAMPLES, "stickleg-jump.anim")
SWAY = os.path.join(EXAMPLES, "dancer-sway.motion.jsonl")


class Bake(Case):
    def bake(self, *args):
        return self.ok("bake", *args)


class StaticFrame(Bake):
    @classmethod
    def setUpClass(cls):
        cls.file = os.path.join(cls.class_dir(), "collision.vdb")
        r = clay("bake", COLLISION, "--voxel", "0.1", "-o", cls.file, "--grids", "all")
        assert r.returncode == 0, r.stderr
        cls.stderr = r.stderr
        cls.default = os.path.join(cls.class_dir(), "default.vdb")
        r = clay("bake", COLLISION, "--voxel", "0.1", "-o", cls.default)
        assert r.returncode == 0, r.stderr

    def test_the_default_grids_leave_out_the_raw_field_and_agree_with_all(self):
        # Band-limited sampling (docs/baking.md): the same density, surface and vel values;
        # Cd and component over the band and the inside in both.
        info = json.loads(self.ok("info", self.default, "--json").stdout)
        self.assertEqual({g["name"] for g in info["grids"]},
                         {"density", "vel", "surface", "Cd", "component"})
        for name in ("density", "surface", "vel", "Cd"):  # pyopenvdb has no int32 grids
            a, b = vdb.read(self.default, name), vdb.read(self.file, name)
            self.assertEqual(a.activeVoxelCount(), b.activeVoxelCount(), name)
            ijk = [item["min"] for item in b.citerOnValues()][::97]
            acc_a, acc_b = a.getConstAccessor(), b.getConstAccessor()
            for c in ijk:
                self.assertEqual(acc_a.getValue(c), acc_b.getValue(c), (name, c))

    def test_vdb_print_lists_the_six_grids_of_all(self):
        r = run("vdb_print", "-l", self.file)
        self.assertEqual(r.returncode, 0, r.stderr)
        for name in ("density", "vel", "surface", "component", "Cd", "field"):
            self.assertIn(name, r.stdout)
        self.assertIn("class: fog volume", r.stdout)
        self.assertIn("class: level set", r.stdout)
        self.assertIn("vector_type: contravariant relative", r.stdout)
        self.assertIn("creator: clay", r.stdout)

    def test_python_module_reads_classes_backgrounds_transforms_and_metadata(self):
        density = vdb.read(self.file, "density")
        surface = vdb.read(self.file, "surface")
        colour = vdb.read(self.file, "Cd")
        field = vdb.read(self.file, "field")
        vel = vdb.read(self.file, "vel")
        self.assertEqual(density.gridClass, "fog volume")
        self.assertEqual(surface.gridClass, "level set")
        self.assertEqual(density.background, 0.0)
        self.assertAlmostEqual(surface.background, 3 * 0.1, places=6)
        self.assertEqual(vel.vectorType, "contravariant relative")
        for g in (density, surface, colour, field, vel):
            self.assertEqual(g.transform.voxelSize(), (0.1, 0.1, 0.1))
            self.assertEqual(g.metadata["frame"], 1)
            self.assertEqual(g.metadata["fps"], 24.0)
            self.assertTrue(g.metadata["creator"].startswith("clay "))
            self.assertTrue(g.metadata["clay_model"].endswith("collision-two.model"))
        # Each grid's own isovalue: the fog's surface is at one half, the level set's at 0,
        # the field's at the model's; the others say the field's under its own name.
        self.assertEqual(field.metadata["isovalue"], 0.5)
        self.assertEqual(density.metadata["isovalue"], 0.5)
        self.assertEqual(surface.metadata["isovalue"], 0.0)
        self.assertEqual(surface.metadata["clay_field_isovalue"], 0.5)
        self.assertEqual(colour.metadata["clay_field_isovalue"], 0.5)
        # Cd is kept over the band and the inside, the raw field over the areas of influence.
        self.assertGreater(field.activeVoxelCount(), colour.activeVoxelCount())
        self.assertGreaterEqual(colour.activeVoxelCount(), density.activeVoxelCount())
        # A static model: still.
        self.assertTrue(all(v["value"] == (0.0, 0.0, 0.0) for v in vel.iterOnValues()))
        # The fog is in [0, 1], 1 deep inside.
        values = [v["value"] for v in density.iterOnValues()]
        self.assertEqual((min(values) >= 0.0, max(values)), (True, 1.0))
        meta = vdb.readMetadata(self.file)
        self.assertEqual(json.loads(meta["clay_components"]), ["Left/ball", "Right/ball"])

    def test_voxel_values_are_the_field_at_voxel_centres(self):
        field = vdb.read(self.file, "field")
        voxels = [v for v in field.iterOnValues() if v["count"] == 1]
        random.Random(3).shuffle(voxels)
        voxels = voxels[:300]
        pts = self.path("pts.txt")
        with open(pts, "w") as f:
            for v in voxels:
                i, j, k = v["min"]
                f.write(f"{i * 0.1!r} {j * 0.1!r} {k * 0.1!r}\n")
        r = self.ok("field", COLLISION, "--points", pts, "--json")
        samples = json.loads(r.stdout)
        self.assertEqual(len(samples), len(voxels))
        for v, s in zip(voxels, samples):
            self.assertAlmostEqual(v["value"], s["value"], delta=1e-6 * (1 + abs(s["value"])))

    def test_vdb_tool_meshes_the_surface_level_set(self):
        obj = self.path("surface.obj")
        r = run("vdb_tool", "-read", self.file, "grids=surface", "-ls2mesh", "-write", obj)
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        with open(obj) as f:
            lines = f.read().splitlines()
        verts = [tuple(map(float, l.split()[1:4])) for l in lines if l.startswith("v ")]
        faces = [l for l in lines if l.startswith("f ")]
        self.assertGreater(len(faces), 1000)
        # Two balls of r_iso 2.165 centred at x = -1.5 and 1.5: the mesh spans about
        # [-3.67, 3.67] in x and [-2.17, 2.17] in y and z.
        xs = [v[0] for v in verts]
        ys = [v[1] for v in verts]
        self.assertAlmostEqual(max(xs), 1.5 + 2.165, delta=0.1)
        self.assertAlmostEqual(min(xs), -1.5 - 2.165, delta=0.1)
        self.assertAlmostEqual(max(ys), 2.165, delta=0.1)

    def test_info_lists_grids_classes_voxel_size_and_metadata(self):
        r = self.ok("info", self.file, "--json")
        info = json.loads(r.stdout)
        grids = {g["name"]: g for g in info["grids"]}
        self.assertEqual(set(grids), {"density", "vel", "surface", "Cd", "component", "field"})
        self.assertEqual(grids["density"]["class"], "fog volume")
        self.assertEqual(grids["surface"]["class"], "level set")
        self.assertEqual(grids["component"]["type"], "int32")
        self.assertEqual(grids["component"]["background"], "-1")
        self.assertEqual(grids["density"]["voxel_size"], [0.1, 0.1, 0.1])
        self.assertEqual(grids["density"]["active_voxels"],
                         vdb.read(self.file, "density").activeVoxelCount())
        self.assertEqual(json.loads(grids["component"]["metadata"]["clay_components"]),
                         ["Left/ball", "Right/ball"])
        text = self.ok("info", self.file)
        self.assertIn("grid density: float fog volume, voxel size 0.1", text.stdout)

    def test_statistics_go_to_stderr(self):
        self.assertIn("frame 1:", self.stderr)
        self.assertIn("active voxels", self.stderr)
        self.assertIn("baked 1 frame", self.stderr)


class Sequence(Bake):
    def test_motion_cache_frames_are_named_by_pattern_and_incremental(self):
        r = self.bake(DANCER, "--motion", SWAY, "--voxel", "0.5",
                      "-o", self.path("sway.####.vdb"))
        files = sorted(os.listdir(self.dir))
        self.assertEqual(files, [f"sway.{i:04d}.vdb" for i in range(1, 6)])
        self.assertIn("full sample, first frame", r.stderr)
        self.assertEqual(r.stderr.count("incremental"), 4, r.stderr)
        for i in range(1, 6):
            g = vdb.read(self.path(f"sway.{i:04d}.vdb"), "density")
            self.assertEqual(g.metadata["frame"], i)

    def test_incremental_frames_equal_full_resamples(self):
        self.bake(DANCER, "--motion", SWAY, "--voxel", "0.5", "--grids", "density,Cd",
                  "-o", self.path("inc.#.vdb"))
        self.bake(DANCER, "--motion", SWAY, "--voxel", "0.5", "--grids", "density,Cd",
                  "--full", "-o", self.path("full.#.vdb"))
        for i in range(1, 6):
            for name in ("density", "Cd"):
                a = vdb.read(self.path(f"inc.{i}.vdb"), name)
                b = vdb.read(self.path(f"full.{i}.vdb"), name)
                self.assertEqual(a.activeVoxelCount(), b.activeVoxelCount())
                acc = b.getConstAccessor()
                for v in a.iterOnValues():
                    self.assertEqual(v["value"], acc.getValue(v["min"]))

    def test_a_chunk_of_frames_equals_the_same_frames_of_a_whole_bake(self):
        self.bake(DANCER, "--motion", SWAY, "--voxel", "0.5", "--grids", "density",
                  "-o", self.path("all.%04d.vdb"))
        self.bake(DANCER, "--motion", SWAY, "--voxel", "0.5", "--grids", "density",
                  "--frames", "3-4", "-o", self.path("chunk.%04d.vdb"))
        self.assertFalse(os.path.exists(self.path("chunk.0002.vdb")))
        for i in (3, 4):
            a = vdb.read(self.path(f"all.{i:04d}.vdb"), "density")
            b = vdb.read(self.path(f"chunk.{i:04d}.vdb"), "density")
            acc = b.getConstAccessor()
            self.assertEqual(a.activeVoxelCount(), b.activeVoxelCount())
            for v in a.iterOnValues():
                self.assertEqual(v["value"], acc.getValue(v["min"]))

    def test_skip_existing_resumes(self):
        out = self.path("s.####.vdb")
        self.bake(DANCER, "--motion", SWAY, "--voxel", "0.5", "--frames", "1-2",
                  "--grids", "density", "-o", out)
        before = os.path.getmtime(self.path("s.0001.vdb"))
        r = self.bake(DANCER, "--motion", SWAY, "--voxel", "0.5", "--skip-existing",
                      "--grids", "density", "-o", out)
        self.assertIn("skipped", r.stderr)
        self.assertEqual(os.path.getmtime(self.path("s.0001.vdb")), before)
        self.assertEqual(len(glob.glob(self.path("s.*.vdb"))), 5)

    def test_grids_option_selects_and_half_shrinks(self):
        self.bake(DANCER, "--voxel", "0.25", "--grids", "density", "-o", self.path("d.vdb"))
        self.bake(DANCER, "--voxel", "0.25", "--grids", "density", "--half",
                  "-o", self.path("h.vdb"))
        info = json.loads(self.ok("info", self.path("h.vdb"), "--json").stdout)
        self.assertEqual([g["name"] for g in info["grids"]], ["density"])
        self.assertTrue(info["grids"][0]["half"])
        self.assertLess(os.path.getsize(self.path("h.vdb")), os.path.getsize(self.path("d.vdb")))

    def test_missing_directories_are_created(self):
        self.bake(COLLISION, "--voxel", "0.2", "-o", self.path("a/b/c.vdb"))
        self.assertTrue(os.path.exists(self.path("a/b/c.vdb")))


class RenderedByOpenVDB(Bake):
    def test_vdb_render_shows_the_fog_as_the_objects(self):
        """OpenVDB's own volume renderer, with no remapping, shows `density` as the two balls
        (their analytic silhouette, discs of r_iso 2.165 at x = -1.5 and 1.5), not as the
        cloud of their areas of influence (radius 4, three times the area)."""
        path = self.path("two.vdb")
        self.bake(COLLISION, "--voxel", "0.05", "--grids", "density", "-o", path)
        w, h, frame = 240, 160, 12.0
        image = self.path("two.ppm")
        r = run("vdb_render", path, image, "-name", "density", "-camera", "ortho", "-frame",
                str(frame), "-res", f"{w}x{h}", "-translate", "0,0,30", "-lookat", "0,0,0",
                "-absorb", "5,5,5", "-scatter", "5,5,5", "-light", "0,0,1,1,1,1", "-gain", "0")
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        with open(image, "rb") as f:
            magic, size, _, pixels = f.read().split(b"\n", 3)
        self.assertEqual((magic, size), (b"P6", f"{w} {h}".encode()))
        brightest = max(pixels)
        self.assertGreater(brightest, 50)
        lit = wrong = expected = 0
        for j in range(h):
            for i in range(w):
                x = (i + 0.5) / w * frame - frame / 2
                y = frame * h / w / 2 - (j + 0.5) / w * frame
                inside = min(math.hypot(x - 1.5, y), math.hypot(x + 1.5, y)) < 2.165
                on = pixels[3 * (j * w + i)] > brightest / 2
                lit += on
                expected += inside
                wrong += on != inside
        # The fog's two-voxel ramp makes the edge up to a voxel wider (about 6% of pixels).
        self.assertLess(wrong, 0.08 * expected, (lit, expected))
        self.assertLess(abs(lit - expected), 0.08 * expected)


class FilmFrames(Bake):
    """Film conventions: 1001-style numbers, fps, velocities from the animation, threads."""

    @classmethod
    def setUpClass(cls):
        cls.shots = cls.class_dir()
        cls.out = os.path.join(cls.shots, "jump.####.vdb")
        r = clay("bake", STICKLEG, "--anim", JUMP, "--frames", "4-6", "--voxel", "0.2",
                 "--frame-offset", "1001", "--fps", "30", "--grids", "density,vel,surface",
                 "-o", cls.out)
        assert r.returncode == 0, r.stderr
        cls.stderr = r.stderr

    def shot(self, name):
        return os.path.join(self.shots, name)

    def test_files_are_numbered_from_the_offset_and_say_both_numbers(self):
        names = sorted(os.listdir(self.shots))
        self.assertEqual(names, ["jump.1005.vdb", "jump.1006.vdb", "jump.1007.vdb"])
        for i, name in enumerate(names):
            meta = vdb.readMetadata(self.shot(name))
            self.assertEqual(meta["frame"], 1005 + i)
            self.assertEqual(meta["clay_animation_frame"], 4 + i)
            self.assertEqual(meta["fps"], 30.0)
        self.assertIn("frame 1005:", self.stderr)

    def test_vel_is_the_motion_between_frames_in_units_per_second(self):
        # The jump moves Stickleg: its velocity is a displacement per frame times 30.
        vel = vdb.read(self.shot("jump.1006.vdb"), "vel")
        speeds = [sum(c * c for c in v["value"]) ** 0.5 for v in vel.iterOnValues()]
        self.assertGreater(max(speeds), 0.0)
        # Slower at 24 fps by exactly 24/30 (the same displacements, another rate).
        self.bake(STICKLEG, "--anim", JUMP, "--frames", "5", "--voxel", "0.2", "--fps", "24",
                  "--grids", "vel", "-o", self.path("slow.vdb"))
        slow = vdb.read(self.path("slow.vdb"), "vel").getConstAccessor()
        for v in list(vel.iterOnValues())[::97]:
            for a, b in zip(slow.getValue(v["min"]), v["value"]):
                self.assertAlmostEqual(a, b * 24 / 30, delta=1e-4 * (1 + abs(b)))

    def test_mesh_and_render_name_the_files_frame(self):
        r = self.ok("mesh", self.shot("jump.1006.vdb"), "-o", self.path("m.ply"))
        self.assertIn("frame 1006", r.stderr)

    def test_one_thread_gives_the_same_grids(self):
        self.bake(STICKLEG, "--anim", JUMP, "--frames", "5", "--voxel", "0.2", "--threads", "1",
                  "--frame-offset", "1001", "--fps", "30", "--grids", "density,vel,surface",
                  "-o", self.path("one.vdb"))
        for name in ("density", "vel", "surface"):
            a = vdb.read(self.path("one.vdb"), name)
            b = vdb.read(self.shot("jump.1006.vdb"), name)
            self.assertEqual(a.activeVoxelCount(), b.activeVoxelCount())
            acc = b.getConstAccessor()
            for v in a.iterOnValues():
                self.assertEqual(v["value"], acc.getValue(v["min"]))

    def test_frames_past_the_animation_are_a_usage_error(self):
        r = self.fails(2, "bake", STICKLEG, "--anim", JUMP, "--frames", "40-41", "--voxel", "0.5",
                       "-o", self.path("late.#.vdb"), no_stdout=True)
        self.assertIn("40", r.stderr)
        self.assertEqual(os.listdir(self.dir), [])


class Refusals(Bake):
    def test_over_max_voxels_refuses_before_writing_and_says_what_fits(self):
        # 3M voxels (144 MB): the Dancer's trees take about 60 MB at any voxel size (their
        # internal nodes), so 1M (48 MB), as here before the estimate counted them, fits
        # nothing (test_a_budget_below_the_trees_themselves_fits_no_voxel_size).
        r = self.fails(4, "bake", DANCER, "--voxel", "0.05", "--max-voxels", "3000000",
                       "-o", self.path("big.vdb"))
        self.assertIn("--max-voxels 3000000", r.stderr)
        self.assertIn("a voxel size of", r.stderr)
        self.assertEqual(os.listdir(self.dir), [])
        size = float(r.stderr.split("a voxel size of ")[1].split()[0])
        self.bake(DANCER, "--voxel", str(size), "--max-voxels", "3000000",
                  "--grids", "density", "-o", self.path("fits.vdb"))

    def test_a_budget_below_the_trees_themselves_fits_no_voxel_size(self):
        r = self.fails(4, "bake", DANCER, "--voxel", "0.05", "--max-voxels", "100000",
                       "-o", self.path("big.vdb"))
        self.assertIn("no voxel size fits", r.stderr)
        self.assertEqual(os.listdir(self.dir), [])

    def test_bad_values_are_usage_errors(self):
        cases = [
            ("--voxel", "0", "-o", "x.vdb"),
            ("--voxel", "0.5", "-o", "x.obj"),
            ("--voxel", "0.5", "--frames", "1-3", "-o", "x.vdb"),        # no frame number
            ("--voxel", "0.5", "--frames", "1-3", "-o", "x.##.y.vdb"),   # not before .vdb
            ("--voxel", "0.5", "--frames", "3-1", "-o", "x.#.vdb"),
            ("--voxel", "0.5", "--frames", "a-b", "-o", "x.#.vdb"),
            ("--voxel", "0.5", "--grids", "densty", "-o", "x.vdb"),
            ("--voxel", "0.5", "--motion", SWAY, "--frames", "1-9", "-o", "x.#.vdb"),
        ]
        for args in cases:
            with self.subTest(args=args):
                r = self.fails(2, "bake", DANCER, *[a if not a.startswith("x.") else self.path(a)
                                                    for a in args], no_stdout=True)
                self.assertTrue(r.stderr.strip(), args)
        self.assertEqual(os.listdir(self.dir), [])

    def test_unreadable_inputs_are_io_errors_and_script_errors_input_errors(self):
        self.fails(3, "bake", self.path("missing.model"), "--voxel", "1", "-o",
                   self.path("x.vdb"))
        bad = self.path("bad.jsonl")
        with open(bad, "w") as f:
            f.write('{"model": "dancer"}\n{"frame": 1, "primitives": [{"component": '
                    '"Dancer/haed", "index": 0, "center": [0,0,0], "radius": 1, '
                    '"strength": 1}]}\n')
        r = self.fails(1, "bake", DANCER, "--motion", bad, "--voxel", "1", "-o",
                       self.path("x.#.vdb"))
        self.assertIn("bad.jsonl:2:", r.stderr)
        self.assertIn("Dancer/head", r.stderr)
        self.assertFalse(glob.glob(self.path("x.*")))

    def test_interrupted_bake_leaves_only_complete_frames(self):
        out = self.path("int.####.vdb")
        # Interrupted 0.3 s after the first frame is written, most likely inside the next.
        code, err = interrupt("bake", DANCER, "--motion", SWAY, "--voxel", "0.2", "--full",
                              "-o", out, ready=lambda _: glob.glob(self.path("int.*.vdb")),
                              after=0.3)
        self.assertIn(code, (0, 128 + signal.SIGINT), err)
        self.assertEqual(self.leftovers(), [])
        for f in glob.glob(self.path("int.*.vdb")):
            self.assertGreater(vdb.read(f, "density").activeVoxelCount(), 0)


class Help(Case):
    def test_bake_help_explains_every_option(self):
        r = self.ok("bake", "--help")
        for word in ("MODEL", "--anim", "--motion", "--frames", "--voxel", "--output", "--grids",
                     "--half", "--full", "--skip-existing", "--max-voxels", "--half-width", "--fps",
                     "--frame-offset", "--threads"):
            self.assertIn(word, r.stdout)


if __name__ == "__main__":
    unittest.main()
