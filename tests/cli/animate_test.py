"""`clay animate` (motion caches from animation scripts) and `clay bake --anim`.

Run by CTest with CLAY (the binary) and CLAY_SOURCE_DIR in the environment.
"""
import filecmp
import json
import math
import os
import signal
import subprocess
import tempfile
import unittest

CLAY = os.environ.get("CLAY", "clay")
SRC = os.environ.get("CLAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(SRC, "examples")
DANCER = os.path.join(EXAMPLES, "dancer.model")
JUMP = os.path.join(EXAMPLES, "dancer-jump.anim")
# The project's transcription of Fig 4.11, copied from the thesis material into examples/
# (tests/core/anim_parser_test.cpp checks the copy when the material is at hand).
THESIS_JUMP = os.path.join(EXAMPLES, "dancer-jump.anim")
TRIPOD = os.path.join(EXAMPLES, "tripod.model")
TRIPOD_ANIM = os.path.join(EXAMPLES, "tripod.anim")
STICKLEG = os.path.join(EXAMPLES, "stickleg.model")


def clay(*args, timeout=600):
    return subprocess.run([CLAY, *args], capture_output=True, text=True, timeout=timeout)


def read_cache(path):
    with open(path) as f:
        lines = [json.loads(line) for line in f if line.strip()]
    return lines[0], lines[1:]


class AnimateTestCase(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="clay-animate-")
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def animate(self, *args):
        r = clay("animate", *args)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r

    def assertFails(self, code, *args):
        r = clay(*args)
        self.assertEqual(r.returncode, code, r.stderr)
        self.assertEqual(r.stdout, "")
        return r


class DancerJump(AnimateTestCase):
    def test_writes_the_documented_format(self):
        out = self.path("jump.jsonl")
        self.animate(DANCER, JUMP, "-o", out, "-q")
        header, frames = read_cache(out)
        self.assertEqual(list(header), ["model", "iso", "connections"])
        self.assertEqual(header["iso"], 0.8)
        self.assertEqual([f["frame"] for f in frames], list(range(0, 8)))
        for f in frames:
            self.assertEqual(list(f), ["frame", "primitives", "changed"])
            for p in f["primitives"]:
                self.assertTrue({"component", "index", "center", "radius", "strength"} <= set(p))
        # Frame 0 is the rest pose; frame 1 lowers the waist by exactly 1 (times 1 1).
        rest = {(p["component"], p["index"]): p["center"] for p in frames[0]["primitives"]}
        waist = [p for p in frames[1]["primitives"] if p["component"] == "Dancer/waist"][0]
        before = rest[("Dancer/waist", 0)]
        self.assertAlmostEqual(waist["center"][1], before[1] - 1.0, places=12)
        self.assertEqual(frames[0]["changed"], [])
        self.assertIn(["Dancer/waist", 0], frames[1]["changed"])

    def test_the_thesis_transcription_runs(self):
        r = self.animate(DANCER, THESIS_JUMP, "-q")
        header, = [json.loads(r.stdout.splitlines()[0])]
        self.assertEqual(header["model"], DANCER)
        self.assertEqual(len(r.stdout.splitlines()), 1 + 8)

    def test_same_inputs_same_bytes(self):
        a, b = self.path("a.jsonl"), self.path("b.jsonl")
        self.animate(STICKLEG, os.path.join(EXAMPLES, "stickleg-jump.anim"), "-o", a, "-q")
        self.animate(STICKLEG, os.path.join(EXAMPLES, "stickleg-jump.anim"), "-o", b, "-q")
        self.assertTrue(filecmp.cmp(a, b, shallow=False))

    def test_a_chunk_equals_the_same_frames_of_a_full_run(self):
        full, part = self.path("full.jsonl"), self.path("part.jsonl")
        anim = os.path.join(EXAMPLES, "stickleg-samba.anim")
        self.animate(STICKLEG, anim, "-o", full, "-q")
        self.animate(STICKLEG, anim, "--frames", "5-8", "-o", part, "-q")
        with open(full) as f:
            full_lines = f.read().splitlines()
        with open(part) as f:
            part_lines = f.read().splitlines()
        self.assertEqual(part_lines[0], full_lines[0])
        self.assertEqual(part_lines[1:], full_lines[1 + 5:1 + 9])

    def test_progress_goes_to_stderr_and_data_to_stdout(self):
        r = self.animate(DANCER, JUMP)
        self.assertIn("frame 7:", r.stderr)
        self.assertIn("frames/s", r.stderr)
        self.assertTrue(r.stdout.startswith('{"model"'))


class Overrides(AnimateTestCase):
    def test_set_and_knob_change_the_cache(self):
        anim = os.path.join(EXAMPLES, "stickleg-jump.anim")
        base = self.animate(STICKLEG, anim, "-q").stdout
        heavier = self.animate(STICKLEG, anim, "-q", "--set", "gravity (0,-20,0)").stdout
        looser = self.animate(STICKLEG, anim, "-q", "--knob", "follow_through=0.8").stdout
        self.assertNotEqual(base, heavier)
        self.assertNotEqual(base, looser)
        # follow_through lowers flesh firmness: the flesh connections' ranges widen.
        def widths(text):
            header = json.loads(text.splitlines()[0])
            return [c["r_max"] - c["r_min"] for c in header["connections"]
                    if "/flesh" in c["b"][0]]
        self.assertTrue(all(l >= b - 1e-12 for l, b in zip(widths(looser), widths(base))))
        self.assertGreater(sum(widths(looser)), sum(widths(base)))


    def test_overrides_may_come_before_the_positionals(self):
        anim = os.path.join(EXAMPLES, "stickleg-jump.anim")
        after = self.animate(STICKLEG, anim, "-q", "--set", "damping 0.9").stdout
        before = self.animate("--set", "damping 0.9", STICKLEG, anim, "-q").stdout
        self.assertEqual(after, before)


class BadInput(AnimateTestCase):
    def write(self, name, text):
        p = self.path(name)
        with open(p, "w") as f:
            f.write(text)
        return p

    def test_unknown_limb_is_located_with_a_suggestion(self):
        anim = self.write("bad.anim", "object Dancer\ntimes 1 2\n  plane l_thihg (10,0)\nend\n")
        out = self.path("out.jsonl")
        r = self.assertFails(1, "animate", DANCER, anim, "-o", out)
        self.assertIn("bad.anim:3:9:", r.stderr)
        self.assertIn("did you mean 'l_thigh'", r.stderr)
        self.assertIn("^", r.stderr)
        self.assertFalse(os.path.exists(out))
        self.assertEqual(os.listdir(self.dir), ["bad.anim"])

    def test_bad_override_is_located_on_the_command_line(self):
        r = self.assertFails(1, "animate", DANCER, JUMP, "--set", "damping x")
        self.assertIn("--set:1:", r.stderr)

    def test_malformed_knob_is_a_usage_error(self):
        r = self.assertFails(2, "animate", DANCER, JUMP, "--knob", "follow_through")
        self.assertIn("NAME=K", r.stderr)

    def test_missing_script_is_an_io_error(self):
        self.assertFails(3, "animate", DANCER, self.path("missing.anim"))

    def test_bad_frames_is_a_usage_error(self):
        self.assertFails(2, "animate", DANCER, JUMP, "--frames", "5-2")

    def test_interrupted_run_leaves_no_file(self):
        out = self.path("long.jsonl")
        anim = os.path.join(EXAMPLES, "stickleg-samba.anim")
        proc = subprocess.Popen([CLAY, "animate", STICKLEG, anim, "--frames", "0-100000",
                                 "-o", out], stdout=subprocess.DEVNULL,
                                stderr=subprocess.PIPE, text=True)
        # Wait until it is writing (a few frames reported), then interrupt it.
        seen = 0
        for line in proc.stderr:
            seen += line.startswith("frame ")
            if seen >= 5:
                break
        proc.send_signal(signal.SIGINT)
        proc.communicate(timeout=60)
        self.assertEqual(proc.returncode, 128 + signal.SIGINT)
        self.assertEqual(os.listdir(self.dir), [])

    def test_help_explains_every_option(self):
        r = clay("animate", "--help")
        self.assertEqual(r.returncode, 0)
        for opt in ("--frames", "--output", "--set", "--knob", "--quiet"):
            self.assertIn(opt, r.stdout)


class BakeAnim(AnimateTestCase):
    def test_bake_anim_equals_baking_the_cache(self):
        cache = self.path("tripod.jsonl")
        self.animate(TRIPOD, TRIPOD_ANIM, "--frames", "0-3", "-o", cache, "-q")
        r1 = clay("bake", TRIPOD, "--anim", TRIPOD_ANIM, "--frames", "2-3", "--voxel", "0.1",
                  "-o", self.path("a/tripod.####.vdb"), "-q")
        self.assertEqual(r1.returncode, 0, r1.stderr)
        r2 = clay("bake", TRIPOD, "--motion", cache, "--frames", "2-3", "--voxel", "0.1",
                  "-o", self.path("b/tripod.####.vdb"), "-q")
        self.assertEqual(r2.returncode, 0, r2.stderr)
        import pyopenvdb as vdb
        for frame in (2, 3):
            a = self.path(f"a/tripod.{frame:04d}.vdb")
            b = self.path(f"b/tripod.{frame:04d}.vdb")
            for name in ("density", "surface", "Cd"):
                ga, gb = vdb.read(a, name), vdb.read(b, name)
                self.assertEqual(ga.activeVoxelCount(), gb.activeVoxelCount())
                self.assertEqual(ga.evalActiveVoxelBoundingBox(),
                                 gb.evalActiveVoxelBoundingBox())
                acc = gb.getConstAccessor()
                for item in ga.citerOnValues():
                    if item.count == 1:
                        self.assertEqual(item.value, acc.getValue(item.min), (name, item.min))

    def test_set_without_anim_is_a_usage_error(self):
        r = clay("bake", DANCER, "--voxel", "0.5", "-o", self.path("x.vdb"), "--set", "iterate 2")
        self.assertEqual(r.returncode, 2, r.stderr)


if __name__ == "__main__":
    unittest.main()
