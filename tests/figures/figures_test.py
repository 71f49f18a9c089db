# SPDX-License-Identifier: Apache-2.0
"""examples/figures/make-all.sh makes every figure docs/figures.md shows, with Clay's own
commands and plots of the values Clay computes (small panels here, to keep the suite
quick), and the pictures show something: each figure is its panels side by side, no panel
is blank, the frames of a strip differ, and panels or figures that show different things
differ.

Run by CTest with CLAY (the binary) and CLAY_SOURCE_DIR in the environment; the plots need
an interpreter that imports the `clay` module (PYTHON, default the repository's .venv, where
CTest's clay_module fixture installs it).
"""
import collections
import itertools
import os
import re
import unittest

from clay_support import CLAY, SRC, Case, png_pixels, run

W, H = 240, 180  # SIZE, the size of a panel

# What each script of examples/figures/ puts in its figure (see lib.sh there): a field map
# of `clay slice` is one W x H panel; `still` puts the exact 3D render beside the 2D
# cross-section, two W x H panels (oiiotool --mosaic 2x1); `strip` puts the frames of an
# animation side by side, W/2 x H/2 each, or W/2 x H (PANEL, a standing figure's tall
# panels). Each figure: (panel size, what its panels show).
FULL, HALF, TALL = (W, H), (W // 2, H // 2), (W // 2, H)
STRIPS = (HALF, TALL)
STILL = ("3D", "cross-section")


def frames(*numbers):
    return tuple(f"frame {n}" for n in numbers)


FIGURES = {
    "fig-2.01": (FULL, ("field map",)),
    "fig-2.02": (FULL, ("elements", "field along the generators")),
    "fig-2.10": (FULL, ("segment's curve", "segment's isosurfaces")),
    "fig-2.3": (FULL, ("Blinn's curve", "Blinn's isosurfaces")),
    "fig-2.4": (FULL, ("Nishimura's curve", "Nishimura's isosurfaces")),
    "fig-2.5": (FULL, ("Wyvill's curve", "Wyvill's isosurfaces")),
    "fig-2.6": (FULL, ("the potentials",)),
    "fig-2.7": (FULL, ("Bezier curve", "Bezier isosurfaces")),
    "fig-2.8": (FULL, ("arctangent curve", "arctangent isosurfaces")),
    "fig-2.9": (FULL, ("Blanc and Schlick's curve", "Blanc and Schlick's isosurfaces")),
    "fig-2.11": (FULL, ("Euclidean distance", "clover distance")),
    "fig-2.12": (FULL, ("superellipses",)),
    "fig-2.13": (FULL, ("Wyvill and Wyvill's superellipse",)),
    "fig-2.14": (FULL, ("octahedron and plane", "sections")),
    "fig-2.15": (FULL, ("square and circle blended",)),
    **{f"fig-2.{n}": (FULL, tuple(f"{d} apart" for d in ("1.8", "1.4", "1.1", "0.8")))
       for n in range(16, 21)},  # two primitives approaching, one blend a figure
    "fig-2.21": (FULL, ("construction", "120 degrees", "60 degrees")),
    "fig-2.22": (FULL, ("the potentials", "before smoothing", "after smoothing")),
    "fig-3.01": (FULL, ("undesired", "corrected")),
    "fig-3.02": (FULL, ("undesired", "corrected")),
    "fig-3.03": (FULL, ("a) spheres", "a) model", "b) unwanted blending", "c) coherence loss")),
    "fig-3.04": (FULL, ("one primitive", "three primitives")),
    "fig-3.05": (FULL, ("script", "appearance graph", "model")),
    "fig-3.06": (HALF, frames(0, 1, 2, 3)),
    "fig-3.07-left": (FULL, STILL),  # overlapping objects
    "fig-3.07-right": (FULL, STILL),  # precise contact
    "fig-3.08-top": (FULL, STILL),
    "fig-3.08-bottom": (FULL, STILL),
    "fig-3.09": (FULL, ("a) components", "b) restricted to M(C)", "c) deformed", "d) union")),
    "fig-3.10": (FULL, STILL),
    "fig-3.11": (FULL, STILL),
    "fig-3.12": (FULL, ("diagram",)),
    "fig-3.13": (FULL, STILL),
    "fig-3.13-max": (FULL, STILL),  # under `contact max`: no cavity
    "fig-3.14": (FULL, ("diagram",)),
    "fig-3.15": (FULL, STILL),
    "fig-3.15-max": (FULL, STILL),
    "fig-3.16": (FULL, STILL),
    "fig-3.17": (FULL, ("diagram",)),
    "fig-3.18": (FULL, ("diagram",)),
    "fig-3.19": (FULL, ("naive blending", "conditional blending")),
    "fig-3.20-left": (FULL, STILL),
    "fig-3.20": (FULL, STILL),
    "fig-3.21-top": (FULL, STILL),
    "fig-3.21-bottom": (FULL, STILL),
    "fig-3.21-bottom-max": (FULL, STILL),
    "fig-3.22": (FULL, ("diagram",)),
    "fig-3.23": (FULL, ("diagram",)),
    "fig-3.24": (FULL, ("diagram",)),
    "fig-3.25": (FULL, ("push", "pull")),
    "fig-3.2x-chain": (HALF, ("network",) + frames(0, 2, 4, 6, 8, 10)),
    "fig-3.2x-star": (HALF, ("network",) + frames(0, 2, 4, 6, 8, 10)),
    "fig-3.2x-neighbours": (HALF, ("network",) + frames(0, 2, 4, 6, 8, 10)),
    "fig-3.29": (HALF, frames(0, 2, 4, 6, 8, 10)),
    "fig-3.30": (HALF, frames(0, 2, 4, 6, 8, 10)),
    "fig-3.31-1": (HALF, frames(0, 2, 4, 6, 8)),  # one row per motion
    "fig-3.31-2": (HALF, frames(8, 10, 12, 14, 16)),
    "fig-3.31-3": (HALF, frames(16, 18, 20, 22, 24)),
    "fig-3.31-network": (HALF, tuple(f"network at {n}" for n in (16, 18, 20, 22, 24))),
    "fig-3.32": (HALF, frames(0, 2, 4, 6, 8)),
    "fig-3.33": (FULL, ("3D", "connection network")),
    "fig-3.34": (HALF, frames(0, 10, 15, 25, 40, 50, 60, 75)),
    "fig-4.01": (FULL, ("layers", "skin")),
    "fig-4.02": (FULL, ("components", "flesh primitives", "blended with flesh")),
    "fig-4.03": (FULL, ("components", "flesh primitives", "blended with flesh")),
    "fig-4.04": (FULL, ("script", "Dancer")),
    "fig-4.05": (FULL, ("arm", "head")),
    "fig-4.06": (HALF, frames(0, 2, 4, 6)),
    "fig-4.07": (HALF, frames(6, 8, 10, 12)),
    "fig-4.08": (HALF, frames(12, 14, 16, 18, 20)),
    "fig-4.09": (TALL, frames(0, 1, 2, 3, 4, 5, 6, 7, 8)),
    "fig-4.10-1": (TALL, frames(0, 1, 2, 3, 4, 5)),  # one row per variation
    "fig-4.10-2": (TALL, frames(0, 1, 2, 3, 4, 5)),
    "fig-4.10-3": (TALL, frames(0, 1, 2, 3, 4, 5)),
    "fig-4.11": (HALF, frames(0, 1, 2, 3, 4, 5, 6, 7)),
    "fig-4.11-second": (HALF, frames(0, 1, 2, 3, 4, 5, 6, 7)),  # the text's landing
    "fig-4.02-top": (FULL, ("creating flesh primitives",)),
    "fig-4.03-top": (FULL, ("creating strand primitives",)),
    "fig-4.12": (FULL, ("script", "components", "with flesh")),
    "fig-4.13": (FULL, ("the force",)),
    "fig-4.14a": (HALF, frames(0, 4, 8, 12, 16, 20)),
    "fig-4.14b": (HALF, frames(0, 4, 8, 12, 16, 20)),
    "fig-4.15": (HALF, frames(0, 1, 2, 3, 4, 5, 8, 12)),
    "fig-4.16": (FULL, ("f_min", "f_max")),
    "fig-4.17": (TALL, frames(0, 3, 6, 9, 12, 14, 16, 19)),
    "fig-4.18a": (HALF, frames(0, 3, 5, 7, 9, 12, 16, 20)),
    "fig-4.18b": (HALF, frames(0, 3, 5, 7, 9, 12, 16, 20)),
    "fig-4.19a": (HALF, frames(0, 1, 2, 4, 9, 12, 18, 22)),
    "fig-4.19b": (HALF, frames(0, 1, 2, 4, 9, 12, 18, 22)),
    "fig-4.19c": (HALF, frames(0, 1, 2, 4, 9, 12, 18, 22)),
    "fig-4.19d": (HALF, frames(0, 1, 2, 4, 9, 12, 18, 22)),
    "fig-4.20": (FULL, ("appearance graph",)),
    "fig-4.21": (FULL, ("script",)),
    "fig-4.22": (FULL, ("a) components", "b) with flesh", "c) cross-section",
                        "d) cross-section with flesh")),
    "fig-4.23": (HALF, frames(0, 2, 6, 8, 10, 12)),  # the storyboard's key poses
    "fig-4.24": (FULL, ("script",)),
    "fig-4.25": (HALF, frames(0, 2, 4, 6, 8, 10, 12, 14)),
    "fig-4.26": (HALF, frames(0, 2, 4, 6, 8, 10, 12, 14)),
    "fig-b.1": (FULL, ("diagram", "3D")),
    "fig-b.2": (FULL, ("grid",)),
    "fig-b.3": (FULL, STILL),
    "fig-b.4": (FULL, ("32 primitives", "128 primitives")),
    "fig-b.5": (HALF, frames(0, 2, 4, 6, 8, 10)),
    "fig-b.6": (FULL, ("radius 20", "radius 40", "radius 50")),
    "fig-b.7": (FULL, ("radius 20", "radius 40", "radius 50")),
}

# Frames of a strip that show the same picture, rightly: in Fig 4.14a the motion of
# stickleg-jump.anim ends at frame 14 and geometrically restricted flesh has no inertia,
# so Stickleg stands still from there (with Lennard-Jones forces, Fig 4.14b, it jiggles on).
# The Dino's dance ends at frame 12: without flesh (Fig 4.25) frame 14 is frame 12 again,
# with flesh (Fig 4.26) the flesh moves on.
SAME_FRAMES = {"fig-4.14a": {("frame 16", "frame 20")}, "fig-4.25": {("frame 12", "frame 14")}}

# Strips framed on purpose on part of the subject by a fixed camera: Fig 4.6's close-up of
# the head turning and Fig 4.15's of the hair (issue 26), the Dancer's shoulders cut by the
# panel's edges.
CLOSE_UPS = {"fig-4.06", "fig-4.15"}

# Issue 26: subjects a reader can see. The least height of the subject (its pixels darker
# than the white background's JPEG noise) in every panel of these strips, as a fraction of
# SIZE's height H: Fig 4.10's Dancer stood 0.33 H tall in W/2 x H/2 panels, Fig 4.9's
# 0.45 H, Fig 4.17's Stickleg 0.36-0.43 H.
SUBJECT_HEIGHTS = {"fig-4.09": 0.7, "fig-4.10-1": 0.7, "fig-4.10-2": 0.7, "fig-4.10-3": 0.7,
                   "fig-4.17": 0.5}

# Issue 26: a dance a reader can see. The tallest panel's subject over the shortest, at least,
# in these strips: the Dino's silhouette varied by 1.16 under the halved angles of the
# dance's first reading (decision 99).
DANCE_RANGES = {"fig-4.25": 1.3, "fig-4.26": 1.3}

# Strips drawn with a floor (`clay render --floor`), which reaches the panels' borders: there
# only coloured pixels count as the subject, the floor and its shadows being grey.
FLOORED = {"fig-3.34", "fig-4.18a", "fig-4.18b"}

# Figures of one thesis figure, or of one model under different settings: each pair differs
# in every panel but a strip's first frame, the rest pose the runs may share (Fig 3.31's
# last rendered row and its network: the same frames as pictures and as diagrams).
VARIANTS = [
    ("fig-2.3", "fig-2.4", "fig-2.5", "fig-2.10", "fig-2.7", "fig-2.8", "fig-2.9"),  # a curve
    # beside a field map
    # Two primitives approaching under each blend: every panel but the first (1.8 apart,
    # where no blend reaches the other primitive's surface) differs. Middleditch and Sears'
    # u = 1/2 is Hoffman and Hopcroft's v = 1/2 (chapter2_blends.py), so 2.17 and 2.19 are
    # not a pair here.
    ("fig-2.16", "fig-2.18", "fig-2.19", "fig-2.20"),
    ("fig-2.16", "fig-2.17", "fig-2.18", "fig-2.20"),
    ("fig-3.01", "fig-3.02"),  # the Dancer, undesired beside corrected
    ("fig-3.23", "fig-3.24"),  # one pair of primitives at d_max
    ("fig-3.08-top", "fig-3.08-bottom"),
    ("fig-3.10", "fig-3.11"),  # the same two balls, blending and colliding
    ("fig-3.12", "fig-3.14", "fig-3.17", "fig-3.18"),  # diagrams of the same kind
    ("fig-3.20-left", "fig-3.20"),
    ("fig-3.21-top", "fig-3.21-bottom"),
    ("fig-3.2x-chain", "fig-3.2x-star", "fig-3.2x-neighbours"),
    ("fig-3.29", "fig-3.30"),
    ("fig-3.31-3", "fig-3.31-network"),  # the same frames, rendered and as a network
    ("fig-4.02", "fig-4.03"),
    ("fig-4.10-1", "fig-4.10-2", "fig-4.10-3"),
    ("fig-4.11", "fig-4.11-second"),
    ("fig-4.14a", "fig-4.14b"),
    ("fig-4.18a", "fig-4.18b"),
    ("fig-4.19a", "fig-4.19b", "fig-4.19c", "fig-4.19d"),
    ("fig-4.25", "fig-4.26"),  # the Dino without and with flesh
    ("fig-b.6", "fig-b.7"),
]

# Frames that variants share on purpose, beyond the first: Fig 4.10's variations differ
# only from their second motion element on (frame 2); under one camera, frames 0-1 of the
# common first element are one picture in all three.
# Fig 4.11's two landings share the transcription's crouch, jump and fall (frames 0-4):
# only the landing (5-7) must differ.
SHARED_FRAMES = {("fig-4.10-1", "fig-4.10-2", "fig-4.10-3"): set(frames(0, 1)),
                 ("fig-4.11", "fig-4.11-second"): set(frames(1, 2, 3, 4)),
                 ("fig-2.16", "fig-2.18", "fig-2.19", "fig-2.20"): {"1.8 apart"},
                 ("fig-2.16", "fig-2.17", "fig-2.18", "fig-2.20"): {"1.8 apart"}}

# A panel shows something: more than this fraction of it is not its dominant (background)
# colour, in more than this many colours. The emptiest panels at 240x180 cover about 9 %
# in some 180 colours.
MIN_COVERED = 0.03
MIN_COLOURS = 10


def differing(a, b):
    """How many pixels of two panels of one size differ."""
    return sum(p != q for ra, rb in zip(a, b) for p, q in zip(ra, rb))


def documented_figures():
    with open(os.path.join(SRC, "docs", "figures.md")) as f:
        return sorted(set(re.findall(r"figures/(fig-[0-9a-z.\-]+\.png)", f.read())))


class Figures(Case):
    @classmethod
    def setUpClass(cls):
        cls.out = cls.class_dir()
        env = dict(os.environ, CLAY=CLAY, SIZE=f"{W}x{H}", SPP="1")  # 1 sample: quick
        cls.made = run(os.path.join(SRC, "examples", "figures", "make-all.sh"), cls.out,
                       env=env, timeout=1200)
        cls.pictures = {}  # name -> (width, height, rows), decoded once for all tests

    def picture(self, name):
        self.assertEqual(self.made.returncode, 0, self.made.stderr[-3000:])
        if name not in self.pictures:
            self.pictures[name] = png_pixels(os.path.join(self.out, name + ".png"))
        return self.pictures[name]

    def panels(self, name):
        """{label: rows} of the figure's panels, cut out of the picture left to right."""
        (pw, ph), labels = FIGURES[name]
        width, height, rows = self.picture(name)
        self.assertEqual((width, height), (pw * len(labels), ph), name)
        return {label: [row[i * pw:(i + 1) * pw] for row in rows]
                for i, label in enumerate(labels)}

    def test_make_all_writes_every_figure_of_the_docs(self):
        wanted = documented_figures()
        self.assertGreater(len(wanted), 20)
        self.assertEqual(self.made.returncode, 0, self.made.stderr[-3000:])
        made = sorted(n for n in os.listdir(self.out) if n.endswith(".png"))
        self.assertEqual(made, wanted)
        for name in made:
            self.assertGreater(os.path.getsize(os.path.join(self.out, name)), 1000, name)

    def test_each_figure_is_its_panels_side_by_side(self):
        self.assertEqual(sorted(n + ".png" for n in FIGURES), documented_figures())
        for name in FIGURES:
            with self.subTest(figure=name):
                self.panels(name)  # checks the picture's size

    def test_no_panel_is_blank(self):
        for name in FIGURES:
            for label, rows in self.panels(name).items():
                with self.subTest(figure=name, panel=label):
                    counts = collections.Counter(p for row in rows for p in row)
                    background, n = counts.most_common(1)[0]
                    covered = 1 - n / sum(counts.values())
                    self.assertGreater(covered, MIN_COVERED, f"only {covered:.1%} is not "
                                       f"the background {background}")
                    self.assertGreater(len(counts), MIN_COLOURS)

    def test_the_frames_of_a_strip_differ(self):
        for name in [name for name, (size, _) in FIGURES.items() if size in STRIPS]:
            panels = list(self.panels(name).items())
            for (a, pa), (b, pb) in zip(panels, panels[1:]):
                if (a, b) in SAME_FRAMES.get(name, ()):
                    continue
                with self.subTest(figure=name, frames=(a, b)):
                    self.assertGreater(differing(pa, pb), 0, f"{a} and {b} are one picture")
            (a, pa), (b, pb) = panels[0], panels[-1]
            with self.subTest(figure=name, frames=(a, b)):
                self.assertGreater(differing(pa, pb), 0, f"{a} and {b} are one picture")

    def test_every_frame_is_inside_its_panel(self):
        # Issue 17: feet, heads and pulled primitives were cut by a camera fixed on the
        # first frame. The default camera frames the whole sequence, so no panel of a strip
        # has its subject (anything darker than the white background's JPEG noise) on its
        # border.
        for name in [name for name, (size, _) in FIGURES.items()
                     if size in STRIPS and name not in CLOSE_UPS]:
            for label, rows in self.panels(name).items():
                h, w = len(rows), len(rows[0])
                border = [rows[y][x] for y in range(h) for x in range(w)
                          if x in (0, w - 1) or y in (0, h - 1)]
                grey_floor = name in FLOORED
                cut = sum(min(p) < 200 and not (grey_floor and max(p) - min(p) < 24)
                          for p in border)
                with self.subTest(figure=name, panel=label):
                    self.assertEqual(cut, 0, f"{cut} subject pixels on the border")

    @staticmethod
    def subject_height(rows):
        """Rows from the subject's top to its bottom (its pixels darker than the white
        background's JPEG noise)."""
        lines = [y for y, row in enumerate(rows) if any(min(p) < 200 for p in row)]
        return lines[-1] - lines[0] + 1 if lines else 0

    def test_the_dances_are_large_enough_to_see(self):
        for name, least in DANCE_RANGES.items():
            heights = [self.subject_height(rows) for rows in self.panels(name).values()]
            with self.subTest(figure=name):
                self.assertGreaterEqual(max(heights), least * min(heights), heights)

    def test_the_subjects_are_tall_enough_to_read(self):
        for name, least in SUBJECT_HEIGHTS.items():
            for label, rows in self.panels(name).items():
                height = self.subject_height(rows)
                with self.subTest(figure=name, panel=label):
                    self.assertGreaterEqual(height, least * H, f"the subject is {height} "
                                            f"pixels tall, of {H}")

    def test_the_dinos_flesh_shows_in_its_cross_section(self):
        # Issue 26: Fig 4.22d drew the flesh in the components' greys, unreadable; it is
        # tan around them now (slice_flesh.py), and c) has none.
        tan = (214, 178, 128)

        def flesh(rows):
            pixels = [p for row in rows for p in row]
            return sum(max(abs(a - b) for a, b in zip(p, tan)) <= 6 for p in pixels) / len(pixels)

        panels = self.panels("fig-4.22")
        self.assertGreater(flesh(panels["d) cross-section with flesh"]), 0.007)  # 1.4 % here
        self.assertEqual(flesh(panels["c) cross-section"]), 0)

    def test_the_panels_of_a_figure_show_different_things(self):
        # The 3D view beside its cross-section; naive beside conditional blending (3.19).
        for name, (size, labels) in FIGURES.items():
            if size in STRIPS or len(labels) < 2:
                continue
            panels = self.panels(name)
            for a, b in itertools.combinations(labels, 2):
                with self.subTest(figure=name, panels=(a, b)):
                    self.assertGreater(differing(panels[a], panels[b]), 0,
                                       f"the {a} and {b} panels are one picture")

    def test_variants_of_a_figure_differ(self):
        for group in VARIANTS:
            shared = SHARED_FRAMES.get(group, set())
            for x, y in itertools.combinations(group, 2):
                px, py = list(self.panels(x).items()), list(self.panels(y).items())
                self.assertEqual(len(px), len(py), (x, y))
                # A strip's first frame (after a network drawn before it, Figs 3.26-3.28).
                first = next((label for label, _ in px if label.startswith("frame ")), None)
                for (label, a), (_, b) in zip(px, py):
                    if (label == first and FIGURES[x][0] in STRIPS) or label in shared:
                        continue
                    with self.subTest(figures=(x, y), panel=label):
                        self.assertGreater(differing(a, b), 0,
                                           f"{x} and {y} show the same {label}")

    def test_overlapping_and_contacting_objects_differ_only_in_the_cross_section(self):
        # Fig 3.7: "no difference can be seen in 3D (top row)", while the cross-section
        # shows the later object covering the earlier under `contact overlap`.
        left, right = self.panels("fig-3.07-left"), self.panels("fig-3.07-right")
        h, w = len(left["3D"]), len(left["3D"][0])
        self.assertLess(differing(left["3D"], right["3D"]), 0.005 * w * h)

        def fills(rows):  # pixels of the red (earlier) and blue (later) regions
            red = sum(r > 200 and g < 60 and b < 60 for row in rows for r, g, b in row)
            blue = sum(b > 200 and r < 60 and g < 60 for row in rows for r, g, b in row)
            return red, blue
        (red_o, blue_o), (red_c, blue_c) = fills(left["cross-section"]), fills(right["cross-section"])
        self.assertGreater(blue_o - blue_c, 20)  # blue covers red's half of the lens
        self.assertGreater(red_c - red_o, 20)


if __name__ == "__main__":
    unittest.main()
