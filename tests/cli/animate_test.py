# SPDX-License-Identifier: Apache-2.0
"""`clay animate` (motion caches from animation scripts) and `clay bake --anim`.

Run by CTest with CLAY (the binary) and CLAY_SOURCE_DIR in the environment.
"""
import filecmp
import os
import signal
import unittest

from clay_support import EXAMPLES, Case, interrupt, parse_cache, read_cache

DANCER = os.path.join(EXAMPLES, "dancer.model")
JUMP = os.path.join(EXAMPLES, "dancer-jump.anim")
# The project's transcription of Fig 4.11, copied from the thesis material into examples/
# (tests/core/anim_parser_test.cpp checks the copy when the material is at hand).
THESIS_JUMP = os.path.join(EXAMPLES, "dancer-jump.anim")
TRIPOD = os.path.join(EXAMPLES, "tripod.model")
TRIPOD_ANIM = os.path.join(EXAMPLES, "tripod.anim")
STICKLEG = os.path.join(EXAMPLES, "stickleg.model")


class Animate(Case):
    def animate(self, *args):
        return self.ok("animate", *args)


class DancerJump(Animate):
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
        header, _ = parse_cache(r.stdout)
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


class Overrides(Animate):
    def test_set_and_knob_change_the_cache(self):
        anim = os.path.join(EXAMPLES, "stickleg-jump.anim")
        base = self.animate(STICKLEG, anim, "-q").stdout
        heavier = self.animate(STICKLEG, anim, "-q", "--set", "gravity (0,-20,0)").stdout
        looser = self.animate(STICKLEG, anim, "-q", "--knob", "follow_through=0.8").stdout
        self.assertNotEqual(base, heavier)
        self.assertNotEqual(base, looser)
        # follow_through lowers flesh firmness: the flesh connections' ranges widen.
        def widths(text):
            header, _ = parse_cache(text)
            return [c["r_max"] - c["r_min"] for c in header["connections"]
                    if "/flesh" in c["b"][0]]
        self.assertTrue(all(l >= b - 1e-12 for l, b in zip(widths(looser), widths(base))))
        self.assertGreater(sum(widths(looser)), sum(widths(base)))


    def test_overrides_may_come_before_the_positionals(self):
        anim = os.path.join(EXAMPLES, "stickleg-jump.anim")
        after = self.animate(STICKLEG, anim, "-q", "--set", "damping 0.9").stdout
        before = self.animate("--set", "damping 0.9", STICKLEG, anim, "-q").stdout
        self.assertEqual(after, before)


class BadInput(Animate):
    def test_unknown_limb_is_located_with_a_suggestion(self):
        anim = self.write("bad.anim", "object Dancer\ntimes 1 2\n  plane l_thihg (10,0)\nend\n")
        out = self.path("out.jsonl")
        r = self.fails(1, "animate", DANCER, anim, "-o", out, no_stdout=True)
        self.assertIn("bad.anim:3:9:", r.stderr)
        self.assertIn("did you mean 'l_thigh'", r.stderr)
        self.assertIn("^", r.stderr)
        self.assertFalse(os.path.exists(out))
        self.assertEqual(os.listdir(self.dir), ["bad.anim"])

    def test_bad_override_is_located_on_the_command_line(self):
        r = self.fails(1, "animate", DANCER, JUMP, "--set", "damping x", no_stdout=True)
        self.assertIn("--set:1:", r.stderr)

    def test_malformed_knob_is_a_usage_error(self):
        r = self.fails(2, "animate", DANCER, JUMP, "--knob", "follow_through", no_stdout=True)
        self.assertIn("NAME=K", r.stderr)

    def test_missing_script_is_an_io_error(self):
        self.fails(3, "animate", DANCER, self.path("missing.anim"), no_stdout=True)

    def test_bad_frames_is_a_usage_error(self):
        self.fails(2, "animate", DANCER, JUMP, "--frames", "5-2", no_stdout=True)

    def test_interrupted_run_leaves_no_file(self):
        out = self.path("long.jsonl")
        anim = os.path.join(EXAMPLES, "stickleg-samba.anim")
        # Interrupted once it is writing (a few frames reported).
        code, err = interrupt("animate", STICKLEG, anim, "--frames", "0-100000", "-o", out,
                              ready=lambda lines: sum(l.startswith("frame ") for l in lines) >= 5)
        self.assertEqual(code, 128 + signal.SIGINT, err)
        self.assertEqual(self.leftovers(), [])  # the atomic writer's hidden temporary
        self.assertEqual(os.listdir(self.dir), [])

    def test_help_explains_every_option(self):
        r = self.ok("animate", "--help")
        for opt in ("--frames", "--output", "--set", "--knob", "--quiet"):
            self.assertIn(opt, r.stdout)


class BakeAnim(Animate):
    def test_bake_anim_equals_baking_the_cache(self):
        cache = self.path("tripod.jsonl")
        self.animate(TRIPOD, TRIPOD_ANIM, "--frames", "0-3", "-o", cache, "-q")
        self.ok("bake", TRIPOD, "--anim", TRIPOD_ANIM, "--frames", "2-3", "--voxel", "0.1",
                "-o", self.path("a/tripod.####.vdb"), "-q")
        self.ok("bake", TRIPOD, "--motion", cache, "--frames", "2-3", "--voxel", "0.1",
                "-o", self.path("b/tripod.####.vdb"), "-q")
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
        self.fails(2, "bake", DANCER, "--voxel", "0.5", "-o", self.path("x.vdb"), "--set",
                   "iterate 2")


if __name__ == "__main__":
    unittest.main()
