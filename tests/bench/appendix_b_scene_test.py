# SPDX-License-Identifier: Apache-2.0
"""clay_appendix_b_bench --write-scene writes the Appendix B animation it times (Figs B.3,
B.5): the model's primitives are the motion cache's frame 0, each later frame moves exactly
`moved` primitives by 1 to 2 units, the same seeds give the same files, clay reads them, and
bad arguments or an unwritable directory leave nothing behind.

BENCH is the bench binary, by default the one beside CLAY's build (build/bench/)."""
import math
import os
import re
import unittest

from clay_support import CLAY, Case, clay, read_cache, run

BENCH = os.environ.get(
    "BENCH", os.path.join(os.path.dirname(CLAY), "..", "bench", "clay_appendix_b_bench"))
POINT = re.compile(r"^\s*point \(([^,]+),([^,]+),([^)]+)\) POV (\S+) (\S+)$")


def model_points(path):
    """(centre, radius, strength) of each point line of a modelling script."""
    with open(path) as f:
        matches = [POINT.match(line) for line in f]
    return [((float(m[1]), float(m[2]), float(m[3])), float(m[4]), float(m[5]))
            for m in matches if m]


class WriteScene(Case):
    COUNT, RADIUS, MOVED, FRAMES = 16, 25, 5, 4

    @classmethod
    def setUpClass(cls):
        cls.out = cls.class_dir()
        cls.result = run(BENCH, "--write-scene", cls.out, "--count", str(cls.COUNT), "--radius",
                         str(cls.RADIUS), "--moved", str(cls.MOVED), "--frames", str(cls.FRAMES))
        cls.model = os.path.join(cls.out, "scene.model")
        cls.cache = os.path.join(cls.out, "scene.motion.jsonl")

    def test_it_writes_the_model_and_the_cache_and_times_nothing(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        self.assertEqual(self.result.stdout, "")
        self.assertEqual(sorted(os.listdir(self.out)), ["scene.model", "scene.motion.jsonl"])

    def test_the_model_is_the_first_frame_bit_for_bit(self):
        points = model_points(self.model)
        self.assertEqual(len(points), self.COUNT)
        header, frames = read_cache(self.cache)
        self.assertEqual(header["iso"], 0.5)
        self.assertEqual([f["frame"] for f in frames], list(range(self.FRAMES + 1)))
        first = frames[0]["primitives"]
        self.assertEqual([tuple(p["center"]) for p in first], [c for c, _, _ in points])
        for p, (centre, radius, strength) in zip(first, points):
            self.assertEqual((p["radius"], p["strength"]), (radius, strength))
            self.assertEqual((radius, strength), (self.RADIUS, 1.0))
            self.assertTrue(all(25 <= x <= 75 for x in centre), centre)

    def test_each_frame_moves_the_given_number_by_one_to_two_units(self):
        _, frames = read_cache(self.cache)
        for before, after in zip(frames, frames[1:]):
            moved = [i for i, (a, b) in enumerate(zip(before["primitives"], after["primitives"]))
                     if a["center"] != b["center"]]
            self.assertEqual(len(moved), self.MOVED)
            self.assertEqual(sorted(i for _, i in after["changed"]), moved)
            for i in moved:
                step = math.dist(before["primitives"][i]["center"], after["primitives"][i]["center"])
                self.assertTrue(1 - 1e-9 <= step <= 2 + 1e-9, step)

    def test_the_same_seeds_write_the_same_files(self):
        again = self.path("again")
        os.mkdir(again)
        r = run(BENCH, "--write-scene", again, "--count", str(self.COUNT), "--radius",
                str(self.RADIUS), "--moved", str(self.MOVED), "--frames", str(self.FRAMES))
        self.assertEqual(r.returncode, 0, r.stderr)
        for name in ("scene.model", "scene.motion.jsonl"):
            with open(os.path.join(self.out, name), "rb") as a, \
                    open(os.path.join(again, name), "rb") as b:
                self.assertEqual(a.read(), b.read(), name)

    def test_clay_bakes_them_and_vdb_print_reads_the_frames(self):
        pattern = self.path("b.####.vdb")
        r = clay("bake", self.model, "--motion", self.cache, "--voxel", "4", "-o", pattern, "-q")
        self.assertEqual(r.returncode, 0, r.stderr)
        last = self.path(f"b.{self.FRAMES:04d}.vdb")
        self.assertEqual(len(os.listdir(self.dir)), self.FRAMES + 1)
        printed = run("vdb_print", "-l", last)
        self.assertEqual(printed.returncode, 0, printed.stderr)
        self.assertIn("density", printed.stdout)


class BadArguments(Case):
    def test_an_empty_scene_is_a_usage_error(self):
        r = run(BENCH, "--write-scene", self.dir, "--count", "-3")
        self.assertEqual(r.returncode, 2)
        self.assertIn("usage", r.stderr)
        self.assertEqual(os.listdir(self.dir), [])

    def test_a_directory_that_is_not_there_is_an_error_naming_it(self):
        missing = self.path("missing")
        r = run(BENCH, "--write-scene", missing, "--count", "4", "--moved", "2", "--frames", "1")
        self.assertEqual(r.returncode, 1)
        self.assertIn(missing, r.stderr)
        self.assertFalse(os.path.exists(missing))


if __name__ == "__main__":
    unittest.main()
