// SPDX-License-Identifier: Apache-2.0
// The Dancer of thesis Fig 4.4 in its neutral pose: positions worked out by hand from the
// script with READING-NOTES decisions 1-2, and the shape properties they imply.
#include <gtest/gtest.h>

#include <random>

#include "core/field.h"
#include "tests/core/test_support.h"

namespace clay {
namespace {

class Dancer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scene_ = new Scene(test::loadExample("dancer.model")); }
  static void TearDownTestSuite() { delete scene_; }

  static Vec3 origin(const std::string& name) {
    const int c = scene_->findComponent("Dancer/" + name);
    EXPECT_GE(c, 0) << name;
    const Mat4& m = scene_->components[static_cast<size_t>(c)].world;
    return Vec3(m(3, 0), m(3, 1), m(3, 2));
  }
  static const Primitive& primitive(const std::string& name, std::uint32_t k) {
    const auto& c =
        scene_->components[static_cast<size_t>(scene_->findComponent("Dancer/" + name))];
    return scene_->primitives[c.firstPrimitive + k];
  }

  static Scene* scene_;
};
Scene* Dancer::scene_ = nullptr;

TEST_F(Dancer, HasTheScriptsComponentsAndInstances) {
  EXPECT_EQ(scene_->primitives.size(), 71u);
  EXPECT_EQ(scene_->components.size(), 31u);  // 16 links + 15 joint instances
  for (const char* n : {"low_neck#1", "low_neck#2", "low_neck#3", "groin#1", "groin#2"}) {
    EXPECT_GE(scene_->findComponent(std::string("Dancer/") + n), 0) << n;
  }
  EXPECT_EQ(scene_->findComponent("Dancer/low_neck"), -1);
  EXPECT_EQ(scene_->findComponent("Dancer/waist"), scene_->objects[0].anchor);
}

TEST_F(Dancer, WorldPositionsCheckedByHand) {
  // waist at the origin; torso at waist - (0,0,0); pelvis at waist - (0,2,0).
  EXPECT_EQ(origin("torso"), Vec3(0, 0, 0));
  EXPECT_EQ(origin("pelvis"), Vec3(0, -2, 0));
  // neck: low_neck#1 = torso + (0,6.5,0), neck = low_neck#1 - (0,-2,0); head = neck +
  // (0,2,0) (top_spine at neck (0,2,0), decision 65).
  EXPECT_EQ(origin("low_neck#1"), Vec3(0, 6.5, 0));
  EXPECT_EQ(origin("neck"), Vec3(0, 8.5, 0));
  EXPECT_EQ(origin("head"), Vec3(0, 10.5, 0));
  EXPECT_EQ(primitive("head", 0).center, Vec3(-1.5, 16.5, 0));
  // arms: shoulders at torso + (-+6,7,0), elbows 8.5 lower, wrists 5.5 lower still.
  EXPECT_EQ(origin("low_neck#2"), Vec3(-6, 7, 0));
  EXPECT_EQ(origin("l_elbow"), Vec3(-6, -1.5, 0));
  EXPECT_EQ(origin("r_wrist"), Vec3(6, -7, 0));
  EXPECT_EQ(primitive("r_hand", 1).center, Vec3(6, -9.5, 0));
  // legs: groin#1 = pelvis + (-3,-5.5,0); knee 9 lower; ankle 7 lower; toes to -z.
  EXPECT_EQ(origin("groin#1"), Vec3(-3, -7.5, 0));
  EXPECT_EQ(origin("l_knee"), Vec3(-3, -16.5, 0));
  EXPECT_EQ(origin("r_ankle"), Vec3(3, -23.5, 0));
  EXPECT_EQ(primitive("l_foot", 2).center, Vec3(-3, -23.5, -4));
}

TEST_F(Dancer, JointInstancesBlendWithTheirLinksAndTheNeckWithItsNeighbours) {
  const auto& b = scene_->blending;
  auto idx = [&](const char* n) { return scene_->findComponent(std::string("Dancer/") + n); };
  EXPECT_TRUE(b.blendable(idx("low_neck#2"), idx("l_upper_arm")));
  EXPECT_TRUE(b.blendable(idx("low_neck#2"), idx("torso")));
  EXPECT_FALSE(b.blendable(idx("low_neck#2"), idx("neck")));  // that is low_neck#1's link
  EXPECT_FALSE(b.blendable(idx("l_upper_arm"), idx("torso")));
  EXPECT_FALSE(b.blendable(idx("l_thigh"), idx("r_thigh")));
  // The script's two `blendable` lines (decision 90): the neck is one piece with the head
  // and the torso; the arms and legs are not.
  EXPECT_TRUE(b.blendable(idx("neck"), idx("head")));
  EXPECT_TRUE(b.blendable(idx("neck"), idx("torso")));
  EXPECT_FALSE(b.blendable(idx("head"), idx("torso")));
  EXPECT_EQ(b.pairs().size(), 32u);  // two links per `between` line, and those two
}

TEST_F(Dancer, NeutralPoseIsMirrorSymmetricInX) {
  const SceneField field(*scene_);
  const Aabb box = scene_->influenceBounds();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ux(0.0, box.max.x()), uy(box.min.y(), box.max.y()),
      uz(box.min.z(), box.max.z());
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p(ux(rng), uy(rng), uz(rng));
    const Vec3 q(-p.x(), p.y(), p.z());
    const FieldSample a = field.sample(p), b = field.sample(q);
    ASSERT_NEAR(a.value, b.value, 1e-12) << p.transpose();
    ASSERT_NEAR(a.gradient.x(), -b.gradient.x(), 1e-10);
    ASSERT_NEAR(a.gradient.y(), b.gradient.y(), 1e-10);
    if (a.component < 0 || p.x() < 1e-9) continue;
    // The mirror image's winner is the mirrored component (l_ <-> r_).
    std::string name = scene_->components[static_cast<size_t>(a.component)].name;
    std::string mirrored = scene_->components[static_cast<size_t>(b.component)].name;
    for (auto* s : {&name, &mirrored}) {
      for (const char* from : {"/l_", "/r_"}) {
        const auto pos = s->find(from);
        if (pos != std::string::npos) s->replace(pos, 3, "/?_");
      }
    }
    const bool sharedJoint = name.find('#') != std::string::npos;  // #2 <-> #3, #1 <-> #2
    if (!sharedJoint) {
      ASSERT_EQ(name, mirrored) << p.transpose();
    }
    inside += a.value >= scene_->iso;
  }
  EXPECT_GT(inside, 500);
}

// Samples the isovolume on a grid and records, per component, the extreme heights of the
// inside points it wins.
struct Extremes {
  double minY = 1e9, maxY = -1e9;
  std::string lowest, highest;
};

TEST_F(Dancer, FeetLowestHeadHighestHandsBelowShoulders) {
  const SceneField field(*scene_);
  const Aabb box = scene_->influenceBounds();
  const double h = 0.25;
  Extremes all;
  double lowestHand = 1e9;
  for (double z = box.min.z(); z <= box.max.z(); z += h) {
    for (double y = box.min.y(); y <= box.max.y(); y += h) {
      for (double x = box.min.x(); x <= box.max.x(); x += h) {
        const FieldSample s = field.sample(Vec3(x, y, z));
        if (s.value < scene_->iso) continue;
        const std::string& n = scene_->components[static_cast<size_t>(s.component)].name;
        if (y < all.minY) all.minY = y, all.lowest = n;
        if (y > all.maxY) all.maxY = y, all.highest = n;
        if (n.find("hand") != std::string::npos) lowestHand = std::min(lowestHand, y);
      }
    }
  }
  EXPECT_TRUE(all.lowest == "Dancer/l_foot" || all.lowest == "Dancer/r_foot") << all.lowest;
  EXPECT_EQ(all.highest, "Dancer/head");
  EXPECT_LT(lowestHand, origin("low_neck#2").y() - 10.0);
  // Top of the head: above the head primitives at y = 16.5 by about their r_iso (2.14).
  EXPECT_GT(all.maxY, 18.0);
  EXPECT_LT(all.maxY, 20.0);
  // Bottom: below the ankles (y = -23.5), by about a foot primitive's r_iso (0.86).
  EXPECT_LT(all.minY, -24.0);
  EXPECT_GT(all.minY, -25.5);
}

TEST_F(Dancer, NeutralPoseFieldValuesByHand) {
  const SceneField field(*scene_);
  // At the waist the torso wins. Of its primitives only (0,0,0) R3 and the three at y = 2
  // (R4) reach the origin: 1.2 + 1.2 (1 - 4/16)^2 + 2 * 1.2 (1 - 8/16)^2 = 2.475.
  // The pelvis reaches it with (0,-3,0) R5 only: 1.2 (1 - 9/25)^2 = 0.49 < iso, so there is
  // no collision term; the waist joint (1 at its centre) blends with the torso and has no
  // unblendable component here, so the blending term is 1.
  const FieldSample s = field.sample(Vec3(0, 0, 0));
  EXPECT_EQ(scene_->components[static_cast<size_t>(s.component)].name, "Dancer/torso");
  EXPECT_NEAR(s.value, 2.475 + 1.0, 1e-12);
  // Gradient: only the y = 2 primitives and the pelvis's slope survive at the origin; the
  // pelvis is not subtracted (no collision), so it does not count.
  EXPECT_NEAR(s.gradient.x(), 0.0, 1e-12);
  const double torsoSlope = 1.2 * 4.0 * 2.0 / 16 * 0.75 + 2 * 1.2 * 4.0 * 2.0 / 16 * 0.5;
  EXPECT_NEAR(s.gradient.y(), torsoSlope, 1e-12);
}

}  // namespace
}  // namespace clay
