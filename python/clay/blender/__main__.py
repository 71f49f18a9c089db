# SPDX-License-Identifier: Apache-2.0
"""python -m clay.blender: see clay.blender._cli."""
import sys

from ._cli import main

sys.exit(main())
