# SPDX-License-Identifier: Apache-2.0
"""The rooms' dependencies point one way, towards the model (README, Layout): every
#include "room/..." in a room's sources names the room itself or a room it may depend on,
and the model (core/) includes none of the pipeline's libraries."""
import os
import re
import unittest

SRC = os.environ.get("CLAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))

# room -> rooms it may include (besides itself).
ALLOWED = {
    "core": set(),
    "anim": {"core"},
    "io": {"core"},
    "frames": {"core", "io"},
    "vdb": {"core", "io", "frames"},
    "render": {"core", "io"},
    "tet": {"core", "io", "frames", "vdb"},
    "pipeline": {"core", "anim", "io", "frames", "vdb"},
    "viewer": {"core", "io", "frames", "vdb", "render", "tet"},
    "cli": {"core", "anim", "io", "frames", "vdb", "render", "tet", "pipeline", "viewer"},
    # The Python module binds the pipeline and what the command line offers, and runs the
    # command line.
    "python": {"core", "anim", "io", "frames", "vdb", "render", "tet", "pipeline", "viewer",
               "cli"},
}
# Libraries a room may not include even indirectly through its own headers.
FOREIGN = {
    "core": ("openvdb/", "embree3/", "vtk", "OpenImageIO/", "tetgen.h", "tbb/"),
    "anim": ("openvdb/", "embree3/", "vtk", "OpenImageIO/", "tetgen.h"),
    "io": ("openvdb/", "embree3/", "vtk", "OpenImageIO/", "tetgen.h"),
}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)


def sources(room):
    folder = os.path.join(SRC, room)
    for name in sorted(os.listdir(folder)):
        if name.endswith((".h", ".cpp", ".inc")):
            with open(os.path.join(folder, name), encoding="utf-8") as f:
                yield name, f.read()


class Layout(unittest.TestCase):
    def test_rooms_include_only_what_they_may(self):
        for room, allowed in ALLOWED.items():
            for name, text in sources(room):
                for inc in INCLUDE.findall(text):
                    target = inc.split("/")[0]
                    if target in ALLOWED and target != room:
                        self.assertIn(target, allowed, f"{room}/{name} includes {inc}")

    def test_model_and_animation_keep_out_of_the_pipeline_libraries(self):
        for room, banned in FOREIGN.items():
            for name, text in sources(room):
                for inc in INCLUDE.findall(text):
                    self.assertFalse(inc.startswith(banned), f"{room}/{name} includes {inc}")

    def test_every_room_is_a_library_with_its_own_namespace(self):
        for room in ALLOWED:
            with open(os.path.join(SRC, room, "CMakeLists.txt"), encoding="utf-8") as f:
                cmake = f.read()
            self.assertRegex(cmake, r"(add_(library|executable)|nanobind_add_module)\(clay", room)
            namespace = "clay" if room == "core" else f"clay::{room}"
            for name, text in sources(room):
                if name.endswith(".h") and "namespace" in text:
                    self.assertRegex(text, rf"namespace {re.escape(namespace)}\b", f"{room}/{name}")

    def test_tests_mirror_the_rooms(self):
        for room in os.listdir(os.path.join(SRC, "tests")):
            folder = os.path.join(SRC, "tests", room)
            # Not rooms: test data, the layout check itself, shared test helpers, and the
            # tests of the figures and the benchmarks.
            if os.path.isdir(folder) and room not in ("data", "deps", "support", "figures",
                                                      "bench"):
                self.assertIn(room, ALLOWED, f"tests/{room} has no room of that name")


if __name__ == "__main__":
    unittest.main()
