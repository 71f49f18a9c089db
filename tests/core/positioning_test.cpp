// SPDX-License-Identifier: Apache-2.0
#include "core/positioning.h"

#include <gtest/gtest.h>

#include "tests/core/test_support.h"

namespace clay {
namespace {

using test::sceneFromText;

Vec3 origin(const Scene& s, const std::string& name) {
  const int c = s.findComponent(name);
  EXPECT_GE(c, 0) << name;
  const Mat4& m = s.components[static_cast<size_t>(c)].world;
  return Vec3(m(3, 0), m(3, 1), m(3, 2));
}

TEST(Positioning, DisplacementsFollowDecisionOne) {
  // READING-NOTES 1: a link reached from a joint gets translate(-t), a joint reached from
  // a link translate(+t), t being the joint's origin in the link's coordinates.
  const Scene s = sceneFromText(R"(iso 0.5
object O
  component a
    point (0,0,0) POV 1 1
  component j
    point (0,0,0) POV 1 1
  component b
    point (0,0,0) POV 1 1
  joint j between a (0,-5,0) b (2,3,0)
  anchor a (10,0,0)
end)");
  EXPECT_EQ(origin(s, "O/a"), Vec3(10, 0, 0));
  EXPECT_EQ(origin(s, "O/j"), Vec3(10, -5, 0));  // a's local (0,-5,0)
  EXPECT_EQ(origin(s, "O/b"), Vec3(8, -8, 0));   // b's local (2,3,0) lies on j's origin
}

TEST(Positioning, RotatedLinkKeepsItsArticulationPointOnTheJoint) {
  // The link's local point t stays on the joint's origin whatever its rotation: the
  // rotation pivots about the articulation.
  const Scene s = sceneFromText(R"(iso 0.5
object O
  component a
    point (0,0,0) POV 1 1
  component j
    point (0,0,0) POV 1 1
  component b r (0,0,90)
    point (0,4,0) POV 1 1
  joint j between a (0,-5,0) b (0,4,0)
  anchor a (0,0,0)
end)");
  const int b = s.findComponent("O/b");
  const Mat4& m = s.components[static_cast<size_t>(b)].world;
  EXPECT_NEAR((transformPoint(Vec3(0, 4, 0), m) - Vec3(0, -5, 0)).norm(), 0.0, 1e-14);
  // b's origin is (0,-4,0) from the articulation in b's frame; [0 -4 0] * Rz(90) = (4,0,0).
  EXPECT_NEAR((origin(s, "O/b") - Vec3(4, -5, 0)).norm(), 0.0, 1e-14);
}

TEST(Positioning, AnchorIsRotatedThenTranslated) {
  const Scene s = sceneFromText(R"(iso 0.5
object O
  component a r (0,0,90)
    point (1,0,0) POV 1 1
  anchor a (5,5,5)
end)");
  EXPECT_NEAR((s.primitives[0].center - Vec3(5, 6, 5)).norm(), 0.0, 1e-14);
}

TEST(Positioning, JointRotationTurnsItsPrimitivesAboutItsOrigin) {
  const Scene s = sceneFromText(R"(iso 0.5
object O
  component a
    point (0,0,0) POV 1 1
  component j r (90,0,0)
    point (0,1,0) POV 1 1
  joint j attachedto a (3,0,0)
  anchor a (0,0,0)
end)");
  // [0 1 0] * Rx(90) = (0,0,1), then placed at a's (3,0,0).
  EXPECT_NEAR((s.primitives[1].center - Vec3(3, 0, 1)).norm(), 0.0, 1e-14);
}

TEST(Positioning, TraversalIsBreadthFirstFromTheAnchor) {
  SceneObject obj;
  obj.components = {0, 1, 2, 3, 4};
  obj.anchor = 2;
  obj.edges = {
      {1, 0, Vec3::Zero()}, {1, 2, Vec3::Zero()}, {3, 2, Vec3::Zero()}, {3, 4, Vec3::Zero()}};
  const Traversal t = traverseFromAnchor(obj);
  EXPECT_EQ(t.order, (std::vector<int>{2, 1, 3, 0, 4}));
  EXPECT_EQ(t.parent, (std::vector<int>{-1, 2, 2, 1, 3}));
  EXPECT_TRUE(t.cycleEdges.empty());
  // A fifth edge 1-4 reaches 4 from 1 first; the edge 3-4 then closes the cycle.
  obj.edges.push_back({1, 4, Vec3::Zero()});
  const Traversal withCycle = traverseFromAnchor(obj);
  EXPECT_EQ(withCycle.cycleEdges, std::vector<int>{2 + 1});
  EXPECT_EQ(withCycle.parent.back(), 1);
}

TEST(Positioning, AttachedToSharesOneJointInstance) {
  // Decision 2: every `attachedto` line attaches to one shared instance (Tripod, Dino).
  const Scene s = sceneFromText(R"(iso 0.5
object T
  component trunk
    point (0,0,0) POV 2 1
  component leg1
    point (0,0,0) POV 2 1
  component leg2
    point (0,0,0) POV 2 1
  joint trunk attachedto leg1 (0,3,0)
  joint trunk attachedto leg2 (0,3,0)
  anchor leg1 (-2,0,0)
end)");
  EXPECT_EQ(s.components.size(), 3u);
  EXPECT_GE(s.findComponent("T/trunk"), 0);
  EXPECT_EQ(origin(s, "T/trunk"), Vec3(-2, 3, 0));
  EXPECT_EQ(origin(s, "T/leg2"), Vec3(-2, 0, 0));
  EXPECT_TRUE(s.blending.blendable(s.findComponent("T/trunk"), s.findComponent("T/leg1")));
  EXPECT_TRUE(s.blending.blendable(s.findComponent("T/trunk"), s.findComponent("T/leg2")));
  EXPECT_FALSE(s.blending.blendable(s.findComponent("T/leg1"), s.findComponent("T/leg2")));
}

TEST(Positioning, RepositioningReproducesTheBuild) {
  Scene s = test::loadExample("arm.model");
  const auto before = s.primitives;
  positionScene(s);
  for (size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(s.primitives[i].center, before[i].center) << i;
  }
}

}  // namespace
}  // namespace clay
