# SPDX-License-Identifier: Apache-2.0
"""Tests of the `clay` command line: options, output formats, exit codes, diagnostics.

Run by CTest with CLAY (the binary) and CLAY_SOURCE_DIR in the environment.
"""
import json
import os
import unittest

from clay_support import EXAMPLES, Case, clay

DANCER = os.path.join(EXAMPLES, "dancer.model")
SEGMENTS = os.path.join(EXAMPLES, "segments.model")


class Help(Case):
    def test_help_lists_subcommands_and_exit_status(self):
        r = self.ok("--help")
        for word in ("info", "field", "Exit status"):
            self.assertIn(word, r.stdout)

    def test_every_subcommand_explains_its_options(self):
        expected = {"info": ["FILE", "--json"], "field": ["FILE", "--at", "--points", "--json",
                                                          "--blending"]}
        for cmd, words in expected.items():
            r = self.ok(cmd, "--help")
            for w in words:
                self.assertIn(w, r.stdout, f"{cmd} --help lacks {w}")

    def test_version_names_the_libraries(self):
        r = self.ok("--version")
        for lib in ("clay ", "OpenVDB", "Embree", "TetGen", "VTK"):
            self.assertIn(lib, r.stdout)

    def test_no_subcommand_is_a_usage_error(self):
        self.fails(2, no_stdout=True)

    def test_unknown_option_is_a_usage_error(self):
        self.fails(2, "info", DANCER, "--jsno")


class InfoJson(Case):
    @classmethod
    def setUpClass(cls):
        r = clay("info", DANCER, "--json")
        assert r.returncode == 0, r.stderr
        cls.doc = json.loads(r.stdout)

    def test_schema(self):
        d = self.doc
        self.assertEqual(d["iso"], 0.8)
        self.assertEqual([o["name"] for o in d["objects"]], ["Dancer"])
        comps = d["objects"][0]["components"]
        self.assertEqual(len(comps), 31)
        for c in comps:
            self.assertTrue(c["name"].startswith("Dancer/"))
            self.assertIsInstance(c["joint"], bool)
            for p in c["primitives"]:
                self.assertEqual(len(p["center"]), 3)
                self.assertEqual(p["potential"], "pov")
                self.assertNotIn("segment_end", p)
                self.assertGreater(p["radius"], 0)

    def test_world_space_and_instances(self):
        comps = {c["name"]: c for c in self.doc["objects"][0]["components"]}
        self.assertEqual(comps["Dancer/head"]["primitives"][0]["center"], [-1.5, 16.5, 0.0])
        self.assertEqual(comps["Dancer/l_foot"]["primitives"][2]["center"], [-3.0, -23.5, -4.0])
        for n in ("Dancer/low_neck#1", "Dancer/low_neck#2", "Dancer/low_neck#3",
                  "Dancer/groin#1", "Dancer/groin#2"):
            self.assertTrue(comps[n]["joint"], n)
        self.assertFalse(comps["Dancer/torso"]["joint"])

    def test_blendable_pairs_are_joint_link_pairs_and_the_neck(self):
        pairs = self.doc["blendable"]
        self.assertEqual(len(pairs), 32)  # two links per `between` line, and two lines
        self.assertIn(["Dancer/l_upper_arm", "Dancer/low_neck#2"], pairs)
        comps = {c["name"]: c for c in self.doc["objects"][0]["components"]}
        # The script's `blendable` lines: the neck blends with the head and the torso
        # (docs/decisions.md 90); every other pair is a joint and one of its links.
        necks = [p for p in pairs if "Dancer/neck" in p and not any(comps[n]["joint"] for n in p)]
        self.assertEqual(sorted(map(sorted, necks)),
                         [["Dancer/head", "Dancer/neck"], ["Dancer/neck", "Dancer/torso"]])
        for a, b in pairs:
            if [a, b] not in necks:
                self.assertNotEqual(comps[a]["joint"], comps[b]["joint"])

    def test_segments_have_an_end(self):
        r = self.ok("info", SEGMENTS, "--json")
        prims = [p for o in json.loads(r.stdout)["objects"] for c in o["components"]
                 for p in c["primitives"]]
        kinds = {p["potential"] for p in prims}
        self.assertEqual(kinds, {"pov", "wyvill", "nishimura", "blinn"})
        segs = [p for p in prims if "segment_end" in p]
        self.assertEqual(len(segs), 3)
        self.assertEqual(segs[0]["center"], [-6.0, 8.0, 0.0])
        self.assertEqual(segs[0]["segment_end"], [6.0, 8.0, 0.0])

    def test_text_summary(self):
        r = self.ok("info", DANCER)
        for s in ("31 components", "71 primitives", "Dancer/low_neck#2", "anchor Dancer/waist",
                  "blendable pairs (32", "bounds"):
            self.assertIn(s, r.stdout)
        self.assertEqual(r.stderr, "")


class Field(Case):
    def test_json_at_points(self):
        r = self.ok("field", DANCER, "--at", "0,0,0", "--at", "30,0,0", "--json")
        out = json.loads(r.stdout)
        self.assertEqual(len(out), 2)
        self.assertEqual(out[0]["p"], [0.0, 0.0, 0.0])
        self.assertEqual(out[0]["component"], "Dancer/torso")
        self.assertAlmostEqual(out[0]["value"], 3.475, places=12)
        self.assertEqual(len(out[0]["gradient"]), 3)
        self.assertIsNone(out[1]["component"])
        self.assertEqual(out[1]["value"], 0.0)

    def test_points_file_agrees_with_at_and_text_has_full_precision(self):
        pts = self.write("probe.pts", "# probe\n-3 -20 0\n\n0.5, 17.25, 0.125  # with commas\n")
        a = json.loads(self.ok("field", DANCER, "--points", pts, "--json").stdout)
        b = json.loads(self.ok("field", DANCER, "--at", "-3,-20,0", "--at", "0.5,17.25,0.125",
                               "--json").stdout)
        self.assertEqual(a, b)
        text = self.ok("field", DANCER, "--points", pts).stdout.splitlines()
        self.assertTrue(text[0].startswith("#"))
        values = [float(line.split()[3]) for line in text[1:]]
        self.assertEqual(values, [p["value"] for p in a])  # %.17g round-trips

    def test_naive_blending_differs_only_where_blendables_collide(self):
        sc = os.path.join(EXAMPLES, "self-collision.model")
        at = ["--at", "0,0.5,0"]
        cond = json.loads(self.ok("field", sc, *at, "--json").stdout)[0]["value"]
        naive = json.loads(self.ok("field", sc, *at, "--json", "--blending", "naive").stdout)[0]
        self.assertGreater(naive["value"], cond)

    def test_bad_point_is_a_usage_error(self):
        for bad in ("1,2", "1,2,x", "1,2,nan", ""):
            with self.subTest(point=bad):
                self.fails(2, "field", DANCER, "--at", bad, no_stdout=True)

    def test_no_point_is_a_usage_error(self):
        self.fails(2, "field", DANCER)

    def test_bad_points_file_names_line_and_column(self):
        pts = self.write("bad.pts", "1 2 3\n4 five 6\n")
        r = self.fails(1, "field", DANCER, "--points", pts, no_stdout=True)
        self.assertTrue(r.stderr.startswith(f"{pts}:2:3: expected a number"), r.stderr)


class Errors(Case):
    def test_script_error_exit_1_with_location_caret_and_nothing_on_stdout(self):
        model = self.write("bad.model",
                           "iso 0.5\nobject O\n  component a\n    pont (0,0,0) POV 1 1\nend\n")
        for cmd in (["info", model], ["field", model, "--at", "0,0,0"]):
            with self.subTest(cmd=cmd[0]):
                r = self.fails(1, *cmd, no_stdout=True)
                lines = r.stderr.splitlines()
                self.assertTrue(lines[0].startswith(f"{model}:4:5: "), lines[0])
                self.assertIn("did you mean 'point'?", lines[0])
                self.assertEqual(lines[1].strip(), "pont (0,0,0) POV 1 1")
                self.assertEqual(lines[2].index("^"), lines[1].index("pont"))

    def test_missing_file_is_an_io_error(self):
        r = self.fails(3, "info", "/nonexistent/x.model")
        self.assertIn("/nonexistent/x.model", r.stderr)


if __name__ == "__main__":
    unittest.main()
