"""examples/figures/make-all.sh makes every figure docs/figures.md shows, with Clay's own
commands (small panels here, to keep the suite quick).

Run by CTest with CLAY (the binary) and CLAY_SOURCE_DIR in the environment.
"""
import os
import re
import subprocess
import tempfile
import unittest

CLAY = os.environ.get("CLAY", "clay")
SRC = os.environ.get("CLAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


class Figures(unittest.TestCase):
    def test_make_all_writes_every_figure_of_the_docs(self):
        with open(os.path.join(SRC, "docs", "figures.md")) as f:
            wanted = sorted(set(re.findall(r"figures/(fig-[0-9a-z.\-]+\.png)", f.read())))
        self.assertGreater(len(wanted), 20)
        with tempfile.TemporaryDirectory(prefix="clay-figures-") as out:
            env = dict(os.environ, CLAY=CLAY, SIZE="240x180")
            r = subprocess.run([os.path.join(SRC, "examples", "figures", "make-all.sh"), out],
                               capture_output=True, text=True, env=env, timeout=1200)
            self.assertEqual(r.returncode, 0, r.stderr[-3000:])
            made = sorted(n for n in os.listdir(out) if n.endswith(".png"))
            self.assertEqual(made, wanted)
            for name in made:
                self.assertGreater(os.path.getsize(os.path.join(out, name)), 1000, name)


if __name__ == "__main__":
    unittest.main()
