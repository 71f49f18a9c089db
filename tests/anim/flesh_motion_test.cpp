// SPDX-License-Identifier: Apache-2.0
#include "anim/flesh_motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/error.h"
#include "anim/flesh.h"
#include "tests/anim/flesh_test_support.h"
#include "tests/core/test_support.h"

namespace clay::anim {
namespace {

using test::loneSphere;


std::vector<Primitive> moved(const std::vector<Primitive>& prims, const Vec3& t) {
  std::vector<Primitive> out = prims;
  for (Primitive& p : out) {
    p.center += t;
    p.end += t;
  }
  return out;
}

// A hand-made layer: one component primitive (POV 4 1) and one flesh primitive.
FleshLayer singleFlesh(const Vec3& at, DistanceRange range) {
  FleshLayer layer;
  layer.iso = 0.5;
  layer.groups.push_back({0, "flesh"});
  FleshPrimitive f;
  f.primitive = Primitive::point(at, Potential(PotentialKind::Pov, 2, 1));
  f.parent = 0;
  f.range = range;
  f.isoRadius = *f.primitive.potential.isoRadius(0.5);
  f.mass = 2.0;
  f.restPosition = at;
  layer.primitives.push_back(f);
  return layer;
}

const std::vector<Primitive> kOrigin{
    Primitive::point(Vec3::Zero(), Potential(PotentialKind::Pov, 4, 1))};

StrandDef strandOn(Vec3 at, Vec3 direction, int count) {
  StrandDef s;
  s.attachment = at;
  s.direction = direction;
  s.count = count;
  return s;
}

// Checks every flesh primitive against its range around its parent's current position.
void expectInRange(const FleshSimulator& sim, const std::vector<Primitive>& components, int frame) {
  const auto& prims = sim.primitives();
  for (size_t i = 0; i < prims.size(); ++i) {
    const FleshPrimitive& f = prims[i];
    const Vec3 parent = f.parentFlesh >= 0
                            ? prims[static_cast<size_t>(f.parentFlesh)].primitive.center
                            : parentAnchor(components[static_cast<size_t>(f.parent)], f.anchor);
    const double d = (f.primitive.center - parent).norm();
    ASSERT_TRUE(f.range.contains(d, 1e-9))
        << "frame " << frame << " flesh " << i << ": " << d << " not in [" << f.range.rMin << ", "
        << f.range.rMax << "]";
  }
}

TEST(FleshMotion, LennardJonesVanishesAtEquilibriumAttractsBeyondRepelsInside) {
  PhysicsParameters p;
  const Vec3 gi(1, 2, 3);
  const Vec3 dir = Vec3(1, -2, 2) / 3.0;
  const double r = 1.7;
  EXPECT_LT(lennardJonesForce(gi, gi + r * dir, r, p).norm(), 1e-12);
  EXPECT_GT(lennardJonesForce(gi, gi + 1.01 * r * dir, r, p).dot(dir), 0.0);  // towards j
  EXPECT_LT(lennardJonesForce(gi, gi + 0.99 * r * dir, r, p).dot(dir), 0.0);
  EXPECT_LT(lennardJonesForce(gi, gi + 0.3 * r * dir, r, p).dot(dir), 0.0);
  EXPECT_EQ(lennardJonesForce(gi, gi, r, p), Vec3::Zero());
  // Closed form at D = 2 r_ij = 2: a = (1 - 0.8^2)^2, b1/D^2 - b1 r^2/D^4 = 1.875, times D.
  const Vec3 f = lennardJonesForce(Vec3::Zero(), Vec3(2, 0, 0), 1.0, p);
  EXPECT_NEAR(f.x(), 0.36 * 0.36 * 1.875 * 2, 1e-12);
  EXPECT_EQ(f.y(), 0.0);
  // Softened inside r_ij / 2: the LJ term keeps the magnitude it has there; only the
  // cut-off factor a(D) = (1 - (D / 2.5 r)^2)^2 still varies.
  const double atHalf = lennardJonesForce(gi, gi + 0.5 * r * dir, r, p).norm();
  auto a = [](double q) { return std::pow(1 - (q / 2.5) * (q / 2.5), 2); };
  EXPECT_NEAR(lennardJonesForce(gi, gi + 0.1 * r * dir, r, p).norm(), atHalf / a(0.5) * a(0.1),
              1e-12 * atHalf);
  EXPECT_GT(atHalf, lennardJonesForce(gi, gi + 0.6 * r * dir, r, p).norm());
}

TEST(FleshMotion, LennardJonesFadesContinuouslyToZeroAtTheCutOff) {
  PhysicsParameters p;
  const double r = 1.3, dc = p.ljCutoff * r;
  EXPECT_EQ(lennardJonesForce(Vec3::Zero(), Vec3(dc, 0, 0), r, p), Vec3::Zero());
  EXPECT_EQ(lennardJonesForce(Vec3::Zero(), Vec3(dc + 1e-9, 0, 0), r, p), Vec3::Zero());
  EXPECT_EQ(lennardJonesForce(Vec3::Zero(), Vec3(3 * dc, 0, 0), r, p), Vec3::Zero());
  const double justInside = lennardJonesForce(Vec3::Zero(), Vec3(dc - 1e-6, 0, 0), r, p).norm();
  EXPECT_GT(justInside, 0.0);
  EXPECT_LT(justInside, 1e-10);
  const double further = lennardJonesForce(Vec3::Zero(), Vec3(dc - 1e-3, 0, 0), r, p).norm();
  EXPECT_GT(further, justInside);
}

TEST(FleshMotion, LennardJonesObeysNewtonsThirdLaw) {
  PhysicsParameters p;
  const Vec3 a(0.3, -1.2, 4.0), b(1.1, -0.4, 3.1);
  for (double r : {0.7, 1.0, 1.5, 3.0}) {
    const Vec3 fab = lennardJonesForce(a, b, r, p), fba = lennardJonesForce(b, a, r, p);
    EXPECT_GT(fab.norm(), 0.0);
    EXPECT_EQ(fab, -fba);
  }
}

TEST(FleshMotion, GeometricSmallMoveLeavesFleshStillAndFarMovePullsToRMax) {
  FleshSimulator sim(singleFlesh(Vec3(3, 0, 0), {1.5, 3.5}), {}, FleshMotion::Geometric);
  sim.step(kOrigin, moved(kOrigin, Vec3(0.2, 0.1, 0)));
  EXPECT_EQ(sim.primitives()[0].primitive.center, Vec3(3, 0, 0));
  // Moving away to x = -10: pulled along the line to the parent, R_max behind it.
  sim.step(moved(kOrigin, Vec3(0.2, 0.1, 0)), moved(kOrigin, Vec3(-10, 0, 0)));
  const Vec3 p = sim.primitives()[0].primitive.center;
  EXPECT_NEAR((p - Vec3(-10, 0, 0)).norm(), 3.5, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.x(), -6.5, 1e-12);
  // Moving onto it pushes it out to R_min.
  sim.step(moved(kOrigin, Vec3(-10, 0, 0)), moved(kOrigin, Vec3(-7, 0, 0)));
  EXPECT_NEAR((sim.primitives()[0].primitive.center - Vec3(-7, 0, 0)).norm(), 1.5, 1e-12);
  EXPECT_EQ(sim.kineticEnergy(), 0.0);
}

// A coat and two strands on a sphere, moved along a wobbly path.
FleshLayer coatAndStrands(const Scene& scene) {
  return generateFlesh(
      scene, {CoatDef{}},
      {strandOn(Vec3(0, 5, 0), Vec3(0, 1, 0), 5), strandOn(Vec3(3, 3, 0), Vec3(1, 1, 0), 4)},
      Firmness{0.5, 0.9}, 1.0);
}

Vec3 pathAt(int frame) {
  const double t = frame;
  return Vec3(3 * std::sin(0.4 * t), 0.5 * t, 2 * std::cos(0.3 * t) - 2);
}

TEST(FleshMotion, EveryStepKeepsEachFleshPrimitiveInItsRange) {
  const Scene scene = loneSphere();
  for (FleshMotion motion : {FleshMotion::Geometric, FleshMotion::Physical}) {
    PhysicsParameters physics;
    physics.substeps = 3;
    physics.velocityAdjust = 0.2;
    FleshSimulator sim(coatAndStrands(scene), physics, motion);
    ASSERT_EQ(sim.primitives().size(), 61u + 5 + 4);
    for (int frame = 1; frame <= 40; ++frame) {
      const auto before = moved(scene.primitives, pathAt(frame - 1));
      const auto after = moved(scene.primitives, pathAt(frame));
      sim.step(before, after);
      expectInRange(sim, after, frame);
    }
    EXPECT_EQ(sim.stepCount(), motion == FleshMotion::Geometric ? 40 : 120);
  }
}

TEST(FleshMotion, FirstStepUnderGravityFollowsTheClosedForm) {
  PhysicsParameters physics;
  physics.drag = 0.0;  // the thesis's equations alone
  physics.timeStep = 0.1;
  physics.substeps = 1;
  FleshLayer layer = singleFlesh(Vec3(3, 0, 0), {0.0, 1e9});
  layer.primitives[0].velocity = Vec3(1, 0, 0.5);
  FleshSimulator sim(layer, physics, FleshMotion::Physical);
  sim.step(kOrigin, kOrigin);
  const double dt = 0.1;
  const Vec3 g = physics.gravity;
  const Vec3 want = Vec3(3, 0, 0) + Vec3(1, 0, 0.5) * dt + g * dt * dt;
  EXPECT_NEAR((sim.primitives()[0].primitive.center - want).norm(), 0.0, 1e-14);
  EXPECT_NEAR((sim.primitives()[0].velocity - (Vec3(1, 0, 0.5) + g * dt)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(sim.kineticEnergy(), 0.5 * 2.0 * (Vec3(1, 0, 0.5) + g * dt).squaredNorm(), 1e-12);
}

// Positions far out (a flesh thrown by absurd forces) find their cells without overflow:
// the cell list clamps them (under UBSan this was a float-to-integer overflow and a signed
// overflow in the neighbours' +-1, tests/data/reliability/anim-flesh-int64-overflow.anim).
TEST(FleshMotion, FarPositionsStepWithoutOverflow) {
  PhysicsParameters physics;
  physics.substeps = 1;
  FleshLayer layer = singleFlesh(Vec3(1e300, -1e300, 3), {0.0, 1e301});
  layer.primitives.push_back(layer.primitives[0]);
  layer.primitives[1].primitive.center = layer.primitives[1].primitive.end = Vec3(-1e300, 1e300, 0);
  FleshSimulator sim(layer, physics, FleshMotion::Physical);
  EXPECT_EQ(sim.pairsInReach(100), 0u);
  sim.step(kOrigin, kOrigin);
  EXPECT_TRUE(std::isfinite(sim.primitives()[0].primitive.center.x()));
}

TEST(FleshMotion, ClampReversesAndDampsTheVelocity) {
  PhysicsParameters physics;
  physics.drag = 0.0;
  physics.gravity = Vec3::Zero();
  physics.damping = {0.5};
  physics.timeStep = 0.1;
  physics.substeps = 1;
  FleshLayer layer = singleFlesh(Vec3(3, 0, 0), {1.5, 3.5});
  layer.primitives[0].velocity = Vec3(10, 0, 0);  // 3 + 1 = 4 > 3.5: clamped
  FleshSimulator sim(layer, physics, FleshMotion::Physical);
  sim.step(kOrigin, kOrigin);
  EXPECT_NEAR(sim.primitives()[0].primitive.center.x(), 3.5, 1e-12);
  EXPECT_NEAR(sim.primitives()[0].velocity.x(), -5.0, 1e-12);
}

TEST(FleshMotion, DragScalesTheVelocityEachStep) {
  PhysicsParameters physics;
  physics.gravity = Vec3::Zero();
  physics.drag = 2.0;
  physics.timeStep = 0.1;
  physics.substeps = 2;
  FleshLayer layer = singleFlesh(Vec3(3, 0, 0), {0.0, 1e9});
  layer.primitives[0].velocity = Vec3(1, 0, 0);
  FleshSimulator sim(layer, physics, FleshMotion::Physical);
  sim.step(kOrigin, kOrigin);
  // Two steps: x += 0.1 (v = 1), v = 0.8; x += 0.08, v = 0.64.
  EXPECT_NEAR(sim.primitives()[0].primitive.center.x(), 3.18, 1e-12);
  EXPECT_NEAR(sim.primitives()[0].velocity.x(), 0.64, 1e-12);
}

TEST(FleshMotion, EquilibriumDistanceIsTheRestDistanceCappedAtDMax) {
  FleshLayer layer = singleFlesh(Vec3(0, 0, 0), {0, 10});
  layer.primitives.push_back(layer.primitives[0]);
  layer.primitives.push_back(layer.primitives[0]);
  layer.primitives[1].restPosition = Vec3(1, 0, 0);
  layer.primitives[2].restPosition = Vec3(100, 0, 0);
  layer.primitives.push_back(layer.primitives[0]);
  layer.primitives[3].restPosition = Vec3(0, 0.1, 0);  // a near-duplicate of 0
  const FleshSimulator sim(layer, {}, FleshMotion::Physical);
  const double dMax = maxCoherenceDistance(layer.primitives[0].primitive.potential,
                                           layer.primitives[0].primitive.potential, 0.5);
  ASSERT_GT(dMax, 1.0);
  EXPECT_EQ(sim.equilibriumDistance(0, 1), 1.0);
  EXPECT_EQ(sim.equilibriumDistance(0, 2), dMax);
  EXPECT_EQ(sim.equilibriumDistance(2, 0), dMax);
  EXPECT_EQ(sim.equilibriumDistance(0, 3), 0.0);
  EXPECT_EQ(sim.equilibriumDistance(1, 3), std::sqrt(1.01));
}

TEST(FleshMotion, DampingLetsTheFleshComeToRestAfterTheComponentsStop) {
  const Scene scene = loneSphere();
  FleshSimulator sim(coatAndStrands(scene), PhysicsParameters{}, FleshMotion::Physical);
  double peak = 0.0;
  for (int frame = 1; frame <= 20; ++frame) {
    sim.step(moved(scene.primitives, pathAt(frame - 1)), moved(scene.primitives, pathAt(frame)));
    peak = std::max(peak, sim.kineticEnergy());
  }
  // 300 still frames (3000 time steps), peaks per window of 50 frames.
  const auto still = moved(scene.primitives, pathAt(20));
  std::vector<double> windowPeak(6, 0.0);
  for (int s = 0; s < 300; ++s) {
    sim.step(still, still);
    double& w = windowPeak[static_cast<size_t>(s / 50)];
    w = std::max(w, sim.kineticEnergy());
  }
  ASSERT_GT(peak, 0.0);
  EXPECT_LT(peak, 1e5);  // bounded (without the softened repulsion it reaches 1e24)
  // Damping acts only where a primitive meets its shell, and the coat's rest state is no
  // LJ equilibrium (far pairs attract to d_max), so the decay is not monotone.
  EXPECT_LT(sim.kineticEnergy(), 0.01 * peak);
  EXPECT_LT(windowPeak.back(), 0.05 * windowPeak.front());
  EXPECT_LT(*std::max_element(windowPeak.begin() + 3, windowPeak.end()),
            *std::max_element(windowPeak.begin(), windowPeak.begin() + 3));
  for (double w : windowPeak) EXPECT_LE(w, windowPeak.front());
}

TEST(FleshMotion, FloorKeepsFleshAboveIt) {
  const Scene scene = loneSphere("(0,6,0)");
  FloorPlane floor;
  floor.offset = 1.0;
  PhysicsParameters physics;
  physics.substeps = 2;
  for (FleshMotion motion : {FleshMotion::Geometric, FleshMotion::Physical}) {
    FleshSimulator sim(coatAndStrands(scene), physics, motion, floor);
    bool touched = false;
    for (int frame = 1; frame <= 40; ++frame) {
      const double y0 = -0.25 * std::min(frame - 1, 20), y1 = -0.25 * std::min(frame, 20);
      sim.step(moved(scene.primitives, Vec3(0, y0, 0)), moved(scene.primitives, Vec3(0, y1, 0)));
      for (const FleshPrimitive& f : sim.primitives()) {
        const double h = f.primitive.center.y() - (1.0 + f.isoRadius);
        ASSERT_GE(h, -1e-12) << frame;
        touched = touched || h < 1e-9;
      }
    }
    EXPECT_TRUE(touched);  // the floor did something
  }
}

// The mechanism of 4.19d's suspended hair: with D = -0.1 a primitive reaching its shell
// keeps going outwards (v = +0.1 v) and is only turned back at the next step (D = 0.5).
TEST(FleshMotion, AlternatingDampingContinuesThenReverses) {
  PhysicsParameters physics;
  physics.gravity = Vec3::Zero();
  physics.damping = {-0.1, 0.5};
  physics.drag = 0.0;
  physics.timeStep = 0.1;
  physics.substeps = 1;
  FleshLayer layer = singleFlesh(Vec3(3, 0, 0), {1.5, 3.5});
  layer.primitives[0].velocity = Vec3(10, 0, 0);
  FleshSimulator sim(layer, physics, FleshMotion::Physical);
  const auto& f = sim.primitives()[0];
  sim.step(kOrigin, kOrigin);  // 3 + 1 clamped to 3.5; D = -0.1: v = +1
  EXPECT_NEAR(f.primitive.center.x(), 3.5, 1e-12);
  EXPECT_NEAR(f.velocity.x(), 1.0, 1e-12);
  sim.step(kOrigin, kOrigin);  // 3.5 + 0.1 clamped again; D = 0.5: v = -0.5
  EXPECT_NEAR(f.primitive.center.x(), 3.5, 1e-12);
  EXPECT_NEAR(f.velocity.x(), -0.5, 1e-12);
  sim.step(kOrigin, kOrigin);  // free inside the shell
  EXPECT_NEAR(f.primitive.center.x(), 3.45, 1e-12);
  EXPECT_NEAR(f.velocity.x(), -0.5, 1e-12);
  EXPECT_EQ(sim.stepCount(), 3);
}

// Clay's default bounce: only the velocity along the parent direction is reversed and
// damped at a range limit, so a primitive can slide along its shell (a stretched strand
// swings down); `bounce full` is the printed rule, which stops it dead.
TEST(FleshMotion, RadialBounceKeepsTheTangentialVelocity) {
  for (const bool radial : {true, false}) {
    PhysicsParameters physics;
    physics.gravity = Vec3::Zero();
    physics.damping = {0.5};
    physics.drag = 0.0;
    physics.radialBounce = radial;
    physics.timeStep = 0.1;
    physics.substeps = 1;
    FleshLayer layer = singleFlesh(Vec3(3, 0, 0), {1.5, 3.5});
    layer.primitives[0].velocity = Vec3(10, 4, 0);  // out through R_max, and sideways
    FleshSimulator sim(layer, physics, FleshMotion::Physical);
    sim.step(kOrigin, kOrigin);
    const auto& f = sim.primitives()[0];
    EXPECT_NEAR(f.primitive.center.norm(), 3.5, 1e-12);
    const Vec3 radialDir = f.primitive.center.normalized();
    const Vec3 v0(10, 4, 0);
    const double vr0 = v0.dot(radialDir);
    const Vec3 tangent0 = v0 - vr0 * radialDir;
    const double vr = f.velocity.dot(radialDir);
    const Vec3 tangent = f.velocity - vr * radialDir;
    EXPECT_NEAR(vr, -0.5 * vr0, 1e-12);
    if (radial) {
      EXPECT_NEAR((tangent - tangent0).norm(), 0.0, 1e-12);
    } else {
      EXPECT_NEAR((tangent + 0.5 * tangent0).norm(), 0.0, 1e-12);
    }
  }
}

TEST(FleshMotion, RunsAreBitwiseDeterministic) {
  const Scene scene = loneSphere();
  auto run = [&] {
    PhysicsParameters physics;
    physics.substeps = 2;
    physics.damping = {-0.1, 0.5};
    FleshSimulator sim(coatAndStrands(scene), physics, FleshMotion::Physical, FloorPlane{});
    for (int frame = 1; frame <= 15; ++frame) {
      sim.step(moved(scene.primitives, pathAt(frame - 1)), moved(scene.primitives, pathAt(frame)));
    }
    return sim.primitives();
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].primitive.center, b[i].primitive.center) << i;
    EXPECT_EQ(a[i].velocity, b[i].velocity) << i;
  }
}

TEST(FleshMotion, BadParametersThrow) {
  PhysicsParameters p;
  p.damping.clear();
  EXPECT_THROW(FleshSimulator(FleshLayer{}, p, FleshMotion::Physical), ModelError);
  p = PhysicsParameters{};
  p.ljN = 2;
  EXPECT_THROW(FleshSimulator(FleshLayer{}, p, FleshMotion::Physical), ModelError);
  FleshSimulator sim(singleFlesh(Vec3(3, 0, 0), {1, 4}), {}, FleshMotion::Geometric);
  EXPECT_THROW(sim.step({}, {}), InternalError);
}

}  // namespace
}  // namespace clay::anim
