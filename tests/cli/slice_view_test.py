# SPDX-License-Identifier: Apache-2.0
"""`clay slice` and `clay view` as a person would use them, under the suite's Xvfb: the
pictures exist at the asked size and show something (decoded here, not just named), key
presses drive the viewer, and bad input fails with a clear message.

Run by CTest with CLAY (the binary) and CLAY_SOURCE_DIR in the environment, and DISPLAY
from scripts/test.sh's xvfb-run.
"""
import os
import shutil
import subprocess
import time
import unittest

from clay_support import CLAY, EXAMPLES, Case, png_pixels

TWO = os.path.join(EXAMPLES, "collision-two.model")
STICKLEG = os.path.join(EXAMPLES, "stickleg.model")
JUMP = os.path.join(EXAMPLES, "stickleg-jump.anim")
HAS_DISPLAY = bool(os.environ.get("DISPLAY"))


@unittest.skipUnless(HAS_DISPLAY, "no X display: run under xvfb-run -a")
class Slice(Case):
    def test_two_balls_show_both_colours_and_a_contact_line(self):
        out = self.path("sub/two.png")
        r = self.ok("slice", TWO, "--axis", "z", "--at", "0", "-o", out, "--size", "400x300")
        self.assertIn("1 contact line", r.stderr)
        w, h, rows = png_pixels(out)
        self.assertEqual((w, h), (400, 300))
        colours = {}
        for row in rows:
            for p in row:
                colours[p] = colours.get(p, 0) + 1
        # The balls are pure red and blue in the model; white is the background.
        self.assertGreater(colours.get((255, 0, 0), 0), 2000)
        self.assertGreater(colours.get((0, 0, 255), 0), 2000)
        self.assertGreater(colours.get((255, 255, 255), 0), 20000)

    def assert_closed_around(self, path, centre, is_line):
        """The line pixels (is_line of an RGB) enclose `centre`: a flood fill from it through
        the other pixels (4-neighbours) never reaches the picture's border."""
        w, h, rows = png_pixels(path)
        seen, todo = {centre}, [centre]
        while todo:
            x, y = todo.pop()
            self.assertTrue(0 < x < w - 1 and 0 < y < h - 1,
                            f"{path}: the outline round {centre} is open (reached {x},{y})")
            for q in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if q not in seen and not is_line(rows[q[1]][q[0]]):
                    seen.add(q)
                    todo.append(q)
        return len(seen)

    def test_outlines_and_contours_are_closed_on_every_side(self):
        # Issue 17: outlines dropped out on the +x side of each region, contours became dots.
        # A lone ball at the centre of the plot: its black outline, and each grey contour of
        # the field map, must enclose the centre, and the fill be enclosed by it on all sides.
        ball = self.write("ball.model", "iso 0.5\nobject O colour Red\n  component ball\n"
                          "    point (0,0,0) POV 1 1\nend\n")
        region = "-1,1,-1,1"
        out = self.path("ball.png")
        self.ok("slice", ball, "--axis", "z", "--at", "0", "--region", region, "--no-legend",
                "--no-primitives", "--size", "400x300", "-o", out, "-q")
        w, h, rows = png_pixels(out)
        red = [(x, y) for y in range(h) for x in range(w) if rows[y][x] == (255, 0, 0)]
        centre = (sum(p[0] for p in red) // len(red), sum(p[1] for p in red) // len(red))
        dark = lambda p: max(p) < 100
        inside = self.assert_closed_around(out, centre, dark)
        self.assertGreater(inside, 3000)
        # The outline's pixels on the far side of each of the four directions.
        cx, cy = centre
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            x, y = cx, cy
            while rows[y][x] == (255, 0, 0):
                x, y = x + dx, y + dy
            self.assertTrue(dark(rows[y][x]), f"no outline at {x},{y} going {dx},{dy}")
        field = self.path("field.png")
        self.ok("slice", ball, "--axis", "z", "--at", "0", "--region", region, "--field",
                "--contours", "0.2,0.8", "--no-legend", "--no-primitives", "--size", "400x300",
                "-o", field, "-q")
        # Contour lines are grey or black; the colour map's hues are saturated.
        grey = lambda p: max(p) - min(p) < 40 and max(p) < 160
        self.assert_closed_around(field, centre, grey)

    def test_sequence_from_an_animation_and_from_baked_frames(self):
        self.ok("slice", STICKLEG, "--anim", JUMP, "--frames", "0-1", "--axis", "x", "--at", "0",
                "-o", self.path("leg.####.png"), "--size", "300x300", "-q")
        for f in (0, 1):
            self.assertTrue(os.path.exists(self.path(f"leg.{f:04d}.png")))
        self.ok("bake", TWO, "--voxel", "0.2", "-o", self.path("two.vdb"), "-q")
        self.ok("slice", self.path("two.vdb"), "--plane", "0,0,0,0,0,1", "--field", "--contours",
                "0.2,0.4", "-o", self.path("vdb.png"), "--size", "300x240", "-q")
        self.assertEqual(png_pixels(self.path("vdb.png"))[:2], (300, 240))

    def plot_frame(self, w, h, rows):
        """(left, top, right, bottom) of the plot's frame: the columns and rows that are dark
        over more than half the picture (the axes box)."""
        dark = lambda p: max(p) < 180
        cols = [x for x in range(w) if sum(dark(rows[y][x]) for y in range(h)) > h // 2]
        lines = [y for y in range(h) if sum(dark(rows[y][x]) for x in range(w)) > w // 2]
        self.assertEqual((len(cols), len(lines)), (2, 2), "the plot's frame")
        return cols[0], lines[0], cols[1], lines[1]

    def test_a_sequence_is_framed_over_all_its_frames(self):
        # Issue 17: a slice sequence kept the first frame's window, so the chunk's pulled
        # primitive left the picture. Every frame's inside (the chunk's fill) now stays off
        # the plot's frame, and one window serves all frames (the frame is the same).
        model = os.path.join(EXAMPLES, "clay-chunk.model")
        anim = os.path.join(EXAMPLES, "chunk-pull-chain.anim")
        self.ok("slice", model, "--anim", anim, "--frames", "0-10", "--axis", "z", "--at", "0",
                "--no-legend", "--size", "400x300", "-o", self.path("s.####.png"), "-q")
        frames = set()
        for f in (0, 5, 10):
            w, h, rows = png_pixels(self.path(f"s.{f:04d}.png"))
            left, top, right, bottom = self.plot_frame(w, h, rows)
            frames.add((left, top, right, bottom))
            fill = [(x, y) for y in range(h) for x in range(w) if rows[y][x] == (237, 237, 224)]
            self.assertGreater(len(fill), 1000, f)
            self.assertGreater(min(x for x, _ in fill), left + 2, f)
            self.assertLess(max(x for x, _ in fill), right - 2, f)
            self.assertGreater(min(y for _, y in fill), top + 2, f)
            self.assertLess(max(y for _, y in fill), bottom - 2, f)
        self.assertEqual(len(frames), 1)

    def test_bad_planes_are_usage_errors(self):
        r = self.fails(2, "slice", TWO, "--axis", "w", "-o", self.path("x.png"))
        self.assertIn("expected x, y or z", r.stderr)
        r = self.fails(2, "slice", TWO, "--axis", "z", "--plane", "0,0,0,0,0,1", "-o",
                       self.path("x.png"))
        self.assertIn("either", r.stderr)
        r = self.fails(2, "slice", TWO, "--plane", "0,0,0,0,0,0", "-o", self.path("x.png"))
        self.assertIn("normal", r.stderr)
        r = self.fails(2, "slice", TWO, "--axis", "z", "--size", "10x10", "-o", self.path("x.png"))
        self.assertIn("--size", r.stderr)
        self.assertFalse(os.path.exists(self.path("x.png")))


class NoDisplay(Case):
    def test_without_a_display_the_error_names_xvfb(self):
        env = dict(os.environ)
        env.pop("DISPLAY", None)
        r = self.fails(3, "slice", TWO, "--axis", "z", "-o", self.path("x.png"), env=env)
        self.assertIn("xvfb-run", r.stderr)
        self.assertFalse(os.path.exists(self.path("x.png")))
        r = self.fails(3, "view", TWO, env=env)
        self.assertIn("xvfb-run", r.stderr)


@unittest.skipUnless(HAS_DISPLAY, "no X display: run under xvfb-run -a")
class View(Case):
    def test_keys_step_frames_toggle_layers_and_save_screenshots(self):
        shots = self.path("shot.####.png")
        r = self.ok("view", STICKLEG, "--anim", JUMP, "--frames", "0-2", "--size", "480x360",
                    "--screenshot", shots, "--keys", "i,Right,p,i,k,c,i", "--exit-after-keys")
        self.assertIn("frame 1:", r.stderr)  # the Right key loaded the next frame
        pictures = []
        for n in (1, 2, 3):
            path = self.path(f"shot.{n:04d}.png")
            self.assertIn(f"screenshot: {path}", r.stderr)
            w, h, rows = png_pixels(path)
            self.assertEqual((w, h), (480, 360))
            pictures.append(rows)
        # Not a blank window: the surface covers part of it in many shades.
        background = pictures[0][h // 2][2]
        covered = sum(p != background for row in pictures[0] for p in row)
        self.assertGreater(covered, 0.05 * w * h)
        self.assertGreater(len({p for row in pictures[0] for p in row}), 50)
        # Each key changed the picture.
        self.assertNotEqual(pictures[0], pictures[1])
        self.assertNotEqual(pictures[1], pictures[2])


@unittest.skipUnless(HAS_DISPLAY and shutil.which("xdotool"), "needs an X display and xdotool")
class ViewByHand(Case):
    """Real X key events (xdotool) to a running `clay view`, as a person types them."""

    def xdotool(self, *args):
        return subprocess.run(["xdotool", *args], capture_output=True, text=True, timeout=60,
                              check=True).stdout

    def window(self):
        return self.xdotool("search", "--sync", "--name", "clay view").split()[-1]

    def send(self, view, *args):
        """xdotool `args` to the view's window; a loaded X server sometimes refuses a sent
        event (xdotool exits 1) or VTK replaces its window, so look the window up again and
        retry a few times while the view still runs."""
        for attempt in range(5):
            if view.poll() is not None:
                return
            try:
                self.xdotool(args[0], "--window", self.window(), *args[1:])
                return
            except subprocess.CalledProcessError:
                time.sleep(0.5 * (attempt + 1))
        self.fail(f"xdotool {' '.join(args)} failed five times")

    def test_x_key_events_drive_a_running_view(self):
        shots = self.path("hand.####.png")
        view = subprocess.Popen([CLAY, "view", STICKLEG, "--anim", JUMP, "--frames", "0-2",
                                 "--size", "480x360", "--screenshot", shots],
                                stderr=subprocess.PIPE, text=True)
        try:
            self.window()
            time.sleep(1)  # the first frame is meshed and drawn after the window maps
            self.send(view, "mousemove", "240", "180")
            self.send(view, "key", "i")
            time.sleep(0.5)
            self.send(view, "key", "Right", "p", "i")
            time.sleep(1)
            self.send(view, "key", "q")
            _, err = view.communicate(timeout=60)
        finally:
            if view.poll() is None:
                view.kill()
        self.assertEqual(view.returncode, 0, err)
        self.assertIn("frame 1:", err)
        first = png_pixels(self.path("hand.0001.png"))
        second = png_pixels(self.path("hand.0002.png"))
        self.assertEqual(first[:2], (480, 360))
        self.assertGreater(len({p for row in first[2] for p in row}), 50)
        self.assertNotEqual(first[2], second[2])


if __name__ == "__main__":
    unittest.main()
