// SPDX-License-Identifier: Apache-2.0
#include "core/scene_motion.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "tests/core/test_support.h"

namespace clay {
namespace {

const Potential kPot(PotentialKind::Pov, 1.0, 1.0);

Vec3 rotateZ(const Vec3& p, double angle) {
  return {std::cos(angle) * p.x() - std::sin(angle) * p.y(),
          std::sin(angle) * p.x() + std::cos(angle) * p.y(), p.z()};
}

// A two-link arm (shoulder at the origin, elbow bent) turned about z by `angle`.
Scene arm(double angle) {
  const Vec3 shoulder(0, 0, 0), elbow(rotateZ({1.2, 0.1, 0.0}, angle)),
      hand(rotateZ({1.9, 0.8, 0.3}, angle));
  return test::assembleScene(
      {{Primitive::segment(shoulder, elbow, kPot), Primitive::segment(elbow, hand, kPot)}});
}

TEST(SceneMotion, ATranslatingBallMovesAtItsStepTimesTheFrameRate) {
  const Vec3 c(0.3, -0.2, 0.1), step(0.01, -0.02, 0.005);
  const Scene before = test::assembleScene({{Primitive::point(c - step, kPot)}});
  const Scene now = test::assembleScene({{Primitive::point(c, kPot)}});
  const Scene after = test::assembleScene({{Primitive::point(c + step, kPot)}});
  const SceneMotion m = estimateMotion(&before, now, &after, 24.0);
  ASSERT_TRUE(m.moving());
  for (const Vec3& p : {c, Vec3(c + Vec3(0.5, 0.1, -0.3)), Vec3(-4, 2, 7)}) {
    EXPECT_LT((m.velocity(0, 0, p) - 24.0 * step).norm(), 1e-12) << p.transpose();
  }
}

TEST(SceneMotion, OneSidedAtTheEndsOfASequence) {
  const Vec3 c(1, 2, 3), step(0.1, 0, 0);
  const Scene now = test::assembleScene({{Primitive::point(c, kPot)}});
  const Scene after = test::assembleScene({{Primitive::point(c + step, kPot)}});
  const SceneMotion first = estimateMotion(nullptr, now, &after, 30.0);
  EXPECT_LT((first.velocity(0, 0, c) - 30.0 * step).norm(), 1e-12);
  const SceneMotion still = estimateMotion(nullptr, now, nullptr, 30.0);
  EXPECT_FALSE(still.moving());
}

TEST(SceneMotion, ARotatingArmMovesAtOmegaCrossREverywhereInIt) {
  // Frames at -theta, 0, +theta: the central difference of a rotation at omega = theta fps
  // is omega sin(theta)/theta × r, exactly, at every point (not only at primitives).
  const double theta = 0.02, fps = 25.0;
  const Scene before = arm(-theta), now = arm(0.0), after = arm(theta);
  const SceneMotion m = estimateMotion(&before, now, &after, fps);
  const Vec3 omega(0, 0, fps * std::sin(theta));
  for (const Vec3& p : {Vec3(0.6, 0.05, 0), Vec3(1.5, 0.4, 0.1), Vec3(2.2, 1.1, 0.6),
                        Vec3(-0.3, 0.4, 0.2)}) {
    for (std::uint32_t i = 0; i < 2; ++i) {
      EXPECT_LT((m.velocity(0, i, p) - omega.cross(p)).norm(), 1e-9 * omega.norm())
          << "primitive " << i << " at " << p.transpose();
    }
  }
}

TEST(SceneMotion, PrimitivesMovingEachTheirOwnWayHaveNoRigidPart) {
  // Two balls moving apart (a blob's primitives): no rotation explains that, so each
  // primitive's velocity is its own finite difference and constant around it.
  const Vec3 a(0, 0, 0), b(1, 0, 0), d(0.05, 0.02, 0);
  const auto scene = [&](double t) {
    return test::assembleScene(
        {{Primitive::point(a - t * d, kPot), Primitive::point(b + t * d, kPot)}});
  };
  const Scene before = scene(-1), now = scene(0), after = scene(1);
  const SceneMotion m = estimateMotion(&before, now, &after, 24.0);
  EXPECT_TRUE(m.linear[0].isZero(0.0));
  EXPECT_LT((m.velocity(0, 0, {3, 3, 3}) + 24.0 * d).norm(), 1e-12);
  EXPECT_LT((m.velocity(0, 1, {-3, 3, 3}) - 24.0 * d).norm(), 1e-12);
}

TEST(SceneMotion, AComponentThatAppearsIsTreatedAsStillOnThatSide) {
  const Vec3 c(0, 0, 0), step(0, 0.1, 0);
  const Scene before = test::assembleScene({{Primitive::point(c, kPot)}});
  const Scene now = test::assembleScene(
      {{Primitive::point(c, kPot)}, {Primitive::point(Vec3(2, 0, 0), kPot)}});
  const Scene after = test::assembleScene(
      {{Primitive::point(c + step, kPot)}, {Primitive::point(Vec3(2, 0, 0) + step, kPot)}});
  const SceneMotion m = estimateMotion(&before, now, &after, 10.0);
  // Component 0 has both neighbours: central difference. Component 1 only the next frame.
  EXPECT_LT((m.velocity(0, 0, c) - 10.0 * step / 2.0).norm(), 1e-12);
  EXPECT_LT((m.velocity(1, 1, Vec3(2, 0, 0)) - 10.0 * step).norm(), 1e-12);
}

}  // namespace
}  // namespace clay
