// SPDX-License-Identifier: Apache-2.0
#include "core/field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/core/reference_field.h"
#include "tests/core/test_support.h"

namespace clay {
namespace {

const char* kExamples[] = {"dancer.model",
                           "collision-two.model",
                           "collision-three.model",
                           "collision-four.model",
                           "self-collision.model",
                           "hip-legs.model",
                           "hip-legs-blend-all.model",
                           "two-objects-self-collision.model",
                           "two-objects-blend-all.model",
                           "arm.model",
                           "arm-blend-all.model",
                           "segments.model"};

std::vector<Vec3> randomPoints(const Aabb& box, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) {
      p[a] = std::uniform_real_distribution<double>(box.min[a] - 0.5, box.max[a] + 0.5)(rng);
    }
    pts.push_back(p);
  }
  return pts;
}

class FieldOnExample : public ::testing::TestWithParam<const char*> {};

TEST_P(FieldOnExample, AgreesWithTheFormalDefinitionEvaluatedPlainly) {
  Scene scene = test::loadExample(GetParam());
  for (auto contact : {ContactRule::Sum, ContactRule::Max, ContactRule::Overlap}) {
    scene.contact.rule = contact;
    for (auto rule : {BlendingRule::Conditional, BlendingRule::Naive}) {
      const SceneField field(scene, {rule});
      for (const Vec3& p : randomPoints(scene.influenceBounds(), 20000, 1)) {
        const FieldSample got = field.sample(p);
        const FieldSample want = test::referenceSample(scene, p, rule, contact);
        ASSERT_EQ(got.component, want.component) << p.transpose();
        ASSERT_NEAR(got.value, want.value, 1e-12 * (1 + std::abs(want.value))) << p.transpose();
        ASSERT_NEAR((got.gradient - want.gradient).norm(), 0.0, 1e-11) << p.transpose();
        ASSERT_EQ(field.value(p), got.value);
      }
    }
  }
}

TEST_P(FieldOnExample, GradientMatchesFiniteDifferences) {
  const Scene scene = test::loadExample(GetParam());
  const SceneField field(scene);
  const double h = 1e-6;
  int compared = 0;
  for (const Vec3& p : randomPoints(scene.influenceBounds(), 4000, 2)) {
    const FieldSample s = field.sample(p);
    if (s.component < 0) continue;
    Vec3 fd, fdHalf;
    bool smooth = true;
    for (int a = 0; a < 3 && smooth; ++a) {
      Vec3 d = Vec3::Zero();
      d[a] = h;
      const FieldSample plus = field.sample(p + d), minus = field.sample(p - d);
      const FieldSample plus2 = field.sample(p + d / 2), minus2 = field.sample(p - d / 2);
      // Skip points next to a seam of the piecewise definition (a different winner, or a
      // term switching on or off): one-sided differences disagree there.
      smooth = plus.component == s.component && minus.component == s.component;
      fd[a] = (plus.value - minus.value) / (2 * h);
      fdHalf[a] = (plus2.value - minus2.value) / h;
    }
    if (!smooth || (fd - fdHalf).norm() > 1e-6 * (1 + fd.norm())) continue;
    ++compared;
    ASSERT_NEAR((s.gradient - fd).norm(), 0.0, 1e-6 * (1 + fd.norm())) << p.transpose();
  }
  EXPECT_GT(compared, 100);
}

INSTANTIATE_TEST_SUITE_P(Examples, FieldOnExample, ::testing::ValuesIn(kExamples),
                         [](const auto& testInfo) {
                           std::string n = testInfo.param;
                           for (char& c : n) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

TEST(Field, ZeroAndNoComponentOutsideEveryInfluence) {
  const Scene scene = test::loadExample("collision-two.model");
  const SceneField field(scene);
  const FieldSample s = field.sample(Vec3(0, 10, 0));
  EXPECT_EQ(s.value, 0.0);
  EXPECT_EQ(s.component, -1);
  EXPECT_EQ(s.gradient, Vec3::Zero());
}

TEST(Field, TwoEqualCollidingPrimitivesMeetOnTheirBisectorPlane) {
  // Fig 3.11/3.12: two one-primitive objects centred at x = -1.5 and x = 1.5.
  const Scene scene = test::loadExample("collision-two.model");
  const SceneField field(scene);
  const int left = scene.findComponent("Left/ball"), right = scene.findComponent("Right/ball");
  const double iso = scene.iso;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  int contact = 0;
  for (int i = 0; i < 50000; ++i) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const double f1 = scene.primitives[0].value(p), f2 = scene.primitives[1].value(p);
    const FieldSample s = field.sample(p);
    // Nowhere interpenetrate: each side of the plane belongs to its own object.
    if (s.component == left) {
      ASSERT_LE(p.x(), 0.0) << p.transpose();
    }
    if (s.component == right) {
      ASSERT_GE(p.x(), 0.0) << p.transpose();
    }
    // No bulge and no gap: the isovolume is the union of the two undeformed ones.
    ASSERT_EQ(s.value >= iso, f1 >= iso || f2 >= iso) << p.transpose();
    // Inside the lens where both exceed Iso, the deformed field is F1 - F2 + Iso.
    if (f1 >= iso && f2 >= iso) {
      ASSERT_NEAR(s.value, std::max(f1, f2) - std::min(f1, f2) + iso, 1e-12);
    }
    // On the bisector plane itself, inside the lens, the field is exactly Iso: the
    // contact surface F1 = F2.
    const Vec3 q(0.0, p.y(), p.z());
    const double g1 = scene.primitives[0].value(q);
    if (g1 >= iso) {
      ASSERT_NEAR(field.value(q), iso, 1e-12);
      ++contact;
    }
  }
  EXPECT_GT(contact, 1000);
}

TEST(Field, ThreeObjectsSubtractBothCollisionTerms) {
  const Scene scene = test::loadExample("collision-three.model");
  const SceneField field(scene);
  // Near the centre all three exceed Iso; the winner (nearest centre) gets
  // F1 - F2 - F3 + Iso (3.3.3, three objects).
  const Vec3 p(0.0, 0.3, 0.1);
  double f[3];
  for (int i = 0; i < 3; ++i) {
    f[i] = scene.primitives[static_cast<size_t>(i)].value(p);
    ASSERT_GE(f[i], scene.iso);
  }
  const FieldSample s = field.sample(p);
  EXPECT_EQ(s.component, scene.findComponent("A/ball"));
  EXPECT_NEAR(s.value, f[0] - f[1] - f[2] + scene.iso, 1e-12);
}

TEST(Field, ThreeObjectSceneHasItsThreefoldSymmetry) {
  const Scene scene = test::loadExample("collision-three.model");
  const SceneField field(scene);
  const Mat4 turn = rotationZ(120);
  for (const Vec3& p : randomPoints(scene.influenceBounds(), 5000, 4)) {
    EXPECT_NEAR(field.value(p), field.value(transformPoint(p, turn)), 1e-5);
  }
}

TEST(Field, EverythingBlendingIsThePlainBlobSum) {
  // With `blendable all` no component has an unblendable one: the ABC field reduces to
  // the summation blending of chapter 2 wherever some component's field is positive.
  const Scene scene = test::loadExample("hip-legs-blend-all.model");
  const SceneField field(scene);
  for (const Vec3& p : randomPoints(scene.influenceBounds(), 20000, 5)) {
    double sum = 0.0;
    for (const auto& prim : scene.primitives) sum += prim.value(p);
    ASSERT_NEAR(field.value(p), sum, 1e-12) << p.transpose();
  }
}

TEST(Field, DefaultBlendingKeepsTheLegsApart) {
  // Fig 3.20: between the legs the blend-all model is solid, the default one has the
  // contact surface x = 0 (field exactly Iso on it where both legs exceed Iso).
  const Scene apart = test::loadExample("hip-legs.model");
  const Scene merged = test::loadExample("hip-legs-blend-all.model");
  const Vec3 p(0.0, -5.0, 0.0);
  EXPECT_NEAR(SceneField(apart).value(p), apart.iso, 1e-12);
  EXPECT_GT(SceneField(merged).value(p), 2 * merged.iso);
}

// The largest field difference across a surface crossing between grid neighbours on the
// z = 0 cross-section, at spacing h. It shrinks like h where the surface is C0-continuous
// and stays put where the surface has a step.
double maxCrossingJump(const SceneField& field, const Aabb& box, double h) {
  const double iso = field.iso();
  const int nx = static_cast<int>((box.max.x() - box.min.x()) / h);
  const int ny = static_cast<int>((box.max.y() - box.min.y()) / h);
  std::vector<double> row(static_cast<size_t>(nx)), prev(static_cast<size_t>(nx));
  double worst = 0.0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      row[static_cast<size_t>(i)] =
          field.value(Vec3(box.min.x() + i * h, box.min.y() + j * h, 0.0));
    }
    for (int i = 0; i < nx; ++i) {
      const double f = row[static_cast<size_t>(i)];
      auto check = [&](double g) {
        if ((f - iso) * (g - iso) < 0.0) worst = std::max(worst, std::abs(f - g));
      };
      if (i > 0) check(row[static_cast<size_t>(i - 1)]);
      if (j > 0) check(prev[static_cast<size_t>(i)]);
    }
    std::swap(row, prev);
  }
  return worst;
}

TEST(Field, SelfCollisionIsC0AcrossTheThirdComponentsInfluenceNaiveBlendingIsNot) {
  // Fig 3.16-3.19: the hinge blends with two colliding links. Counting both links in the
  // hinge's blending term (the naive rule) leaves a step in the surface where the hinge's
  // maximal influence area meets a link's inside the other link's influence.
  const Scene scene = test::loadExample("self-collision.model");
  const Aabb box = scene.influenceBounds();
  const SceneField conditional(scene, {BlendingRule::Conditional});
  const SceneField naive(scene, {BlendingRule::Naive});
  const double c1 = maxCrossingJump(conditional, box, 0.02);
  const double c2 = maxCrossingJump(conditional, box, 0.005);
  const double n1 = maxCrossingJump(naive, box, 0.02);
  const double n2 = maxCrossingJump(naive, box, 0.005);
  EXPECT_LT(c2, 0.4 * c1) << c1 << " " << c2;  // shrinks with h: continuous
  EXPECT_GT(n2, 0.7 * n1) << n1 << " " << n2;  // does not shrink: a step
  EXPECT_GT(n2, 5 * c2);
}

TEST(Field, NaiveAndConditionalAgreeWithoutUnblendableBlendables) {
  // The rules differ only when a component's blendable components are unblendable with
  // each other (or with others); the collision examples have no blendable pairs at all.
  const Scene scene = test::loadExample("collision-four.model");
  const SceneField a(scene, {BlendingRule::Conditional}), b(scene, {BlendingRule::Naive});
  for (const Vec3& p : randomPoints(scene.influenceBounds(), 5000, 6)) {
    ASSERT_EQ(a.value(p), b.value(p));
  }
}

TEST(Field, NegativePrimitivesCarveTheirComponent) {
  // Fig 5.4 uses negative strengths: they subtract within their component.
  const Scene scene = test::sceneFromText(R"(iso 0.5
object O
  component c
    point (0,0,0) POV 3 1
    point (1,0,0) POV 1.5 -1
end)");
  const SceneField field(scene);
  const Vec3 p(0.3, 0, 0);
  EXPECT_NEAR(field.value(p), scene.primitives[0].value(p) + scene.primitives[1].value(p), 1e-15);
  // Where the component's sum is not positive, P is in no maximal influence area.
  const FieldSample hole = field.sample(Vec3(0.8, 0, 0));
  EXPECT_EQ(hole.value, 0.0);
  EXPECT_EQ(hole.component, -1);
  EXPECT_LT(field.value(Vec3(1, 0, 0)), scene.iso);  // a dent in the sphere
  EXPECT_GT(field.value(Vec3(-1, 0, 0)), scene.iso);
}

TEST(Field, ComponentValuesListTheUndeformedFields) {
  const Scene scene = test::loadExample("collision-two.model");
  const SceneField field(scene);
  const auto v = field.componentValues(Vec3(0, 0, 0));
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].component, 0);
  EXPECT_DOUBLE_EQ(v[0].f, scene.primitives[0].value(Vec3(0, 0, 0)));
  EXPECT_DOUBLE_EQ(v[0].f, v[1].f);
}

}  // namespace
}  // namespace clay
