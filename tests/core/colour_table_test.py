# SPDX-License-Identifier: Apache-2.0
"""core/colour_table.inc is what scripts/gen-colour-table.py makes of POV-Ray's colors.inc."""
import os
import subprocess
import sys
import unittest

SRC = os.environ.get("CLAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
COLORS_INC = "/usr/share/povray-3.7/include/colors.inc"


class ColourTable(unittest.TestCase):
    @unittest.skipUnless(os.path.exists(COLORS_INC), "povray-includes is not installed")
    def test_committed_table_matches_colors_inc(self):
        made = subprocess.check_output([sys.executable, os.path.join(SRC, "scripts",
                                                                     "gen-colour-table.py"),
                                        COLORS_INC], text=True)
        with open(os.path.join(SRC, "core", "colour_table.inc")) as f:
            self.assertEqual(made, f.read())


if __name__ == "__main__":
    unittest.main()
