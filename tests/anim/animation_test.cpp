// SPDX-License-Identifier: Apache-2.0
// The animation engine (anim/animation.h): determinism, frame order independence, the
// motion cache round trip, and the thesis examples' invariants.
#include "anim/animation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <utility>

#include "anim/anim_parser.h"
#include "core/error.h"
#include "core/field.h"
#include "anim/motion_cache.h"
#include "anim/motion_cache_writer.h"
#include "tests/core/test_support.h"

namespace clay::anim {
namespace {

using test::loadExample;
using test::sourcePath;

AnimScript script(const Scene& model, const std::string& anim,
                  const std::vector<std::string>& sets = {}) {
  std::vector<SourceText> overrides;
  for (const auto& s : sets) overrides.emplace_back("--set", s);
  return loadAnimation(sourcePath("examples/" + anim), model, overrides);
}

void expectSamePrimitives(const Scene& a, const Scene& b, int frame) {
  ASSERT_EQ(a.primitives.size(), b.primitives.size()) << "frame " << frame;
  ASSERT_EQ(a.components.size(), b.components.size());
  for (size_t i = 0; i < a.primitives.size(); ++i) {
    const Primitive& p = a.primitives[i];
    const Primitive& q = b.primitives[i];
    ASSERT_EQ(p.center, q.center) << "frame " << frame << " primitive " << i;
    ASSERT_EQ(p.end, q.end);
    ASSERT_EQ(p.radius(), q.radius());
    ASSERT_EQ(p.strength(), q.strength());
    ASSERT_EQ(p.potential.kind(), q.potential.kind());
  }
  for (size_t c = 0; c < a.components.size(); ++c) {
    ASSERT_EQ(a.components[c].name, b.components[c].name);
    ASSERT_EQ(a.components[c].firstPrimitive, b.components[c].firstPrimitive);
  }
  ASSERT_TRUE(a.blending == b.blending);
}

TEST(Animation, SameInputsGiveBitwiseEqualFrames) {
  const Scene model = loadExample("stickleg.model");
  AnimationSource a(model, script(model, "stickleg-samba.anim"));
  AnimationSource b(model, script(model, "stickleg-samba.anim"));
  for (int f = a.frames().first; f <= a.frames().last; ++f) {
    expectSamePrimitives(a.sceneAt(f), b.sceneAt(f), f);
  }
}

TEST(Animation, FramesInAnyOrderEqualFramesInSequence) {
  const Scene model = loadExample("stickleg.model");
  AnimationSource seq(model, script(model, "stickleg-jump.anim"));
  std::vector<Scene> frames;
  for (int f = seq.frames().first; f <= seq.frames().last; ++f) frames.push_back(seq.sceneAt(f));
  AnimationSource any(model, script(model, "stickleg-jump.anim"));
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(seq.frames().first, seq.frames().last);
  for (int k = 0; k < 12; ++k) {
    const int f = pick(rng);
    expectSamePrimitives(any.sceneAt(f), frames[static_cast<size_t>(f - seq.frames().first)], f);
  }
}

TEST(Animation, MotionCacheRoundTripIsExact) {
  const Scene model = loadExample("dancer.model");
  AnimationSource source(model, script(model, "dancer-lean-hair.anim"));
  const std::string path = ::testing::TempDir() + "clay-animation-roundtrip.jsonl";
  {
    std::ofstream out(path, std::ios::binary);
    out << motionCacheHeader("dancer.model", source.iso(), source.connections()) << '\n';
    for (int f = source.frames().first; f <= source.frames().last; ++f) {
      const Scene s = source.sceneAt(f);
      out << motionCacheFrame(f, s, source.lastReport().changed) << '\n';
    }
  }
  MotionCache cache(model, path);
  EXPECT_EQ(cache.frames().first, source.frames().first);
  EXPECT_EQ(cache.frames().last, source.frames().last);
  EXPECT_EQ(cache.connections().size(), source.connections().size());
  EXPECT_GT(cache.derivedComponentCount(), 0);
  AnimationSource again(model, script(model, "dancer-lean-hair.anim"));
  for (int f = source.frames().first; f <= source.frames().last; ++f) {
    expectSamePrimitives(cache.sceneAt(f), again.sceneAt(f), f);
  }
  std::remove(path.c_str());
}

// `preserve volume`: the correction is a function of the frame alone (the same bits in any
// order, from two sources), it changes strengths only, and the motion cache carries it.
TEST(Animation, PreservedVolumeIsDeterministicAndCarriedByTheMotionCache) {
  const Scene model = loadExample("stickleg.model");
  const std::vector<std::string> sets = {"preserve volume", "frames 0 4"};
  AnimationSource kept(model, script(model, "stickleg-samba.anim", sets));
  AnimationSource free(model, script(model, "stickleg-samba.anim", {"frames 0 4"}));
  ASSERT_NE(kept.volumeKeeper(), nullptr);
  EXPECT_EQ(free.volumeKeeper(), nullptr);
  const std::string path = ::testing::TempDir() + "clay-animation-preserve.jsonl";
  std::vector<Scene> frames;
  bool corrected = false;
  {
    std::ofstream out(path, std::ios::binary);
    out << motionCacheHeader("stickleg.model", kept.iso(), kept.connections()) << '\n';
    for (int f = 0; f <= 4; ++f) {
      frames.push_back(kept.sceneAt(f));
      const auto& v = kept.lastReport().volume;
      ASSERT_TRUE(v.has_value());
      for (size_t o = 0; o < v->after.size(); ++o) {
        EXPECT_LE(std::abs(v->after[o]), kept.volumeKeeper()->tolerance()) << "frame " << f;
        if (v->lambda[o] != 0) corrected = true;
      }
      out << motionCacheFrame(f, frames.back(), kept.lastReport().changed) << '\n';
      // Only strengths differ from the uncorrected animation.
      const Scene u = free.sceneAt(f);
      ASSERT_EQ(u.primitives.size(), frames.back().primitives.size());
      for (size_t i = 0; i < u.primitives.size(); ++i) {
        EXPECT_EQ(u.primitives[i].center, frames.back().primitives[i].center);
        EXPECT_EQ(u.primitives[i].radius(), frames.back().primitives[i].radius());
      }
    }
  }
  EXPECT_TRUE(corrected);
  AnimationSource again(model, script(model, "stickleg-samba.anim", sets));
  for (const int f : {3, 1, 4, 0, 2}) expectSamePrimitives(again.sceneAt(f), frames[size_t(f)], f);
  MotionCache cache(model, path);
  for (int f = 0; f <= 4; ++f) expectSamePrimitives(cache.sceneAt(f), frames[size_t(f)], f);
  std::remove(path.c_str());
}

TEST(Animation, ChangedListsExactlyThePrimitivesThatMoved) {
  const Scene model = loadExample("dancer.model");
  AnimationSource source(model, script(model, "dancer-jump.anim"));
  Scene previous = source.sceneAt(0);
  EXPECT_TRUE(source.lastReport().changed.empty());
  for (int f = 1; f <= source.frames().last; ++f) {
    const Scene s = source.sceneAt(f);
    size_t moved = 0;
    for (size_t i = 0; i < s.primitives.size(); ++i)
      moved += s.primitives[i].center != previous.primitives[i].center;
    EXPECT_EQ(source.lastReport().changed.size(), moved) << "frame " << f;
    previous = s;
  }
}

TEST(Animation, TranslateMovesTheAnchorByItsFraction) {
  const Scene model = loadExample("dancer.model");
  AnimationSource source(model, script(model, "dancer-jump-hair.anim"));
  // times 7 12 translate waist (0,10,0) and times 2 6 translate waist (0,-1,0): at frame 9
  // 3/6 of the rise and all of the crouch.
  const Scene s = source.sceneAt(9);
  const int waist = model.findComponent("Dancer/waist");
  const Vec3 rest =
      model.primitives[model.components[static_cast<size_t>(waist)].firstPrimitive].center;
  const Vec3 now = s.primitives[s.components[static_cast<size_t>(waist)].firstPrimitive].center;
  EXPECT_NEAR(now.y() - rest.y(), -1.0 + 5.0, 1e-12);
  EXPECT_NEAR(now.x(), rest.x(), 1e-12);
}

TEST(Animation, TripodStaysAboveTheFloorAndKeepsItsDeformation) {
  const Scene model = loadExample("tripod.model");
  AnimationSource source(model, script(model, "tripod.anim"));
  EXPECT_EQ(source.frames().first, 0);
  EXPECT_EQ(source.frames().last, 75);
  const int trunk = model.findComponent("Tripod/trunkhead");
  const auto head = model.components[static_cast<size_t>(trunk)].firstPrimitive;
  double top = -1e9;
  for (int f = 0; f <= 75; ++f) {
    const Scene s = source.sceneAt(f);
    for (const Primitive& p : s.primitives) {
      const double riso = *p.potential.isoRadius(s.iso);
      EXPECT_GE(p.center.z(), riso - 1e-9) << "frame " << f;
    }
    if (f == 40) top = s.primitives[head].center.z();
  }
  // The jump: the trunkhead is highest around frame 40, well above its rest height.
  EXPECT_GT(top, model.primitives[head].center.z() + 1.0);
  // Plastic (3.5): the last frame is not the rest pose.
  const Scene last = source.sceneAt(75);
  double moved = 0.0;
  for (size_t i = 0; i < last.primitives.size(); ++i)
    moved = std::max(moved, (last.primitives[i].center - model.primitives[i].center).norm());
  EXPECT_GT(moved, 0.5);
}

TEST(Animation, TripodConnectionsFollowTheTraversal) {
  const Scene model = loadExample("tripod.model");
  // Without the floor (which lifts generators after propagation) the network, a tree,
  // holds every connection after every frame.
  AnimationSource source(model, script(model, "tripod.anim", {"floor off"}));
  // Within each leg and from each leg's knee to the trunkhead: 3 + 3 connections.
  ASSERT_EQ(source.connections().size(), 6u);
  for (const MotionConnection& c : source.connections()) EXPECT_LE(c.rMin, c.rMax);
  int moved = 0;
  for (int f = 0; f <= 75; ++f) {
    source.sceneAt(f);
    EXPECT_EQ(source.lastReport().breached, 0) << "frame " << f;
    moved += source.lastReport().coherenceMoved;
  }
  EXPECT_GT(moved, 75);  // the moves drag others along
}

TEST(Animation, SticklegHasACoatOfAboutTwoHundredPrimitives) {
  const Scene model = loadExample("stickleg.model");
  AnimationSource source(model, script(model, "stickleg-jump.anim"));
  EXPECT_GE(source.fleshCount(), 150);
  EXPECT_LE(source.fleshCount(), 260);
  const Scene s = source.sceneAt(0);
  EXPECT_GE(s.findComponent("Stickleg/stick/flesh"), 0);
  EXPECT_GE(s.findComponent("Stickleg/leg/flesh"), 0);
}

// The lowest field value along the Dancer's neck: from the neck's primitive through the
// top_spine joint to the head's lowest primitive (a bent line when the head turns). With
// `alone`, of the head, the neck and what is round them only (the torso and the neck's
// joints): the other limbs' primitives lose their influence, so that an arm crossing the
// axis (in frames 6-7 of the jump) does not count.
Scene withTheNeckAlone(Scene s) {
  for (SceneComponent& c : s.components) {
    if (c.name == "Dancer/head" || c.name == "Dancer/neck" || c.name == "Dancer/top_spine" ||
        c.name == "Dancer/torso" || c.name == "Dancer/low_neck#1") {
      continue;
    }
    for (std::uint32_t k = c.firstPrimitive; k < c.firstPrimitive + c.primitiveCount; ++k) {
      Potential& p = s.primitives[k].potential;
      p = Potential(p.kind(), 1e-6, p.strength());
    }
  }
  return s;
}

double lowestAlongTheNeck(Scene s, bool alone = false) {
  if (alone) s = withTheNeckAlone(std::move(s));
  const auto centre = [&](const char* name, std::uint32_t k) {
    const int c = s.findComponent(name);
    EXPECT_GE(c, 0) << name;
    return s.primitives[s.components[static_cast<size_t>(c)].firstPrimitive + k].center;
  };
  const Vec3 neck = centre("Dancer/neck", 0), joint = centre("Dancer/top_spine", 0),
             head = centre("Dancer/head", 2);
  const SceneField field(s);
  double lowest = 1e300;
  for (int i = 0; i <= 200; ++i) {
    const double t = i / 100.0;
    const Vec3 p =
        t <= 1 ? Vec3(neck + t * (joint - neck)) : Vec3(joint + (t - 1) * (head - joint));
    lowest = std::min(lowest, field.value(p));
  }
  return lowest;
}

// Issue 17: the head is attached to the neck (decision 65) at rest and through the jump.
// The OCR's literal reading leaves a gap at rest, where the field dips below iso.
TEST(Animation, DancerHeadStaysOnItsNeckThroughTheJump) {
  const Scene model = loadExample("dancer.model");
  EXPECT_GE(lowestAlongTheNeck(model), model.iso);
  AnimationSource source(model, script(model, "dancer-jump.anim"));
  for (int f = source.frames().first; f <= source.frames().last; ++f) {
    EXPECT_GE(lowestAlongTheNeck(source.sceneAt(f), true), model.iso) << "frame " << f;
  }
  const Scene literal = loadExample("dancer-literal.model");
  EXPECT_LT(lowestAlongTheNeck(literal), literal.iso);
}

// The narrowest cross-section of the Dancer's neck (world units): from the low_neck joint,
// inside the torso, through the neck's primitive and the top_spine joint to the head's
// lowest primitive, a section every 0.05 units (a quarter of a pixel of the figures'
// 320x240 strips, where the Dancer is about 0.2 units a pixel) perpendicular to the axis;
// in each, the shortest of 24 rays from the axis to the isosurface (to 0.01 units). A
// point of the axis outside the surface is a section of radius 0.
double narrowestNeckSection(const Scene& s) {
  const auto centre = [&](const char* name, std::uint32_t k) {
    const int c = s.findComponent(name);
    EXPECT_GE(c, 0) << name;
    return s.primitives[s.components[static_cast<size_t>(c)].firstPrimitive + k].center;
  };
  const std::vector<Vec3> axis = {centre("Dancer/low_neck#1", 0), centre("Dancer/neck", 0),
                                  centre("Dancer/top_spine", 0), centre("Dancer/head", 2)};
  const SceneField field(s);
  const auto inside = [&](const Vec3& p) { return field.value(p) >= s.iso; };
  double narrowest = 1e300;
  for (size_t k = 0; k + 1 < axis.size(); ++k) {
    const Vec3 along = (axis[k + 1] - axis[k]).normalized();
    const Vec3 u =
        along.cross(std::abs(along.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)).normalized();
    const Vec3 v = along.cross(u);
    const int sections = static_cast<int>((axis[k + 1] - axis[k]).norm() / 0.05);
    for (int i = 0; i <= sections; ++i) {
      const Vec3 o = axis[k] + (i * 0.05) * along;
      for (int d = 0; d < 24; ++d) {
        const double a = 2 * M_PI * d / 24;
        const Vec3 dir = std::cos(a) * u + std::sin(a) * v;
        // Out in steps of 0.1 to the first point outside (3 units is wider than any neck),
        // then bisected.
        double lo = 0, hi = 0;
        while (hi < 3 && inside(o + hi * dir)) lo = hi, hi += 0.1;
        if (hi == 0) return 0;
        while (hi - lo > 0.01) {
          const double mid = 0.5 * (lo + hi);
          (inside(o + mid * dir) ? lo : hi) = mid;
        }
        narrowest = std::min(narrowest, lo);
      }
    }
  }
  return narrowest;
}

// Issue 26: the neck reads as a neck (decision 90). At rest its narrowest section is no
// thinner than the neck's primitive alone (POV 3 1.2 at iso 0.8: r_iso = 1.285); measured
// 1.46, under the chin. Without the `blendable` lines the joins were pinched to the
// isosurface: a section of radius 0 where the neck met the torso (the axis at F = 0.79);
// the OCR's script also has one under its floating head.
TEST(Animation, DancerNeckIsAsThickAsTheNeckPrimitiveAlone) {
  const Scene model = loadExample("dancer.model");
  const int neck = model.findComponent("Dancer/neck");
  const Primitive& p = model.primitives[model.components[static_cast<size_t>(neck)].firstPrimitive];
  const double alone = *p.potential.isoRadius(model.iso);
  EXPECT_NEAR(alone, 3 * std::sqrt(1 - std::sqrt(0.8 / 1.2)), 1e-12);
  EXPECT_GE(narrowestNeckSection(model), alone);
  EXPECT_LT(narrowestNeckSection(loadExample("dancer-literal.model")), 0.5);
  // Through the jump too, with the other limbs left out as above (an arm crosses the
  // torso's top in frames 6-7).
  AnimationSource source(model, script(model, "dancer-jump.anim"));
  for (int f = source.frames().first; f <= source.frames().last; ++f) {
    EXPECT_GE(narrowestNeckSection(withTheNeckAlone(source.sceneAt(f))), alone) << "frame " << f;
  }
}

TEST(Animation, DancerHairIsEightStrands) {
  const Scene model = loadExample("dancer.model");
  AnimationSource source(model, script(model, "dancer-jump-hair.anim"));
  const Scene s = source.sceneAt(0);
  for (int k = 1; k <= 8; ++k) {
    EXPECT_GE(s.findComponent("Dancer/head/strand#" + std::to_string(k)), 0) << k;
  }
  EXPECT_TRUE(source.warnings().empty()) << source.warnings().front();
}

TEST(Animation, FleshSettlesAfterTheComponentsStop) {
  const Scene model = loadExample("stickleg.model");
  AnimationSource source(model, script(model, "stickleg-samba.anim", {"frames 0 60"}));
  double peak = 0.0;
  for (int f = 0; f <= 16; ++f)
    peak = std::max(peak, (source.sceneAt(f), source.lastReport().kineticEnergy));
  double late = 0.0;
  for (int f = 50; f <= 60; ++f)
    late = std::max(late, (source.sceneAt(f), source.lastReport().kineticEnergy));
  EXPECT_LT(late, 0.1 * peak);
}

// How many of the chunk's primitives have moved, and how far the others went in total.
std::pair<int, double> chunkMotion(const std::string& anim, int frame,
                                   const std::vector<std::string>& sets = {}) {
  const Scene model = loadExample("clay-chunk.model");
  AnimationSource source(model, script(model, anim, sets));
  const Scene s = source.sceneAt(frame);
  int moved = 0;
  double others = 0.0;
  for (size_t i = 0; i < s.primitives.size(); ++i) {
    const double d = (s.primitives[i].center - model.primitives[i].center).norm();
    moved += d > 0.0;
    if (i > 0) others += d;
  }
  return {moved, others};
}

TEST(Animation, MoreConnectionsFromTheMovedPrimitiveMakeTheMotionMoreImmediate) {
  // Figs 3.26-3.28: primitive 0 has 1, 3 and 5 connections.
  const int chain = chunkMotion("chunk-pull-chain.anim", 3).first;
  const int star = chunkMotion("chunk-pull-star.anim", 3).first;
  const int neighbours = chunkMotion("chunk-pull-neighbours.anim", 3).first;
  EXPECT_LT(chain, star);
  EXPECT_LE(star, neighbours);
  EXPECT_EQ(neighbours, 9);
}

TEST(Animation, AFirmChunkDragsMoreOfItselfAlongThanALooseOne) {
  // Figs 3.29-3.30: the same pull; with f_max = 0.9 the others follow sooner and further.
  for (int frame : {3, 6, 10}) {
    EXPECT_GT(chunkMotion("chunk-pull-firm.anim", frame).second,
              chunkMotion("chunk-pull-loose.anim", frame).second)
        << "frame " << frame;
  }
}

TEST(Animation, CyclesStayBreachedUnlessIterated) {
  // Fig 3.31: the thesis's traversal leaves connections of a cyclic network breached;
  // the relaxation sweeps repair them.
  const Scene model = loadExample("clay-chunk.model");
  AnimationSource thesis(model, script(model, "chunk-three-pulls.anim"));
  AnimationSource iterated(model, script(model, "chunk-three-pulls.anim", {"iterate 200"}));
  int thesisBreaches = 0;
  for (int f = 1; f <= 24; ++f) {
    thesis.sceneAt(f);
    iterated.sceneAt(f);
    thesisBreaches += thesis.lastReport().breached;
    EXPECT_EQ(iterated.lastReport().breached, 0) << "frame " << f;
  }
  EXPECT_GT(thesisBreaches, 0);
}

TEST(Animation, RefusesAFleshLayerTooLargeToAnimateBeforeBuildingIt) {
  const Scene model = loadExample("dancer.model");
  // 1 degree steps on every primitive of the torso and pelvis: 64,981 samples each.
  EXPECT_THROW(AnimationSource(model, script(model, "dancer-jump.anim",
                                             {"coat torso steps 1 1", "coat pelvis steps 1 1"})),
               RefusedError);
}

TEST(Animation, RefusesFramesBeforeZero) {
  const Scene model = loadExample("dancer.model");
  EXPECT_THROW(AnimationSource(model, script(model, "dancer-jump.anim"), FrameRange{-2, 3}),
               ModelError);
}

}  // namespace
}  // namespace clay::anim
