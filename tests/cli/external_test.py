# SPDX-License-Identifier: Apache-2.0
"""External subcommands, git-style: `clay NAME ARGS...` for a NAME that is none of clay's
own runs clay-NAME ARGS... (found beside clay or on PATH, never through a path compiled in),
with its exit status and output; an unknown NAME is a command-line error naming the places
searched and the nearest subcommand."""
import os
import shutil
import stat
import unittest

from clay_support import CLAY, Case, clay, run


class ExternalSubcommands(Case):
    def tool(self, name, body):
        path = self.write(f"clay-{name}", "#!/bin/sh\n" + body)
        os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR)
        return dict(os.environ, PATH=self.dir + os.pathsep + os.environ.get("PATH", ""))

    def test_a_tool_on_path_runs_with_the_arguments_and_its_status(self):
        env = self.tool("hello", 'printf "%s|" "$@"; echo "to stderr" >&2; exit 7\n')
        r = clay("hello", "a", "b c", "--flag", env=env)
        self.assertEqual(r.returncode, 7)
        self.assertEqual(r.stdout, "a|b c|--flag|")
        self.assertEqual(r.stderr, "to stderr\n")

    def test_the_process_is_replaced_as_git_does(self):
        env = self.tool("pid", 'echo "$PPID $0"\n')
        r = clay("pid", env=env)
        self.assertEqual(r.returncode, 0, r.stderr)
        parent, program = r.stdout.split()
        self.assertEqual(int(parent), os.getpid())  # clay's parent: clay itself became the tool
        self.assertTrue(program.endswith("clay-pid"))

    def test_the_tool_is_told_which_clay_ran_it(self):
        env = self.tool("which", 'echo "$CLAY_BINARY"\n')
        env["CLAY_BINARY"] = "/elsewhere/clay"  # an outer clay's value is replaced
        r = clay("which", env=env)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout.strip(), os.path.realpath(CLAY))

    def test_an_unknown_subcommand_names_the_places_searched(self):
        r = self.fails(2, "bkae", "x", no_stdout=True)
        self.assertIn("clay bkae: 'bkae' is not a clay command; did you mean 'bake'?", r.stderr)
        self.assertIn(os.path.dirname(os.path.realpath(CLAY)), r.stderr)
        self.assertNotIn(".venv", r.stderr)
        self.assertIn("on PATH", r.stderr)
        self.assertEqual(r.stderr.count("\n"), 1)

    def test_no_tool_is_run_from_where_clay_was_built(self):
        # A copy of clay elsewhere, with a PATH that has no clay tools: the source tree's
        # .venv, which anyone could recreate where a build was configured, is not looked at.
        copy = os.path.join(self.dir, "bin", "clay")
        os.makedirs(os.path.dirname(copy))
        shutil.copy(os.path.realpath(CLAY), copy)
        plugin = os.path.join(os.path.dirname(os.path.realpath(CLAY)), "libclay_image.so")
        if os.path.exists(plugin):
            shutil.copy(plugin, os.path.dirname(copy))
        r = run(copy, "usd", "x.####.vdb", "-o", "x.usda",
                env=dict(os.environ, PATH="/usr/bin:/bin"))
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("clay-usd", r.stderr)
        self.assertIn(os.path.dirname(copy), r.stderr)
        self.assertNotIn(".venv", r.stderr)
        self.assertEqual(r.stdout, "")
        # clay volume --plot looks for clay-plot the same way, before measuring anything.
        model = os.path.join(os.environ.get("CLAY_SOURCE_DIR", "."), "examples",
                             "collision-two.model")
        r = run(copy, "volume", model, "--voxel", "0.2", "-o", self.path("v.csv"), "--plot",
                self.path("v.png"), env=dict(os.environ, PATH="/usr/bin:/bin"))
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("clay-plot, Clay's Python tool for plots (matplotlib), was not found in "
                      + os.path.dirname(copy), r.stderr)
        self.assertEqual(r.stdout, "")
        self.assertEqual(sorted(os.listdir(self.dir)), ["bin"])

    def test_options_and_own_subcommands_are_not_external(self):
        env = self.tool("info", "echo wrong; exit 9\n")
        r = clay("info", os.path.join(os.environ.get("CLAY_SOURCE_DIR", "."), "examples",
                                      "dancer.model"), env=env)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("wrong", r.stdout)
        self.fails(2, "--no-such-flag", no_stdout=True)

    def test_help_mentions_external_subcommands(self):
        r = self.ok("--help")
        self.assertIn("External subcommands", r.stdout)
        self.assertIn("usd PATTERN -o STAGE", r.stdout)
        self.assertIn("farm bake|map", r.stdout)


if __name__ == "__main__":
    unittest.main()
