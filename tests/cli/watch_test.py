# SPDX-License-Identifier: Apache-2.0
"""`clay view --watch`, the live authoring loop, driven as a person editing a script would:
an edit, a script that stops reading and its repair, a save by rename, the file deleted and
made again, and two saves within the debounce; with --anim, an edit of the animation script
simulated only from the first frame it changes. Each step waits for the viewer's report of
the window drawn, and reads the screenshot it took then.

Run by CTest with CLAY and CLAY_SOURCE_DIR in the environment, and DISPLAY from
scripts/test.sh's xvfb-run.
"""
import os
import queue
import re
import subprocess
import threading
import unittest

from clay_support import CLAY, Case, png_pixels

HAS_DISPLAY = bool(os.environ.get("DISPLAY"))

# Two balls far apart, so that an edit of one leaves the other's pieces of surface alone.
MODEL = """iso 0.5
object Left colour Blue
  component ball
    point (-3,0,0) POV 1 1
end
object Right colour Green
  component ball
    point (3,0,0) POV {radius} 1
end
"""


# The right ball rises over frames 1-4 and moves right over frames 3-6.
ANIM = """object Right
frames 0 6
times 1 4
  translate ball (0,0.2,0)
times 3 6
  translate ball ({x},0,0)
end
"""


class Watching:
    """A `clay ... --watch` process and the lines of its stderr, as they come."""

    def __init__(self, *args):
        self.lines = queue.Queue()
        self.all = []
        self.proc = subprocess.Popen([CLAY, *args], stderr=subprocess.PIPE,
                                     stdout=subprocess.DEVNULL, text=True)
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.proc.stderr:
            self.lines.put(line.rstrip("\n"))
        self.lines.put(None)

    def wait_for(self, pattern, timeout=120):
        """The first line from now on matching `pattern` (and the lines before it)."""
        seen = []
        while True:
            line = self.lines.get(timeout=timeout)
            if line is None:
                raise AssertionError(f"viewer ended before {pattern!r}:\n" + "\n".join(self.all))
            self.all.append(line)
            seen.append(line)
            if re.search(pattern, line):
                return line, seen


def same_picture(a, b):
    """Whether two screenshots agree to within one level a channel: the view's widgets (the
    plane's outline) are drawn again with last-bit differences; the surface is the same."""
    (wa, ha, ra), (wb, hb, rb) = png_pixels(a), png_pixels(b)
    return (wa, ha) == (wb, hb) and all(
        abs(x - y) <= 1 for row_a, row_b in zip(ra, rb, strict=True)
        for pa, pb in zip(row_a, row_b, strict=True) for x, y in zip(pa, pb, strict=True))


def red_text_pixels(path):
    """Pixels of the error's red text, in its box under the status line (the balls are blue
    and green; the slice plane's red outline is further down)."""
    _, _, rows = png_pixels(path)
    return sum(1 for row in rows[20:100] for (r, g, b) in row if r > 140 and g < 70 and b < 70)


@unittest.skipUnless(HAS_DISPLAY, "no X display: run under xvfb-run -a")
class Watch(Case):
    def test_an_authoring_session(self):
        model = self.write("balls.model", MODEL.format(radius=1))
        shots = self.path("shot.####.png")
        shot = lambda n: self.path(f"shot.{n:04d}.png")
        viewer = Watching("view", model, "--watch", "--voxel", "0.04", "--size", "480x320",
                          "--keys", "i", "--screenshot", shots, "--screenshot-updates",
                          "--exit-after-updates", "5")
        viewer.wait_for(r"screenshot: .*shot\.0001\.png")

        # 1. An edit: the right ball grows; only its pieces are meshed again.
        self.write("balls.model", MODEL.format(radius=1.3))
        line, _ = viewer.wait_for(r"drawn at")
        m = re.search(r"1 primitives changed.*, (\d+) of (\d+) pieces meshed again", line)
        self.assertTrue(m, line)
        self.assertLess(int(m[1]), int(m[2]), "the left ball's pieces were meshed again")
        viewer.wait_for(r"screenshot: .*0002")
        self.assertFalse(same_picture(shot(2), shot(1)))
        self.assertEqual(red_text_pixels(shot(2)), 0)

        # 2. A script that does not read: its error in the window, the picture kept.
        self.write("balls.model", MODEL.format(radius=1.3).replace("point (3", "pont (3"))
        _, seen = viewer.wait_for(r"error shown")
        text = "\n".join(seen)
        self.assertRegex(text, re.escape(model) + r":8:\d+: ")
        self.assertIn("^", text)
        viewer.wait_for(r"screenshot: .*0003")
        self.assertGreater(red_text_pixels(shot(3)), 200)

        # 3. Repaired by a save through a rename, as vim and most editors save.
        with open(self.path(".balls.model.swp"), "w") as f:
            f.write(MODEL.format(radius=1))
        os.replace(self.path(".balls.model.swp"), model)
        line, _ = viewer.wait_for(r"drawn at")
        self.assertIn("1 primitives changed", line)
        viewer.wait_for(r"screenshot: .*0004")
        self.assertTrue(same_picture(shot(4), shot(1)), "the repaired script's picture differs")

        # 4. The file deleted: said, the picture kept; made again: shown again.
        os.remove(model)
        _, seen = viewer.wait_for(r"error shown")
        self.assertRegex("\n".join(seen), r"balls\.model")
        viewer.wait_for(r"screenshot: .*0005")

        # 5. Two saves within the debounce are one update: the last one's.
        self.write("balls.model", MODEL.format(radius=1.1))
        self.write("balls.model", MODEL.format(radius=1))
        line, _ = viewer.wait_for(r"drawn at")
        viewer.wait_for(r"screenshot: .*0006")
        self.assertEqual(viewer.proc.wait(timeout=120), 0, "\n".join(viewer.all))
        # Had the first save been an update of its own, this would be its 1.1 ball.
        self.assertTrue(same_picture(shot(6), shot(1)))

    def test_an_animation_edit_simulates_from_the_first_frame_it_changes(self):
        model = self.write("balls.model", MODEL.format(radius=1))
        anim = self.write("balls.anim", ANIM.format(x=0.1))
        viewer = Watching("view", model, "--anim", anim, "--watch", "--voxel", "0.1", "--size",
                          "320x240", "--keys", "End", "--exit-after-updates", "1")
        viewer.wait_for(r"first shown")
        # At frame 6 (End), the element of frames 3-6 edited: frames 0-2 are kept.
        self.write("balls.anim", ANIM.format(x=0.2))
        line, _ = viewer.wait_for(r"drawn at")
        self.assertRegex(line, r"saved: frame 6 ")
        self.assertIn("animation 3 frames kept and 4 simulated (the elements from frame 3 on "
                      "changed)", line)
        self.assertEqual(viewer.proc.wait(timeout=120), 0, "\n".join(viewer.all))

    def remakes_its_picture_on_each_save(self, command, out, *args):
        """`clay COMMAND MODEL ARGS -o OUT --watch` (cli/watch_loop.h): a save that reads
        makes the picture again; one that does not prints its error, file:line:column, and
        leaves the last picture whole."""
        model = self.write("balls.model", MODEL.format(radius=1))
        watching = Watching(command, model, *args, "-o", out, "-q", "--watch",
                            "--exit-after-updates", "2")
        watching.wait_for(rf"clay {command}: watching")
        first = png_pixels(out)
        self.write("balls.model", MODEL.format(radius=1.4))
        watching.wait_for(r"updated after save 1")
        self.assertNotEqual(png_pixels(out), first, "the bigger ball did not show")
        with open(out, "rb") as f:
            edited = f.read()
        self.write("balls.model", "iso 0.5\nobject\n")
        _, seen = watching.wait_for(r"error shown after save 2")
        self.assertRegex("\n".join(seen), re.escape(model) + r":\d+:\d+: ")
        self.assertEqual(watching.proc.wait(timeout=120), 0, "\n".join(watching.all))
        with open(out, "rb") as f:
            self.assertEqual(f.read(), edited, "the error's save changed the picture")
        self.assertEqual(self.leftovers(), [])

    def test_slice_remakes_its_picture_on_each_save(self):
        self.remakes_its_picture_on_each_save("slice", self.path("slice.png"), "--axis", "z",
                                              "--at", "0", "--size", "300x200")

    def test_render_remakes_its_picture_on_each_save(self):
        self.remakes_its_picture_on_each_save("render", self.path("render.png"), "--method",
                                              "exact", "--width", "96", "--height", "72",
                                              "--eye", "0,0,12", "--target", "0,0,0")

    def test_watch_goes_with_a_model(self):
        r = self.fails(2, "view", "out.####.vdb", "--watch")
        self.assertIn("--watch goes with a model", r.stderr)


if __name__ == "__main__":
    unittest.main()
