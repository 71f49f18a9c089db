// SPDX-License-Identifier: Apache-2.0
// Knob control of thesis 4.10 (READING-NOTES 8): the quadratic mappings and the table of
// parameters each knob turns.
#include "anim/knobs.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace clay::anim {
namespace {

TEST(Knobs, IncreasingMappingHitsItsThreePoints) {
  EXPECT_DOUBLE_EQ(knobValue(-1, 2, 5, 11), 2);
  EXPECT_EQ(knobValue(0, 2, 5, 11), 5);
  EXPECT_DOUBLE_EQ(knobValue(1, 2, 5, 11), 11);
  // Closed form between them: p(0.5) = -0.125*2 + 0.75*5 + 0.375*11 = 7.625.
  EXPECT_DOUBLE_EQ(knobValue(0.5, 2, 5, 11), 7.625);
  EXPECT_DOUBLE_EQ(knobValue(-0.5, 2, 5, 11), 0.375 * 2 + 0.75 * 5 - 0.125 * 11);
}

TEST(Knobs, DecreasingMappingHitsItsThreePoints) {
  EXPECT_DOUBLE_EQ(knobValueDecreasing(1, 2, 5, 11), 2);
  EXPECT_EQ(knobValueDecreasing(0, 2, 5, 11), 5);
  EXPECT_DOUBLE_EQ(knobValueDecreasing(-1, 2, 5, 11), 11);
  EXPECT_DOUBLE_EQ(knobValueDecreasing(0.5, 0, 0.5, 1), 0.25);  // linear for a centred init
}

TEST(Knobs, MappingsAreMonotonicInK) {
  for (double init : {0.1, 0.3, 0.5, 0.8, 0.9, 1.0, 0.0}) {
    double prevUp = knobValue(-1, 0, init, 1), prevDown = knobValueDecreasing(-1, 0, init, 1);
    for (int i = -99; i <= 100; ++i) {
      const double k = i / 100.0;
      const double up = knobValue(k, 0, init, 1), down = knobValueDecreasing(k, 0, init, 1);
      EXPECT_GE(up, prevUp) << init << " " << k;
      EXPECT_LE(down, prevDown) << init << " " << k;
      EXPECT_GE(up, 0.0);
      EXPECT_LE(up, 1.0);
      prevUp = up;
      prevDown = down;
    }
  }
}

TEST(Knobs, OvershootIsClamped) {
  // p(k) = 0.9 + 0.5k - 0.4k^2 peaks at k = 0.625 with 1.05625: clamped to p_max.
  EXPECT_EQ(knobValue(0.625, 0, 0.9, 1), 1.0);
  EXPECT_DOUBLE_EQ(knobValue(0.5, 0, 0.9, 1), 1.0);
  EXPECT_DOUBLE_EQ(knobValue(0.25, 0, 0.9, 1), 0.9 + 0.125 - 0.025);
  // The decreasing mirror: p'(k) overshoots below p_min.
  EXPECT_EQ(knobValueDecreasing(0.625, 0, 0.1, 1), 0.0);
}

TEST(Knobs, RejectsKOutsideTheUnitInterval) {
  EXPECT_THROW(knobValue(1.01, 0, 0.5, 1), ModelError);
  EXPECT_THROW(knobValueDecreasing(-2, 0, 0.5, 1), ModelError);
  EXPECT_THROW(knobValue(std::nan(""), 0, 0.5, 1), ModelError);
  AnimParameters p;
  p.knobs[1] = 3;
  EXPECT_THROW(applyKnobs(p), ModelError);
}

AnimParameters sample() {
  AnimParameters p;
  p.firmness = {0.7, 0.3};
  p.componentFirmness = {{2, {0.9, 0.6}}, {5, {0.1, 0.2}}};
  p.fleshFirmness = {0.55, 0.35};
  p.physics.damping = {0.3, 0.7};
  p.physics.gravity = Vec3(0.3, -9.7, 0.1);
  p.physics.massScale = 1.7;
  return p;
}

void expectSame(const AnimParameters& a, const AnimParameters& b) {
  EXPECT_EQ(a.firmness, b.firmness);
  EXPECT_EQ(a.componentFirmness, b.componentFirmness);
  EXPECT_EQ(a.fleshFirmness, b.fleshFirmness);
  EXPECT_EQ(a.physics.damping, b.physics.damping);
  EXPECT_EQ(a.physics.gravity, b.physics.gravity);
  EXPECT_EQ(a.physics.massScale, b.physics.massScale);
  EXPECT_EQ(a.physics.timeStep, b.physics.timeStep);
  EXPECT_EQ(a.knobs, b.knobs);
}

TEST(Knobs, ZeroKnobsChangeNothing) {
  const AnimParameters p = sample();
  expectSame(applyKnobs(p), p);
  // A damping beyond the [0, 1] limits is kept too (limits widen to hold p_init).
  AnimParameters q = sample();
  q.physics.damping = {1.2};
  expectSame(applyKnobs(q), q);
}

TEST(Knobs, SquashStretchLoosensComponents) {
  AnimParameters p = sample();
  p.knobs[static_cast<size_t>(Knob::SquashStretch)] = 1;
  AnimParameters r = applyKnobs(p);
  EXPECT_EQ(r.firmness, (Firmness{0.0, 0.0}));
  for (const auto& cf : r.componentFirmness) EXPECT_EQ(cf.second, (Firmness{0.0, 0.0}));
  EXPECT_EQ(r.componentFirmness[1].first, 5);
  EXPECT_EQ(r.fleshFirmness, p.fleshFirmness);  // flesh untouched
  EXPECT_EQ(r.physics.damping, p.physics.damping);
  EXPECT_EQ(r.knobs, (std::array<double, 3>{0, 0, 0}));

  p.knobs[static_cast<size_t>(Knob::SquashStretch)] = -1;
  r = applyKnobs(p);
  EXPECT_EQ(r.firmness, (Firmness{1.0, 1.0}));
  for (const auto& cf : r.componentFirmness) EXPECT_EQ(cf.second, (Firmness{1.0, 1.0}));

  p.knobs[static_cast<size_t>(Knob::SquashStretch)] = 0.5;
  r = applyKnobs(p);
  EXPECT_LT(r.firmness.fMin, p.firmness.fMin);
  EXPECT_LT(r.firmness.fMax, p.firmness.fMax);
}

TEST(Knobs, FollowThroughLoosensAndLivensTheFlesh) {
  AnimParameters p = sample();
  p.knobs[static_cast<size_t>(Knob::FollowThrough)] = 1;
  AnimParameters r = applyKnobs(p);
  EXPECT_EQ(r.fleshFirmness, (Firmness{0.0, 0.0}));
  EXPECT_EQ(r.physics.damping, (std::vector<double>{1.0, 1.0}));
  EXPECT_NEAR((r.physics.gravity - 2.0 * p.physics.gravity).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.physics.massScale, 4.0 * 1.7, 1e-12);
  EXPECT_EQ(r.firmness, p.firmness);  // components untouched

  p.knobs[static_cast<size_t>(Knob::FollowThrough)] = -1;
  r = applyKnobs(p);
  EXPECT_EQ(r.fleshFirmness, (Firmness{1.0, 1.0}));
  EXPECT_EQ(r.physics.damping, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(r.physics.gravity.norm(), 0.0);
  EXPECT_NEAR(r.physics.massScale, 0.25 * 1.7, 1e-12);

  // Halfway: gravity's limits are centred on it, so it grows linearly and keeps its
  // direction.
  p.knobs[static_cast<size_t>(Knob::FollowThrough)] = 0.5;
  r = applyKnobs(p);
  EXPECT_NEAR((r.physics.gravity - 1.5 * p.physics.gravity).norm(), 0.0, 1e-12);
}

TEST(Knobs, ExaggerationTurnsEverything) {
  AnimParameters p = sample();
  p.knobs[static_cast<size_t>(Knob::Exaggeration)] = 1;
  const AnimParameters r = applyKnobs(p);
  EXPECT_EQ(r.firmness, (Firmness{0.0, 0.0}));
  EXPECT_EQ(r.fleshFirmness, (Firmness{0.0, 0.0}));
  EXPECT_EQ(r.physics.damping, (std::vector<double>{1.0, 1.0}));
  EXPECT_NEAR(r.physics.massScale, 4.0 * 1.7, 1e-12);

  // It starts from what the other knobs left: squash_stretch -1 then exaggeration 1.
  AnimParameters q = sample();
  q.knobs = {-1, 0, 1};
  EXPECT_EQ(applyKnobs(q).firmness, (Firmness{0.0, 0.0}));
  q.knobs = {-1, 0, 0.5};
  const AnimParameters s = applyKnobs(q);
  EXPECT_DOUBLE_EQ(s.firmness.fMin, knobValueDecreasing(0.5, 0, 1, 1));
}

TEST(Knobs, Names) {
  EXPECT_EQ(knobFromName("squash_stretch"), Knob::SquashStretch);
  EXPECT_EQ(knobFromName("follow_through"), Knob::FollowThrough);
  EXPECT_EQ(knobFromName("exaggeration"), Knob::Exaggeration);
  EXPECT_EQ(knobFromName("squash"), std::nullopt);
}

}  // namespace
}  // namespace clay::anim
