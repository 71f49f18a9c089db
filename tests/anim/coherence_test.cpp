// SPDX-License-Identifier: Apache-2.0
#include "anim/coherence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/check.h"
#include "core/error.h"
#include "core/field.h"
#include "tests/core/test_support.h"

namespace clay::anim {
namespace {

// Translates every primitive so that its reference point becomes positions[i] (world
// units), as a simulation step would place them.
void moveToReferencePoints(std::vector<Primitive>& prims, const std::vector<Vec3>& positions) {
  for (std::size_t i = 0; i < prims.size(); ++i) {
    const Vec3 shift = positions[i] - prims[i].referencePoint();
    prims[i].center += shift;
    prims[i].end += shift;
  }
}

}  // namespace
namespace {

using test::sceneFromText;

// One component "O/c" of POV R=2 s=1 points at the given x positions, iso 0.5: d_max of
// two of them is 4 sqrt(1 - sqrt(1/4)) = 2.828.
Scene lineScene(const std::vector<double>& xs) {
  std::string text = "iso 0.5\nobject O\n  component c\n";
  for (double x : xs) text += "    point (" + std::to_string(x) + ",0,0) POV 2 1\n";
  return sceneFromText(text + "end\n");
}

// |u x v|, without pulling in Eigen/Geometry.
double crossNorm(const Vec3& u, const Vec3& v) {
  return Vec3(u.y() * v.z() - u.z() * v.y(), u.z() * v.x() - u.x() * v.z(),
              u.x() * v.y() - u.y() * v.x())
      .norm();
}

// The lowest field of two lone potentials on a segment of length d, densely sampled.
double sampledMinimum(const Potential& a, const Potential& b, double d) {
  double m = 1e300;
  for (int k = 0; k <= 200000; ++k) {
    const double x = d * k / 200000.0;
    m = std::min(m, a.value(x) + b.value(d - x));
  }
  return m;
}

TEST(Coherence, DMaxOfEqualPovSolvesBothEquations) {
  const Potential p(PotentialKind::Pov, 2.0, 1.0);
  const double iso = 0.5;
  const double d = maxCoherenceDistance(p, p, iso);
  // By symmetry the minimum is midway (the second equation); the field there is iso.
  EXPECT_NEAR(2.0 * p.value(0.5 * d), iso, 1e-6);
  EXPECT_NEAR(p.derivative(0.5 * d) - p.derivative(0.5 * d), 0.0, 1e-12);
  EXPECT_NEAR(d, 4.0 * std::sqrt(1.0 - std::sqrt(0.25)), 1e-6);
  EXPECT_LT(2.0 * p.value(0.5 * d * (1.0 + 1e-4)), iso);
}

TEST(Coherence, DMaxOfUnequalPotentialsTouchesIso) {
  const Potential a(PotentialKind::Pov, 3.0, 1.0);
  const Potential b(PotentialKind::Pov, 2.0, 1.5);
  const double d = maxCoherenceDistance(a, b, 0.5);
  EXPECT_GT(d, 0.0);
  EXPECT_NEAR(sampledMinimum(a, b, d), 0.5, 1e-6);
  EXPECT_GE(sampledMinimum(a, b, d), 0.5 - 1e-9);
  EXPECT_LT(sampledMinimum(a, b, d * (1.0 + 1e-4)), 0.5);
  EXPECT_NEAR(maxCoherenceDistance(b, a, 0.5), d, 1e-9);
}

TEST(Coherence, DMaxIsZeroWhenStrengthsCannotReachIso) {
  const Potential p(PotentialKind::Pov, 1.0, 0.2);
  EXPECT_EQ(maxCoherenceDistance(p, p, 0.5), 0.0);
}

TEST(Coherence, FirmnessRangeClosedForm) {
  DistanceRange r = firmnessRange(2.0, 3.0, {0.9, 0.8});
  EXPECT_NEAR(r.rMin, 1.8, 1e-15);
  EXPECT_NEAR(r.rMax, 3.0 + 0.8 * (2.0 - 3.0), 1e-15);
  r = firmnessRange(2.0, 3.0, {0.0, 0.0});
  EXPECT_EQ(r.rMin, 0.0);
  EXPECT_EQ(r.rMax, 3.0);
  r = firmnessRange(2.0, 3.0, {1.0, 1.0});
  EXPECT_EQ(r.rMin, 2.0);
  EXPECT_EQ(r.rMax, 2.0);
  r = firmnessRange(3.5, 3.0, {0.9, 0.8});  // a rest pose beyond d_max still holds
  EXPECT_EQ(r.rMax, 3.5);
}

TEST(Coherence, PushAndPullLandOnTheShellAlongTheThesisRays) {
  const DistanceRange range{1.8, 2.2};
  const Vec3 pm0(0, 0, 0), pf0(2, 0, 0);
  // Pull: moving away (P_f0P_m0 . M > 0) beyond R_max; along P_f0 -> P_m1.
  const Vec3 away(-1, 0.5, 0);
  FollowResult r = followMotion(pm0, away, pf0, range);
  EXPECT_EQ(r.action, FollowAction::Pull);
  EXPECT_NEAR((r.position - away).norm(), 2.2, 1e-9);
  const Vec3 ray = (away - pf0).normalized();
  EXPECT_NEAR(crossNorm(r.position - pf0, ray), 0.0, 1e-12);
  EXPECT_GT((r.position - pf0).dot(ray), 0.0);
  // Push: moving towards it (P_f0P_m0 . M < 0) within R_min; along P_m0 -> P_f0 (+x).
  const Vec3 toward(0.5, 0.3, 0);
  r = followMotion(pm0, toward, pf0, range);
  EXPECT_EQ(r.action, FollowAction::Push);
  EXPECT_NEAR((r.position - toward).norm(), 1.8, 1e-9);
  EXPECT_NEAR(r.position.y(), 0.0, 1e-15);
  EXPECT_NEAR(r.position.z(), 0.0, 1e-15);
  EXPECT_GT(r.position.x(), 2.0);
  // Inside the range: no action.
  r = followMotion(pm0, Vec3(0.1, 0.1, 0), pf0, range);
  EXPECT_EQ(r.action, FollowAction::None);
  EXPECT_EQ(r.position, pf0);
}

TEST(Coherence, ChainNetworkFollowsScriptOrder) {
  const Scene s = lineScene({0, 1, 2, 3});
  const CoherenceNetwork net(s, AnimParameters{}, {});
  ASSERT_EQ(net.connections().size(), 3u);
  for (std::uint32_t k = 0; k < 3; ++k) {
    const Connection& c = net.connections()[k];
    EXPECT_EQ(c.a, k);
    EXPECT_EQ(c.b, k + 1);
    EXPECT_FALSE(c.betweenComponents);
    EXPECT_NEAR(c.dInit, 1.0, 1e-12);
    EXPECT_NEAR(c.dMax, 4.0 * std::sqrt(0.5), 1e-6);
    EXPECT_EQ(c.firmness, (Firmness{0.9, 0.8}));
    EXPECT_NEAR(c.range.rMin, 0.9, 1e-12);
    EXPECT_NEAR(c.range.rMax, c.dMax + 0.8 * (1.0 - c.dMax), 1e-12);
  }
  EXPECT_TRUE(net.warnings().empty());
}

TEST(Coherence, ExplicitConnectsAddOverrideAndSkipRepeats) {
  const Scene s = lineScene({0, 1, 2, 3});
  std::vector<ConnectDef> defs(4);
  defs[0] = {0, 0, 0, 3, Firmness{0.5, 0.5}, {}};  // new
  defs[1] = {0, 1, 0, 0, Firmness{0.3, 0.4}, {}};  // repeats chain 0-1: new firmness
  defs[2] = {0, 3, 0, 0, Firmness{0.2, 0.1}, {}};  // repeats the first: last firmness wins
  defs[3] = {0, 2, 0, 2, std::nullopt, {}};        // self pair: skipped
  const CoherenceNetwork net(s, AnimParameters{}, defs);
  ASSERT_EQ(net.connections().size(), 4u);
  const Connection& c = net.connections()[3];
  EXPECT_EQ(c.a, 0u);
  EXPECT_EQ(c.b, 3u);
  EXPECT_EQ(c.firmness, (Firmness{0.2, 0.1}));
  EXPECT_NEAR(c.dInit, 3.0, 1e-12);
  EXPECT_NEAR(c.range.rMin, 0.6, 1e-12);
  EXPECT_EQ(net.connections()[0].firmness, (Firmness{0.3, 0.4}));
  EXPECT_NEAR(net.connections()[0].range.rMin, 0.3, 1e-12);
  defs.push_back({0, 4, 0, 0, std::nullopt, {}});
  EXPECT_THROW(CoherenceNetwork(s, AnimParameters{}, defs), ModelError);
}

TEST(Coherence, NeighboursNetworkAndItsChainFallback) {
  AnimParameters params;
  params.network = NetworkKind::Neighbours;
  const CoherenceNetwork net(lineScene({0, 1, 2}), params, {});
  ASSERT_EQ(net.connections().size(), 3u);  // every pair within d_max = 2.83
  EXPECT_EQ(net.connections()[1].a, 0u);
  EXPECT_EQ(net.connections()[1].b, 2u);
  EXPECT_TRUE(net.warnings().empty());

  // x = 10 is beyond every d_max: the chain edge 2-3 joins it (and is warned about).
  const CoherenceNetwork far(lineScene({0, 1, 2, 10}), params, {});
  ASSERT_EQ(far.connections().size(), 4u);
  EXPECT_EQ(far.connections()[3].a, 2u);
  EXPECT_EQ(far.connections()[3].b, 3u);
  ASSERT_EQ(far.warnings().size(), 1u);
  EXPECT_NE(far.warnings()[0].find("O/c primitive 2 - O/c primitive 3: rest distance 8 exceeds "
                                   "the maximum coherence distance 2.828"),
            std::string::npos)
      << far.warnings()[0];
}

TEST(Coherence, NoneNetworkWarnsWhenDisconnected) {
  AnimParameters params;
  params.componentNetwork = {{0, NetworkKind::Chain}, {0, NetworkKind::None}};  // last wins
  const CoherenceNetwork net(lineScene({0, 1, 2}), params, {{0, 0, 0, 1, std::nullopt, {}}});
  ASSERT_EQ(net.connections().size(), 1u);
  ASSERT_EQ(net.warnings().size(), 1u);
  EXPECT_NE(net.warnings()[0].find("O/c"), std::string::npos);
  EXPECT_NE(net.warnings()[0].find("2 unconnected groups"), std::string::npos);
}

const char* kBodyLeg = R"(iso 0.5
object O
  component body
    point (0,0,0) POV 2 1
    point (0,1,0) POV 2 1
  component leg
    point (0,-3,0) POV 2 1
    point (0,-1,0) POV 2 1
    point (0,-2,0) POV 2 1
  joint body attachedto leg (0,0,0)
  anchor body (0,0,0)
end)";

TEST(Coherence, AdjacentComponentsJoinTheirClosestPair) {
  const Scene s = sceneFromText(kBodyLeg);
  const int leg = s.findComponent("O/leg");
  ASSERT_EQ(leg, 1);
  AnimParameters params;
  params.componentFirmness = {{leg, Firmness{0.5, 0.4}}};
  const CoherenceNetwork net(s, params, {});
  ASSERT_EQ(net.connections().size(), 4u);  // body 0-1, leg 2-3, 3-4, then the edge
  const Connection& c = net.connections()[3];
  EXPECT_EQ(c.a, 0u);  // body (0,0,0)
  EXPECT_EQ(c.b, 3u);  // leg (0,-1,0)
  EXPECT_TRUE(c.betweenComponents);
  EXPECT_NEAR(c.dInit, 1.0, 1e-12);
  EXPECT_NEAR(c.firmness.fMin, 0.7, 1e-12);
  EXPECT_NEAR(c.firmness.fMax, 0.6, 1e-12);
  EXPECT_EQ(net.connections()[1].firmness, (Firmness{0.5, 0.4}));

  params.connectAdjacent = false;
  EXPECT_EQ(CoherenceNetwork(s, params, {}).connections().size(), 3u);
  // An explicit connect between the two components replaces the closest pair.
  params.connectAdjacent = true;
  const CoherenceNetwork ex(s, params, {{0, 1, 1, 2, std::nullopt, {}}});
  ASSERT_EQ(ex.connections().size(), 4u);
  EXPECT_EQ(ex.connections()[3].a, 1u);
  EXPECT_EQ(ex.connections()[3].b, 4u);
}

TEST(Coherence, FarMoveDragsTheChainAndKeepsItBlended) {
  Scene s = lineScene({0, 1, 2, 3, 4, 5});
  const CoherenceNetwork net(s, AnimParameters{}, {});
  std::vector<Vec3> pos = referencePoints(s.primitives);
  const PropagationReport r = net.propagate(pos, 0, Vec3(-10, 3, 0));  // ~3.7 d_max
  EXPECT_EQ(r.moved, 6);
  EXPECT_EQ(r.breached, 0);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(pos[0], Vec3(-10, 3, 0));
  EXPECT_THROW(net.propagate(pos, 6, Vec3::Zero()), InternalError);
  moveToReferencePoints(s.primitives, pos);
  const SceneField field(s);
  for (const Connection& c : net.connections()) {
    const double d = (pos[c.a] - pos[c.b]).norm();
    EXPECT_GE(d, c.range.rMin - 1e-9);
    EXPECT_LE(d, c.range.rMax + 1e-9);
    for (int k = 0; k <= 100; ++k) {
      const Vec3 p = pos[c.a] + (pos[c.b] - pos[c.a]) * (k / 100.0);
      EXPECT_GE(field.value(p), s.iso) << c.a << "-" << c.b << " at " << k;
    }
  }
}

// A regular hexagon of side 1 joined in a ring (explicit connects, no automatic network).
struct Ring {
  Scene scene;
  std::vector<ConnectDef> defs;
  AnimParameters params;
  Ring() {
    std::string text = "iso 0.5\nobject O\n  component c\n";
    for (int k = 0; k < 6; ++k) {
      const double a = k * std::acos(-1.0) / 3.0;
      text += "    point (" + std::to_string(std::cos(a)) + "," + std::to_string(std::sin(a)) +
              ",0) POV 2 1\n";
      defs.push_back({0, k, 0, (k + 1) % 6, std::nullopt, {}});
    }
    scene = sceneFromText(text + "end\n");
    params.network = NetworkKind::None;
  }
};

TEST(Coherence, CycleCanStayBreachedUntilIterated) {
  Ring ring;
  const CoherenceNetwork plain(ring.scene, ring.params, ring.defs);
  const std::vector<Vec3> rest = referencePoints(ring.scene.primitives);
  std::vector<Vec3> pos = rest;
  const PropagationReport r = plain.propagate(pos, 0, Vec3(6, 0, 0));
  EXPECT_EQ(r.breached, plain.breachedCount(pos));
  EXPECT_GE(r.breached, 1);
  EXPECT_EQ(r.iterations, 0);
  // The BFS tree from 0 is every ring edge but 3-4: those all hold.
  for (std::size_t k = 0; k < 6; ++k) {
    const Connection& c = plain.connections()[k];
    const bool holds = c.range.contains((pos[c.a] - pos[c.b]).norm());
    if (k == 3)
      EXPECT_FALSE(holds);
    else
      EXPECT_TRUE(holds) << k;
  }

  ring.params.iterations = 50;
  const CoherenceNetwork iterated(ring.scene, ring.params, ring.defs);
  std::vector<Vec3> pos2 = rest;
  const PropagationReport r2 = iterated.propagate(pos2, 0, Vec3(6, 0, 0));
  EXPECT_EQ(r2.breached, iterated.breachedCount(pos2));
  EXPECT_EQ(r2.breached, 0);
  EXPECT_GE(r2.iterations, 1);
  EXPECT_LE(r2.iterations, 50);
  EXPECT_EQ(pos2[0], rest[0] + Vec3(6, 0, 0));  // the driven primitive is never moved back

  // Determinism: the same input gives bitwise equal positions.
  std::vector<Vec3> pos3 = rest;
  const PropagationReport r3 = iterated.propagate(pos3, 0, Vec3(6, 0, 0));
  EXPECT_EQ(r3.iterations, r2.iterations);
  for (std::size_t i = 0; i < pos2.size(); ++i)
    EXPECT_EQ(std::memcmp(pos2[i].data(), pos3[i].data(), sizeof(double) * 3), 0) << i;
}

TEST(Coherence, TripodLegPullsTheJointThenTheOtherLegs) {
  // Fig 3.32: one joint primitive with three two-primitive legs.
  Scene s = sceneFromText(R"(iso 0.5
object Tripod
  component trunkhead
    point (0,0,0) POV 3 1
  component leg1
    point (0,-1.5,0) POV 2 1
    point (0,-3,0) POV 2 1
  component leg2
    point (0,-1.5,0) POV 2 1
    point (0,-3,0) POV 2 1
  component leg3
    point (0,-1.5,0) POV 2 1
    point (0,-3,0) POV 2 1
  joint trunkhead attachedto leg1 (-1.5,0,0)
  joint trunkhead attachedto leg2 (1.5,0,0)
  joint trunkhead attachedto leg3 (0,0,-1.5)
  anchor trunkhead (0,0,0)
end)");
  ASSERT_EQ(s.primitives.size(), 7u);
  const CoherenceNetwork net(s, AnimParameters{}, {});
  ASSERT_EQ(net.connections().size(), 6u);  // three chains and three joint edges
  EXPECT_TRUE(net.warnings().empty()) << net.warnings()[0];
  std::vector<Vec3> pos = referencePoints(s.primitives);
  const std::vector<Vec3> rest = pos;
  const PropagationReport r = net.propagate(pos, 1, Vec3(6, 12, 0));  // leg1's top
  EXPECT_EQ(r.moved, 7);
  EXPECT_EQ(r.breached, 0);                  // the network is a tree
  EXPECT_GT(pos[0].y(), rest[0].y() + 1.0);  // the joint followed
  EXPECT_GT(pos[0].x(), rest[0].x());
  for (std::uint32_t i = 3; i < 7; ++i)  // and then the other legs, up and right
    EXPECT_GT(pos[i].y(), rest[i].y() + 1.0) << i;
}

TEST(Coherence, LooseComponentStretchesMoreThanFirm) {
  const Scene s = lineScene({0, 1, 2, 3, 4});
  auto length = [&](Firmness f, double* rMax) {
    AnimParameters p;
    p.firmness = f;
    const CoherenceNetwork net(s, p, {});
    std::vector<Vec3> pos = referencePoints(s.primitives);
    net.propagate(pos, 4, Vec3(10, 0, 0));
    *rMax = net.connections()[0].range.rMax;
    return (pos[4] - pos[0]).norm();
  };
  double firmR = 0.0, looseR = 0.0;
  const double firm = length({0.9, 0.9}, &firmR);
  const double loose = length({0.9, 0.2}, &looseR);
  EXPECT_NEAR(firm, 4.0 * firmR, 1e-9);  // a collinear pull leaves every link at R_max
  EXPECT_NEAR(loose, 4.0 * looseR, 1e-9);
  EXPECT_GT(loose, 1.5 * firm);
}

TEST(Coherence, WarnsAboutAnInitialConnectionBeyondDMax) {
  const Scene s = lineScene({0, 5});
  const CoherenceNetwork net(s, AnimParameters{}, {});
  ASSERT_EQ(net.warnings().size(), 1u);
  EXPECT_EQ(net.warnings()[0],
            "O/c primitive 0 - O/c primitive 1: rest distance 5 exceeds the maximum coherence "
            "distance 2.828");
  std::vector<Vec3> pos = referencePoints(s.primitives);
  EXPECT_EQ(net.breachedCount(pos), 0);  // the rest pose still holds
}

TEST(Coherence, FloorLiftsExactlyToIsoRadius) {
  std::vector<Vec3> pos = {Vec3(0, 0.2, 0), Vec3(1, 3, 0), Vec3(2, -4, 1)};
  const std::vector<double> r = {0.5, 0.5, 0.0};
  EXPECT_EQ(applyFloor(pos, r, FloorPlane{}), 2);
  EXPECT_EQ(pos[0], Vec3(0, 0.5, 0));
  EXPECT_EQ(pos[1], Vec3(1, 3, 0));
  EXPECT_EQ(pos[2], Vec3(2, 0, 1));

  FloorPlane tilted{Vec3(0, 1, 1).normalized(), 1.0};
  std::vector<Vec3> q = {Vec3(0, 0, 0), Vec3(0, 5, 5)};
  EXPECT_EQ(applyFloor(q, {0.5, 0.5}, tilted), 1);
  EXPECT_NEAR(tilted.normal.dot(q[0]), 1.5, 1e-12);
  EXPECT_NEAR(crossNorm(q[0], tilted.normal), 0.0, 1e-12);  // moved along the normal
  EXPECT_EQ(q[1], Vec3(0, 5, 5));

  const Potential pov(PotentialKind::Pov, 2.0, 1.0);
  const auto radii =
      isoRadii({Primitive::point(Vec3::Zero(), pov),
                Primitive::point(Vec3::Zero(), Potential(PotentialKind::Pov, 2, 0.3))},
               0.5);
  EXPECT_NEAR(radii[0], 2.0 * std::sqrt(1.0 - std::sqrt(0.5)), 1e-12);
  EXPECT_EQ(radii[1], 0.0);
}

TEST(Coherence, SegmentsMeasureFromTheirMidpoint) {
  const Potential p(PotentialKind::Pov, 1.0, 1.0);
  std::vector<Primitive> prims = {Primitive::segment(Vec3(0, 0, 0), Vec3(2, 0, 0), p),
                                  Primitive::point(Vec3(1, 1, 1), p)};
  EXPECT_EQ(prims[0].referencePoint(), Vec3(1, 0, 0));
  moveToReferencePoints(prims, {Vec3(1, 5, 0), Vec3(0, 0, 0)});
  EXPECT_EQ(prims[0].center, Vec3(0, 5, 0));
  EXPECT_EQ(prims[0].end, Vec3(2, 5, 0));
  EXPECT_EQ(prims[1].center, Vec3(0, 0, 0));
}

}  // namespace
}  // namespace clay::anim
