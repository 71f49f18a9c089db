// SPDX-License-Identifier: Apache-2.0
// The rim blend of `contact ... smooth R` (core/rim_blend.h): the surface's normal is
// continuous across the rims where unblendable components meet (it jumps by the crease's
// angle without it), the contact surface keeps the thesis's F = iso farther than R from
// the rim, and the rest of the field is unchanged.
#include "core/rim_blend.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/field.h"
#include "tests/core/test_support.h"

namespace clay {
namespace {

constexpr double kPi = 3.14159265358979323846;

Scene smoothed(Scene scene, double range) {
  scene.contact.smooth = range;
  return scene;
}

Vec3 numericGradient(const SceneField& f, const Vec3& p, double step) {
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    Vec3 d = Vec3::Zero();
    d[a] = step;
    g[a] = (f.value(p + d) - f.value(p - d)) / (2 * step);
  }
  return g;
}

// Newton steps along the gradient onto F = iso.
Vec3 ontoSurface(const SceneField& f, Vec3 p) {
  for (int i = 0; i < 30; ++i) {
    const Vec3 g = numericGradient(f, p, 1e-8);
    p -= (f.value(p) - f.iso()) * g / g.squaredNorm();
  }
  return p;
}

// The angle in degrees between the surface normals at the surface points nearest to
// p -+ delta m (m a unit vector across the rim, p on the rim).
double normalJump(const SceneField& f, const Vec3& p, const Vec3& m, double delta) {
  const Vec3 a = ontoSurface(f, p - delta * m), b = ontoSurface(f, p + delta * m);
  EXPECT_NEAR(f.value(a), f.iso(), 1e-10);
  EXPECT_NEAR(f.value(b), f.iso(), 1e-10);
  const Vec3 na = numericGradient(f, a, 1e-8).normalized();
  const Vec3 nb = numericGradient(f, b, 1e-8).normalized();
  return std::acos(std::clamp(na.dot(nb), -1.0, 1.0)) * 180 / kPi;
}

// collision-two.model: equal balls of r_iso = 4 sqrt(1 - sqrt(0.5)) at x = -+1.5, so the
// rim is the circle x = 0 of radius rho = sqrt(r_iso² - 1.5²), where the spheres' normals
// make the angle acos((rho² - 1.5²) / r_iso²) = 87.7 degrees.
TEST(RimBlend, TwoBallsRimBecomesTangentContinuous) {
  const Scene scene = test::loadExample("collision-two.model");
  const double rIso = 4 * std::sqrt(1 - std::sqrt(0.5)), rho = std::sqrt(rIso * rIso - 2.25);
  const double crease = std::acos((rho * rho - 2.25) / (rIso * rIso)) * 180 / kPi;
  const SceneField plain(scene), blend(smoothed(scene, 0.3));
  for (double angle : {0.3, 1.4, 2.9, 4.0}) {
    const Vec3 rim(0, rho * std::cos(angle), rho * std::sin(angle));
    // Without the blend the normal jumps by the crease's angle at any distance...
    EXPECT_NEAR(normalJump(plain, rim, Vec3::UnitX(), 1e-4), crease, 0.05);
    EXPECT_NEAR(normalJump(plain, rim, Vec3::UnitX(), 1e-6), crease, 0.05);
    // ... with it the jump vanishes with the distance: the normal is continuous.
    const double wide = normalJump(blend, rim, Vec3::UnitX(), 1e-4);
    const double narrow = normalJump(blend, rim, Vec3::UnitX(), 1e-6);
    EXPECT_LT(wide, 0.2);
    EXPECT_LT(narrow, 0.01);
    EXPECT_LT(narrow, wide / 10);
  }
  EXPECT_NEAR(crease, 87.72, 0.01);
}

TEST(RimBlend, ContactSurfaceAndFarSurfacesAreUnchangedBeyondTheRange) {
  const Scene scene = test::loadExample("collision-two.model");
  const double rIso = 4 * std::sqrt(1 - std::sqrt(0.5)), rho = std::sqrt(rIso * rIso - 2.25);
  const double range = 0.3;
  const SceneField plain(scene), blend(smoothed(scene, range));
  int changedInside = 0, inside = 0;
  for (double r = 0; r < rho; r += 0.01) {
    for (double angle = 0; angle < 2 * kPi; angle += 0.3) {
      // On the contact plane x = 0: F = iso exactly beyond R from the rim (the circle rho).
      const Vec3 p(0, r * std::cos(angle), r * std::sin(angle));
      ASSERT_DOUBLE_EQ(plain.value(p), scene.iso);
      if (rho - r > range) {
        ASSERT_EQ(blend.value(p), scene.iso) << r;
      } else {
        ++inside;
        changedInside += blend.value(p) > scene.iso;
      }
    }
  }
  EXPECT_GT(changedInside, inside / 4);  // the blend does reach into the contact surface
  // On the left sphere, beyond about R from the rim (the blend's reach along the surface
  // is R, measured: bench/rim_angle): the field is untouched; nearer, it is raised.
  int near = 0, raised = 0;
  for (double theta = 0.05; theta < kPi; theta += 0.02) {
    for (double phi = 0; phi < 2 * kPi; phi += 0.4) {
      const Vec3 p = Vec3(-1.5, 0, 0) + rIso * Vec3(std::cos(theta), std::sin(theta) * std::cos(phi),
                                                    std::sin(theta) * std::sin(phi));
      if (p.x() > 0) continue;
      const double fromRim = std::hypot(p.x(), std::hypot(p.y(), p.z()) - rho);
      if (fromRim > 1.2 * range) {
        ASSERT_EQ(blend.value(p), plain.value(p)) << p.transpose();
      } else if (fromRim < 0.5 * range) {
        ++near;
        raised += blend.value(p) > plain.value(p);
      }
    }
  }
  EXPECT_GT(near, 10);
  EXPECT_EQ(raised, near);
}

// Fig 3.16's hinge: the links meet below and above the hinge at creases where the field is
// F_hinge + max(F_left, F_right); the rim is on the plane x = 0 by symmetry.
TEST(RimBlend, SelfCollisionCreaseBecomesTangentContinuous) {
  const Scene scene = test::loadExample("self-collision.model");
  const SceneField plain(scene), blend(smoothed(scene, 0.3));
  int rims = 0;
  for (double z : {-1.0, 0.0, 0.7}) {
    for (double y0 : {-6.0, 6.0}) {
      // The surface point on x = 0 at this z, from outside along y.
      Vec3 p(0, y0, z);
      const double step = y0 > 0 ? -0.01 : 0.01;
      while (plain.value(p) < scene.iso && std::abs(p.y()) <= 6.0) p.y() += step;
      if (std::abs(p.y()) > 6.0) continue;
      ++rims;
      const double crease = normalJump(plain, p, Vec3::UnitX(), 1e-5);
      EXPECT_GT(crease, 10) << p.transpose();
      Vec3 q(0, y0, z);
      while (blend.value(q) < scene.iso) q.y() += step;
      EXPECT_LT(normalJump(blend, q, Vec3::UnitX(), 1e-6), 0.01) << q.transpose();
    }
  }
  EXPECT_GE(rims, 4);
}

// Where a primitive's area of influence ends, its field's second derivative jumps (8 s/R²
// for POV): the blend's range, measured with the tapered gradients, must not carry that
// into the surface. Along this line through a rim of the arm's elbow (at R = 1) the field's
// gradient changed by 0.18 within 2e-5 when the range came from the plain gradients.
TEST(RimBlend, GradientIsContinuousWhereAreasOfInfluenceEnd) {
  const Scene scene = smoothed(test::loadExample("arm.model"), 1.0);
  const SceneField field(scene);
  const Vec3 p(1.93694, 0.808792, -0.668813), m(0.18, -0.96, 0.19);
  Vec3 previous = numericGradient(field, p - 3e-4 * m.normalized(), 1e-8);
  for (double u = -3e-4 + 2e-5; u < 3e-4; u += 2e-5) {
    const Vec3 g = numericGradient(field, p + u * m.normalized(), 1e-8);
    ASSERT_LT((g - previous).norm(), 2e-3) << u;
    previous = g;
  }
  EXPECT_GT(field.sample(p).rimBlend, 0.05);
}

// The range scales with sin(theta): surfaces that face each other across a gap (normals
// opposite) are not joined along the line of their centres.
TEST(RimBlend, FacingSurfacesAcrossAGapStayApart) {
  const Scene scene = test::sceneFromText(R"(iso 0.5
object A
  component ball
    point (-2.2,0,0) POV 4 1
end
object B
  component ball
    point (2.2,0,0) POV 4 1
end
contact max smooth 1
)");
  const SceneField field(scene);
  for (double x = -0.03; x <= 0.03; x += 0.005) {
    EXPECT_LT(field.value(Vec3(x, 0, 0)), scene.iso) << x;
  }
  EXPECT_EQ(field.sample(Vec3(0, 0, 0)).rimBlend, 0.0);
}

// The analytic gradient combineTerms returns with the blend neglects the derivatives of
// |grad F|; SceneField::sample replaces it by the blended field's central difference.
TEST(RimBlend, SampleGradientIsTheBlendedFieldsDerivative) {
  const Scene scene = smoothed(test::loadExample("self-collision.model"), 0.5);
  const SceneField field(scene);
  int blended = 0;
  for (double y = -4; y <= 4; y += 0.05) {
    for (double x = -0.6; x <= 0.6; x += 0.1) {
      const Vec3 p(x + 0.013, y, 0.31);
      const FieldSample s = field.sample(p);
      if (s.rimBlend == 0) continue;
      ++blended;
      const Vec3 fd = numericGradient(field, p, 1e-5);
      ASSERT_NEAR((s.gradient - fd).norm(), 0.0, 1e-6) << p.transpose();
    }
  }
  EXPECT_GT(blended, 20);
}

}  // namespace
}  // namespace clay
