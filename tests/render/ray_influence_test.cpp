// SPDX-License-Identifier: Apache-2.0
// A primitive along a ray (render/ray_influence.h): the influence interval against the
// distance to the generator, the field polynomial against the potential, and the field
// bound never below the field it bounds.
#include "render/ray_influence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace clay::render {
namespace {

RayPrimitive rayPrimitive(const Vec3& a, const Vec3& b, const Potential& potential) {
  return RayPrimitive(a == b ? Primitive::point(a, potential) : Primitive::segment(a, b, potential),
                      0);
}

double distanceToGenerator(const RayPrimitive& p, const Vec3& x) {
  if (p.length2 == 0) return (x - p.a).norm();
  const double lambda = std::clamp((x - p.a).dot(p.d) / p.length2, 0.0, 1.0);
  return (x - (p.a + lambda * p.d)).norm();
}

class RandomRays : public ::testing::TestWithParam<int> {};

TEST_P(RandomRays, IntervalPolynomialAndBoundAgreeWithThePotential) {
  std::mt19937 rng{static_cast<unsigned>(GetParam())};
  std::uniform_real_distribution<double> u(-2, 2);
  const bool segment = GetParam() % 2 == 1;
  const PotentialKind kind = GetParam() % 4 < 2 ? PotentialKind::Pov : PotentialKind::Wyvill;
  const double strength = GetParam() % 3 == 0 ? -0.7 : 1.3;
  const Potential potential(kind, 1.5, strength);
  const Vec3 a(u(rng), u(rng), u(rng));
  const RayPrimitive p =
      rayPrimitive(a, segment ? Vec3(a + Vec3(u(rng), u(rng), u(rng))) : a, potential);
  int inside = 0;
  for (int i = 0; i < 200; ++i) {
    Ray ray;
    ray.origin = Vec3(u(rng), u(rng), u(rng)) * 3;
    ray.direction =
        Vec3(a + 0.3 * Vec3(u(rng), u(rng), u(rng)) - ray.origin) * (0.5 + u(rng) * u(rng));
    double t0, t1;
    const bool holds = influenceInterval(p, ray, t0, t1);
    // Sample the ray: inside the area exactly on [t0, t1].
    for (int k = 0; k <= 100; ++k) {
      const double t = -1 + 4.0 * k / 100;
      const double r = distanceToGenerator(p, ray.origin + t * ray.direction);
      const bool in = holds && t > t0 + 1e-9 && t < t1 - 1e-9;
      if (in) {
        ++inside;
        EXPECT_LT(r, potential.radius() + 1e-9);
      } else if (!(holds && t >= t0 - 1e-9 && t <= t1 + 1e-9)) {
        EXPECT_GE(r, potential.radius() - 1e-9);
      }
    }
    if (!holds) continue;
    const RayInfluence in = boundedInfluence(p, ray, 0, t0, t1);
    // A piece of the interval, with the polynomial taken at its middle.
    const double ta = t0 + 0.3 * (t1 - t0), tb = t0 + 0.5 * (t1 - t0), tm = 0.5 * (ta + tb);
    const double bound = fieldBound(in, p, ta, tb);
    for (int k = 0; k <= 20; ++k) {
      const double t = ta + (tb - ta) * k / 20;
      const double f = potential.value(distanceToGenerator(p, ray.origin + t * ray.direction));
      EXPECT_LE(f, bound + 1e-12) << "ray " << i;
      // The polynomial holds while the closest generator point stays in one regime;
      // compare at the middle, where it was expanded.
      if (k == 10) {
        EXPECT_NEAR(primitivePolynomial(p, ray, tm)(t - tm), f, 1e-9) << "ray " << i;
      }
    }
  }
  EXPECT_GT(inside, 100);
}

INSTANTIATE_TEST_SUITE_P(PointsAndSegments, RandomRays, ::testing::Range(1, 9));

}  // namespace
}  // namespace clay::render
