# SPDX-License-Identifier: Apache-2.0
"""What the thesis's figures show happens in the models and motions the figure scripts use
(issue 17; docs/figures.md, decisions 70-71), as the thesis's text tells it: read from
`clay field` values and the motion caches of `clay animate`, not from pictures.

Run by CTest with CLAY (the binary) and CLAY_SOURCE_DIR in the environment.
"""
import math
import os
import unittest

from clay_support import EXAMPLES, Case, parse_cache

STICKLEG = os.path.join(EXAMPLES, "stickleg.model")
SAMBA = os.path.join(EXAMPLES, "stickleg-samba.anim")
DANCER = os.path.join(EXAMPLES, "dancer.model")
HAIR = os.path.join(EXAMPLES, "dancer-jump-hair.anim")
SELF_COLLISION = os.path.join(EXAMPLES, "self-collision.model")
HAND_PULL = os.path.join(EXAMPLES, "dancer-hand-pull.anim")
JUMP = os.path.join(EXAMPLES, "dancer-jump.anim")
JUMP_SECOND = os.path.join(EXAMPLES, "dancer-jump-second.anim")


def centres(frame, component):
    """The centres of COMPONENT's primitives in a frame of a motion cache, by index."""
    found = {p["index"]: p["center"] for p in frame["primitives"] if p["component"] == component}
    return [found[i] for i in sorted(found)]


def flesh_speed(a, b):
    """The mean distance the flesh primitives move from frame A to frame B."""
    def flesh(frame):
        return [p["center"] for p in frame["primitives"] if "/flesh" in p["component"]]
    pa, pb = flesh(a), flesh(b)
    return sum(math.dist(p, q) for p, q in zip(pa, pb)) / len(pa)


class NaiveBlending(Case):
    """Fig 3.19 (examples/figures/fig-3.19.sh): the plane z = 2 it shows."""

    def row(self, blending):
        """The field along y = -0.8 on z = 2, x from -0.6 to 0: across the edge of the
        hinge's maximal influence area, where the figure's isocontour steps."""
        pts = self.write("row.txt", "".join(f"{-0.6 + 0.006 * i} -0.8 2\n" for i in range(101)))
        r = self.ok("field", SELF_COLLISION, "--points", pts, "--blending", blending)
        return [float(line.split()[3]) for line in r.stdout.splitlines()
                if not line.startswith("#")]

    def test_the_naive_term_breaks_the_surface_and_the_conditional_does_not(self):
        # "Figure 3.19 shows the resulting C0-discontinuity": the naive field jumps across
        # the isovalue 0.5 (0.45 to 0.54 in one step of 0.006); the conditional one is
        # continuous.
        for blending, most in (("naive", None), ("conditional", 0.005)):
            v = self.row(blending)
            jumps = [abs(b - a) for a, b in zip(v, v[1:])]
            k = max(range(len(jumps)), key=jumps.__getitem__)
            with self.subTest(blending=blending):
                if most is None:
                    self.assertGreater(jumps[k], 0.05)
                    self.assertLess(min(v[k], v[k + 1]), 0.5)
                    self.assertGreater(max(v[k], v[k + 1]), 0.5)
                else:
                    self.assertLess(jumps[k], most)


class Motion(Case):
    def animate(self, model, anim, *sets):
        r = self.ok("animate", model, anim, "-q", *[a for s in sets for a in ("--set", s)])
        return parse_cache(r.stdout)[1]


class Samba(Motion):
    """4.10.1-4.10.2, Fig 4.17 (decision 70)."""

    @classmethod
    def setUpClass(cls):
        cls.frames = None

    def samba(self):
        if Samba.frames is None:
            Samba.frames = self.animate(STICKLEG, SAMBA)
        return Samba.frames

    def body(self, f):
        """The height of the body around the hip: first stick primitive to first leg's."""
        frame = self.samba()[f]
        return centres(frame, "Stickleg/stick")[0][1] - centres(frame, "Stickleg/leg")[0][1]

    def test_the_hip_is_at_its_middle_in_3_9_14_and_at_an_extreme_in_6_12_16(self):
        hip = [centres(f, "Stickleg/hip")[0][0] for f in self.samba()]
        for f in (3, 9, 14):
            self.assertAlmostEqual(hip[f], 0.0, places=9, msg=f"frame {f}")
        for f in (6, 12, 16):
            self.assertAlmostEqual(abs(hip[f]), 3.6, places=9, msg=f"frame {f}")
        self.assertLess(hip[6] * hip[12], 0)  # one extreme, then the other

    def test_it_stretches_at_the_middle_and_squashes_at_the_extremes(self):
        # "the character stretches upwards (frames 3,9,14) ... squashes (frames 6,12,16)"
        for stretch, squash in ((3, 6), (9, 6), (9, 12), (14, 12), (14, 16)):
            with self.subTest(stretch=stretch, squash=squash):
                self.assertGreater(self.body(stretch), self.body(squash) + 0.4)

    def test_the_flesh_comes_down_to_rest_by_frame_19(self):
        # "the next three frames present the flesh that bounces around static components
        # until it slowly comes down to rest in frame 19": the components stop at 16; the
        # flesh slows down every frame, to under a quarter of its speed at 16 (0.09 units a
        # frame; the earlier samba's flesh still moved 0.33).
        frames = self.samba()
        speed = {f: flesh_speed(frames[f - 1], frames[f]) for f in range(16, 20)}
        self.assertLess(speed[17], speed[16])
        self.assertLess(speed[18], speed[17])
        self.assertLess(speed[19], speed[18])
        self.assertLess(speed[19], 0.25 * speed[16])
        self.assertLess(speed[19], 0.15)


class JumpWithHair(Motion):
    """4.10.3, Fig 4.19 (decision 71): the hair, relative to the head."""

    @classmethod
    def setUpClass(cls):
        cls.runs = {}

    def tips(self, *sets):
        """Per frame, the mean height of the strands' last primitives over the head's."""
        if sets not in JumpWithHair.runs:
            out = []
            for frame in self.animate(DANCER, HAIR, *sets):
                head = centres(frame, "Dancer/head")
                top = max(c[1] for c in head)
                tips = [p["center"][1] for p in frame["primitives"]
                        if "/strand#" in p["component"] and p["index"] == 9]
                out.append(sum(tips) / len(tips) - top)
            JumpWithHair.runs[sets] = out
        return JumpWithHair.runs[sets]

    def test_the_hair_falls_while_she_crouches_and_hangs_while_she_rises(self):
        t = self.tips()
        self.assertGreater(t[0], -1.0)  # grown outwards from the head (frame a1)
        self.assertLess(t[6], t[0] - 8)  # "her hair falls down under gravity" (a2-a6)
        for f in range(7, 15):  # "during the motion up the hair continues to fall down"
            self.assertLess(t[f], -10, f"frame {f}")

    def test_the_hair_lifts_only_slightly_on_the_way_down(self):
        t = self.tips()
        for f in range(15, 23):  # a14-a21: "the hair moves slightly upwards"
            self.assertLess(t[f], -6, f"frame {f}")
        self.assertGreater(max(t[15:23]), t[12] + 1)

    def test_the_variants_differ_as_the_text_says(self):
        t = self.tips()
        lighter = self.tips("gravity (0,-5,0)")
        looser = self.tips("flesh firmness 0.2 0.1")
        suspended = self.tips("damping -0.1 0.5", "bounce full")
        # b: "stays longer in the air before falling down" and "higher above the shoulders"
        self.assertGreater(lighter[2], t[2] + 3)
        self.assertGreater(sum(lighter[26:31]), sum(t[26:31]))
        # c: "longer and thinner chains of primitives"
        self.assertLess(looser[12], t[12] - 5)
        # d: "hair staying above the head, not falling flatly on it"
        self.assertGreater(sum(suspended[24:31]) / 7, sum(t[24:31]) / 7 + 1)


class CoherenceLoss(Motion):
    """Fig 3.2 (fig-3.01-3.02.sh): the Dancer's hand pulled away, without and with
    connections."""

    def test_without_connections_the_hand_comes_away_and_with_them_the_arm_follows(self):
        loose = self.animate(DANCER, HAND_PULL, "network none", "adjacent off")
        coherent = self.animate(DANCER, HAND_PULL)
        for frames, follows in ((loose, False), (coherent, True)):
            moved = math.dist(centres(frames[0], "Dancer/l_forearm")[2],
                              centres(frames[4], "Dancer/l_forearm")[2])
            with self.subTest(coherence=follows):
                if follows:
                    self.assertGreater(moved, 2.0)
                else:
                    self.assertEqual(moved, 0.0)


class MaximumCoherenceDistance(Motion):
    """Fig 3.23 (connections.py): two primitives d_max apart touch at one point, the
    field's minimum between them being the isovalue (3.4.2)."""

    def test_the_field_between_two_primitives_at_d_max_just_reaches_the_iso(self):
        pair = "iso 0.5\nobject Pair\n  component c\n    point (0,0,0) POV 1.5 1\n" \
               "    point ({},0,0) POV 1 1\nend\n"
        anim = self.write("pair.anim", "object Pair\nframes 0 1\nfirmness 0 0\n"
                                       "times 1 1\n  move c 1 (0,0,0)\nend\n")
        r = self.ok("animate", self.write("rest.model", pair.format(1.2)), anim, "-q")
        d = parse_cache(r.stdout)[0]["connections"][0]["r_max"]  # R_max = d_max at f_max 0
        pts = self.write("line.txt", "".join(f"{d * i / 400} 0 0\n" for i in range(401)))
        r = self.ok("field", self.write("apart.model", pair.format(d)), "--points", pts)
        low = min(float(line.split()[3]) for line in r.stdout.splitlines()
                  if not line.startswith("#"))
        self.assertAlmostEqual(low, 0.5, delta=1e-3)


class JumpLanding(Motion):
    """4.8.3, Fig 4.11 (decision 74): "landing in the second dance position (feet outwards,
    legs apart, knees bent, body resting along its axis) with arms open and chest facing
    the ceiling". The Dancer's left is -x, her front -z."""

    def landing(self, anim):
        last = self.animate(DANCER, anim)[-1]
        return lambda component: centres(last, "Dancer/" + component)

    def test_the_reading_of_the_text_lands_in_second(self):
        at = self.landing(JUMP_SECOND)
        shoulders = at("r_upper_arm")[0][0] - at("l_upper_arm")[0][0]
        self.assertGreater(at("r_hand")[-1][0] - at("l_hand")[-1][0], shoulders + 20)  # open
        hips = at("r_thigh")[0][0] - at("l_thigh")[0][0]
        self.assertGreater(at("r_lower_leg")[0][0] - at("l_lower_leg")[0][0], hips + 4)  # apart
        for side, out in (("l", -1), ("r", 1)):
            thigh, shin, foot = at(side + "_thigh"), at(side + "_lower_leg"), at(side + "_foot")
            with self.subTest(leg=side):
                bend = math.degrees(math.acos(
                    sum((t1 - t0) * (s1 - s0) for t0, t1, s0, s1 in
                        zip(thigh[0], thigh[-1], shin[0], shin[-1]))
                    / math.dist(thigh[0], thigh[-1]) / math.dist(shin[0], shin[-1])))
                self.assertGreater(bend, 20)  # knees bent
                self.assertGreater(out * (foot[-1][0] - foot[0][0]), 1)  # toes outwards
        # the chest to the ceiling: the head leans back (+z) over the hips
        self.assertGreater(at("head")[-1][2] - at("pelvis")[0][2], 3)

    def test_the_transcription_crosses_arms_and_legs(self):
        # What the figure's first row shows and its note says: both hands end on her right,
        # and each foot on the other's side.
        at = self.landing(JUMP)
        self.assertGreater(at("l_hand")[-1][0], 0)
        self.assertGreater(at("l_foot")[-1][0], 0)
        self.assertLess(at("r_foot")[-1][0], 0)


if __name__ == "__main__":
    unittest.main()
