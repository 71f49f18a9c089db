"""Tests of the `clay` command line: options, output formats, exit codes, diagnostics.

Run by CTest with CLAY (the binary) and CLAY_SOURCE_DIR in the environment.
"""
import json
import os
import subprocess
import tempfile
import unittest

CLAY = os.environ.get("CLAY", "clay")
SRC = os.environ.get("CLAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
DANCER = os.path.join(SRC, "examples", "dancer.model")
SEGMENTS = os.path.join(SRC, "examples", "segments.model")


def clay(*args):
    return subprocess.run([CLAY, *args], capture_output=True, text=True, timeout=60)


class Help(unittest.TestCase):
    def test_help_lists_subcommands_and_exit_status(self):
        r = clay("--help")
        self.assertEqual(r.returncode, 0)
        for word in ("info", "field", "Exit status"):
            self.assertIn(word, r.stdout)

    def test_every_subcommand_explains_its_options(self):
        expected = {"info": ["FILE", "--json"], "field": ["FILE", "--at", "--points", "--json",
                                                          "--blending"]}
        for cmd, words in expected.items():
            r = clay(cmd, "--help")
            self.assertEqual(r.returncode, 0, cmd)
            for w in words:
                self.assertIn(w, r.stdout, f"{cmd} --help lacks {w}")

    def test_version_names_the_libraries(self):
        r = clay("--version")
        self.assertEqual(r.returncode, 0)
        for lib in ("clay ", "OpenVDB", "Embree", "TetGen", "VTK"):
            self.assertIn(lib, r.stdout)

    def test_no_subcommand_is_a_usage_error(self):
        r = clay()
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stdout, "")

    def test_unknown_option_is_a_usage_error(self):
        r = clay("info", DANCER, "--jsno")
        self.assertEqual(r.returncode, 2)


class InfoJson(unittest.TestCase):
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
        self.assertEqual(comps["Dancer/head"]["primitives"][0]["center"], [-1.5, 17.5, 0.0])
        self.assertEqual(comps["Dancer/l_foot"]["primitives"][2]["center"], [-3.0, -23.5, -4.0])
        for n in ("Dancer/low_neck#1", "Dancer/low_neck#2", "Dancer/low_neck#3",
                  "Dancer/groin#1", "Dancer/groin#2"):
            self.assertTrue(comps[n]["joint"], n)
        self.assertFalse(comps["Dancer/torso"]["joint"])

    def test_blendable_pairs_are_joint_link_pairs(self):
        pairs = self.doc["blendable"]
        self.assertEqual(len(pairs), 30)
        self.assertIn(["Dancer/l_upper_arm", "Dancer/low_neck#2"], pairs)
        comps = {c["name"]: c for c in self.doc["objects"][0]["components"]}
        for a, b in pairs:
            self.assertNotEqual(comps[a]["joint"], comps[b]["joint"])

    def test_segments_have_an_end(self):
        r = clay("info", SEGMENTS, "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        prims = [p for o in json.loads(r.stdout)["objects"] for c in o["components"]
                 for p in c["primitives"]]
        kinds = {p["potential"] for p in prims}
        self.assertEqual(kinds, {"pov", "wyvill", "nishimura", "blinn"})
        segs = [p for p in prims if "segment_end" in p]
        self.assertEqual(len(segs), 3)
        self.assertEqual(segs[0]["center"], [-6.0, 8.0, 0.0])
        self.assertEqual(segs[0]["segment_end"], [6.0, 8.0, 0.0])

    def test_text_summary(self):
        r = clay("info", DANCER)
        self.assertEqual(r.returncode, 0)
        for s in ("31 components", "71 primitives", "Dancer/low_neck#2", "anchor Dancer/waist",
                  "blendable pairs (30", "bounds"):
            self.assertIn(s, r.stdout)
        self.assertEqual(r.stderr, "")


class Field(unittest.TestCase):
    def test_json_at_points(self):
        r = clay("field", DANCER, "--at", "0,0,0", "--at", "30,0,0", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = json.loads(r.stdout)
        self.assertEqual(len(out), 2)
        self.assertEqual(out[0]["p"], [0.0, 0.0, 0.0])
        self.assertEqual(out[0]["component"], "Dancer/torso")
        self.assertAlmostEqual(out[0]["value"], 3.475, places=12)
        self.assertEqual(len(out[0]["gradient"]), 3)
        self.assertIsNone(out[1]["component"])
        self.assertEqual(out[1]["value"], 0.0)

    def test_points_file_agrees_with_at_and_text_has_full_precision(self):
        with tempfile.NamedTemporaryFile("w", suffix=".pts", delete=False) as f:
            f.write("# probe\n-3 -20 0\n\n0.5, 17.25, 0.125  # with commas\n")
        try:
            a = json.loads(clay("field", DANCER, "--points", f.name, "--json").stdout)
            b = json.loads(clay("field", DANCER, "--at", "-3,-20,0", "--at", "0.5,17.25,0.125",
                                "--json").stdout)
            self.assertEqual(a, b)
            text = clay("field", DANCER, "--points", f.name).stdout.splitlines()
            self.assertTrue(text[0].startswith("#"))
            values = [float(line.split()[3]) for line in text[1:]]
            self.assertEqual(values, [p["value"] for p in a])  # %.17g round-trips
        finally:
            os.unlink(f.name)

    def test_naive_blending_differs_only_where_blendables_collide(self):
        sc = os.path.join(SRC, "examples", "self-collision.model")
        at = ["--at", "0,0.5,0"]
        cond = json.loads(clay("field", sc, *at, "--json").stdout)[0]["value"]
        naive = json.loads(clay("field", sc, *at, "--json", "--blending", "naive").stdout)[0]
        self.assertGreater(naive["value"], cond)

    def test_bad_point_is_a_usage_error(self):
        for bad in ("1,2", "1,2,x", "1,2,nan", ""):
            r = clay("field", DANCER, "--at", bad)
            self.assertEqual(r.returncode, 2, bad)
            self.assertEqual(r.stdout, "")

    def test_no_point_is_a_usage_error(self):
        self.assertEqual(clay("field", DANCER).returncode, 2)

    def test_bad_points_file_names_line_and_column(self):
        with tempfile.NamedTemporaryFile("w", suffix=".pts", delete=False) as f:
            f.write("1 2 3\n4 five 6\n")
        try:
            r = clay("field", DANCER, "--points", f.name)
            self.assertEqual(r.returncode, 1)
            self.assertTrue(r.stderr.startswith(f"{f.name}:2:3: expected a number"), r.stderr)
            self.assertEqual(r.stdout, "")
        finally:
            os.unlink(f.name)


class Errors(unittest.TestCase):
    def test_script_error_exit_1_with_location_caret_and_nothing_on_stdout(self):
        with tempfile.NamedTemporaryFile("w", suffix=".model", delete=False) as f:
            f.write("iso 0.5\nobject O\n  component a\n    pont (0,0,0) POV 1 1\nend\n")
        try:
            for cmd in (["info", f.name], ["field", f.name, "--at", "0,0,0"]):
                r = clay(*cmd)
                self.assertEqual(r.returncode, 1)
                self.assertEqual(r.stdout, "")
                lines = r.stderr.splitlines()
                self.assertTrue(lines[0].startswith(f"{f.name}:4:5: "), lines[0])
                self.assertIn("did you mean 'point'?", lines[0])
                self.assertEqual(lines[1].strip(), "pont (0,0,0) POV 1 1")
                self.assertEqual(lines[2].index("^"), lines[1].index("pont"))
        finally:
            os.unlink(f.name)

    def test_missing_file_is_an_io_error(self):
        r = clay("info", "/nonexistent/x.model")
        self.assertEqual(r.returncode, 3)
        self.assertIn("/nonexistent/x.model", r.stderr)


if __name__ == "__main__":
    unittest.main()
