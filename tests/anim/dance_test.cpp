// SPDX-License-Identifier: Apache-2.0
// The dance notation of thesis 4.8: matrices against hand-computed entries, fractions of
// READING-NOTES 11, and forward kinematics on the Dancer (Fig 4.4).
#include "anim/dance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "core/error.h"
#include "core/positioning.h"
#include "tests/core/test_support.h"

namespace clay::anim {
namespace {

const double kCos30 = std::sqrt(3.0) / 2.0;

void expectNear(const Mat4& a, const Mat4& b, double tol = 1e-14) {
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), tol) << "\n" << a << "\nvs\n" << b;
}
void expectNear(const Vec3& a, const Vec3& b, double tol = 1e-12) {
  EXPECT_LT((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose();
}
Vec3 axisOf(const Mat4& m) {
  return transformPoint(Vec3(0, -1, 0), m);
}
double angleDegrees(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

Movement movement(MovementKind kind, int component, std::array<double, 4> angles,
                  Vec3 translation = Vec3::Zero()) {
  Movement m;
  m.kind = kind;
  m.component = component;
  m.angles = angles;
  m.translation = translation;
  return m;
}

MotionElement element(int first, int last, std::vector<Movement> movements) {
  MotionElement e;
  e.first = first;
  e.last = last;
  e.movements = std::move(movements);
  return e;
}

TEST(Dance, RotatoryIsThePrintedRotationY) {
  Mat4 expected = Mat4::Identity();
  expected(0, 0) = 0;
  expected(0, 2) = -1;  // printed: -sin alpha in row 1, column 3
  expected(2, 0) = 1;
  expected(2, 2) = 0;
  expectNear(rotatoryMatrix(90), expected);
  // The longitudinal axis does not move; the front (-Z) turns to +X.
  expectNear(axisOf(rotatoryMatrix(90)), Vec3(0, -1, 0));
  expectNear(transformPoint(Vec3(0, 0, -1), rotatoryMatrix(90)), Vec3(-1, 0, 0));
}

TEST(Dance, PlaneAtBetaZeroIsRotationZ) {
  Mat4 expected = Mat4::Identity();
  expected(0, 0) = kCos30;
  expected(0, 1) = 0.5;
  expected(1, 0) = -0.5;
  expected(1, 1) = kCos30;
  expectNear(planeMatrix(30, 0), expected);
  EXPECT_EQ(planeMatrix(30, 0), rotationZ(30));
  expectNear(axisOf(planeMatrix(30, 0)), Vec3(0.5, -kCos30, 0));  // swings towards +X
}

TEST(Dance, PlaneAtBetaNinetySwingsForward) {
  // The plane through Y and -Z; its normal is X, so the movement is a rotation about X.
  Mat4 expected = Mat4::Identity();
  expected(1, 1) = kCos30;
  expected(1, 2) = 0.5;
  expected(2, 1) = -0.5;
  expected(2, 2) = kCos30;
  expectNear(planeMatrix(30, 90), expected);
  expectNear(axisOf(planeMatrix(30, 90)), Vec3(0, -kCos30, -0.5));  // forward is -Z
}

TEST(Dance, PlaneKeepsTheAxisInItsPlaneAndStartsAtIdentity) {
  for (double beta : {0.0, 30.0, 90.0, 135.0, 165.0, 180.0}) {
    // The XY plane rotated by beta about Y has normal (0,0,1) * Ry(beta).
    const Vec3 normal = transformPoint(Vec3(0, 0, 1), rotationY(beta));
    EXPECT_EQ(planeMatrix(0, beta), Mat4::Identity()) << beta;
    for (double alpha : {-75.0, 10.0, 45.0, 200.0}) {
      const Mat4 m = planeMatrix(alpha, beta);
      EXPECT_NEAR(axisOf(m).dot(normal), 0.0, 1e-14) << alpha << " " << beta;
      EXPECT_NEAR(angleDegrees(axisOf(m), Vec3(0, -1, 0)), std::abs(std::remainder(alpha, 360.0)),
                  1e-6);
      // A pure swing: the plane's normal is the rotation axis.
      expectNear(transformPoint(normal, m), normal);
    }
  }
}

TEST(Dance, ConicalKeepsTheAxisOnTheCone) {
  // Full turn around a 30-degree cone about -Y: back to the tilted start, Rz(30).
  expectNear(conicalMatrix(360, 30, 0, 0), rotationZ(30), 1e-14);
  expectNear(axisOf(conicalMatrix(360, 30, 0, 0)), Vec3(0.5, -kCos30, 0));
  for (double alpha : {0.0, 45.0, 120.0, 270.0, -90.0}) {
    EXPECT_NEAR(angleDegrees(axisOf(conicalMatrix(alpha, 30, 0, 0)), Vec3(0, -1, 0)), 30.0, 1e-6);
    // The cone placed by a plane movement (gamma, delta) (Fig 4.8's 15, 22.5 degrees).
    const Vec3 coneAxis = axisOf(planeMatrix(15, 15));
    EXPECT_NEAR(angleDegrees(axisOf(conicalMatrix(alpha, 22.5, 15, 15)), coneAxis), 22.5, 1e-6);
  }
  // Hand-computed: conical(90, 30, 0, 0) = Rz(30) * Ry(90): the axis (1/2, -cos30, 0) goes
  // to x' = 0, z' = -x = -1/2.
  expectNear(axisOf(conicalMatrix(90, 30, 0, 0)), Vec3(0, -kCos30, -0.5));
}

TEST(Dance, MovementMatrixAppliesFractions) {
  const Movement conical = movement(MovementKind::Conical, 0, {90, 30, 20, 45});
  EXPECT_EQ(movementMatrix(conical, 0.0), Mat4::Identity());
  EXPECT_EQ(movementMatrix(conical, 1.0), conicalMatrix(90, 30, 20, 45));
  expectNear(movementMatrix(conical, 0.5), conicalMatrix(45, 15, 10, 45));
  expectNear(movementMatrix(movement(MovementKind::Rotatory, 0, {60, 0, 0, 0}), 0.5),
             rotationY(30));
  expectNear(movementMatrix(movement(MovementKind::Plane, 0, {40, 90, 0, 0}), 0.25),
             planeMatrix(10, 90));
  EXPECT_EQ(movementMatrix(movement(MovementKind::Plane, 0, {40, 90, 0, 0}), 0.0),
            Mat4::Identity());
  expectNear(movementMatrix(movement(MovementKind::Translate, 0, {}, Vec3(2, 4, 6)), 0.5),
             translationMatrix(Vec3(1, 2, 3)));
}

TEST(Dance, ElementFractionsCountFramesInclusively) {
  EXPECT_EQ(elementFraction(1, 2, 3), 0.0);
  EXPECT_EQ(elementFraction(2, 2, 3), 0.5);
  EXPECT_EQ(elementFraction(3, 2, 3), 1.0);
  EXPECT_EQ(elementFraction(9, 2, 3), 1.0);
  EXPECT_EQ(elementFraction(1, 1, 1), 1.0);
  EXPECT_EQ(elementFraction(0, 1, 1), 0.0);
  EXPECT_DOUBLE_EQ(elementFraction(3, 1, 5), 0.6);
  EXPECT_THROW(elementFraction(1, 3, 2), ModelError);
}

class DanceOnDancer : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = test::loadExample("dancer.model");
    rest_ = scene_;
  }
  int id(const std::string& name) const {
    const int c = scene_.findComponent("Dancer/" + name);
    EXPECT_GE(c, 0) << name;
    return c;
  }
  const SceneComponent& comp(const Scene& s, const std::string& name) const {
    return s.components[static_cast<size_t>(id(name))];
  }
  std::vector<Vec3> centres(const Scene& s, const std::string& name) const {
    const SceneComponent& c = comp(s, name);
    std::vector<Vec3> out;
    for (std::uint32_t k = 0; k < c.primitiveCount; ++k) {
      out.push_back(s.primitives[c.firstPrimitive + k].center);
    }
    return out;
  }
  Scene scene_, rest_;
};

TEST_F(DanceOnDancer, NeutralPoseIsExactlyPositionScene) {
  Scene reference = scene_;
  positionScene(reference);
  positionPosed(scene_, neutralPose(scene_.components.size()));
  // A pose from elements that have not started is neutral too.
  Scene fromElements = rest_;
  positionPosed(
      fromElements,
      poseAt(fromElements,
             {element(5, 8,
                      {movement(MovementKind::Plane, id("l_thigh"), {-20, 0}),
                       movement(MovementKind::Translate, id("waist"), {}, Vec3(0, 10, 0))})},
             4));
  for (const Scene* s : {&scene_, &fromElements}) {
    for (size_t c = 0; c < reference.components.size(); ++c) {
      EXPECT_EQ(s->components[c].world, reference.components[c].world) << c;
    }
    for (size_t i = 0; i < reference.primitives.size(); ++i) {
      EXPECT_EQ(s->primitives[i].center, reference.primitives[i].center) << i;
      EXPECT_EQ(s->primitives[i].end, reference.primitives[i].end) << i;
    }
  }
}

TEST_F(DanceOnDancer, ThighMovementCarriesTheLegRigidly) {
  const Pose pose =
      poseAt(scene_, {element(1, 1, {movement(MovementKind::Plane, id("l_thigh"), {-20, 0})})}, 1);
  EXPECT_EQ(pose.movement[static_cast<size_t>(id("l_thigh"))], planeMatrix(-20, 0));
  positionPosed(scene_, pose);

  // The thigh pivots about its articulation (its local origin, on the groin).
  expectNear(transformPoint(Vec3::Zero(), comp(scene_, "l_thigh").world),
             transformPoint(Vec3::Zero(), comp(rest_, "l_thigh").world));
  // The knee stays at the thigh's (0,-9,0) point, now swung by -20 degrees about Z.
  const Vec3 knee = transformPoint(Vec3::Zero(), comp(scene_, "l_knee").world);
  expectNear(knee, transformPoint(Vec3(0, -9, 0), comp(scene_, "l_thigh").world));
  const Vec3 hip = transformPoint(Vec3::Zero(), comp(rest_, "l_thigh").world);
  expectNear(Vec3(knee - hip), Vec3(9.0 * Vec3(-std::sin(M_PI / 9), -std::cos(M_PI / 9), 0)));

  // Lower leg and foot move rigidly: every distance among their primitives is kept.
  std::vector<Vec3> before, after;
  for (const char* n : {"l_thigh", "l_knee", "l_lower_leg", "l_ankle", "l_foot"}) {
    for (const Vec3& p : centres(rest_, n)) before.push_back(p);
    for (const Vec3& p : centres(scene_, n)) after.push_back(p);
  }
  ASSERT_EQ(before.size(), after.size());
  for (size_t i = 0; i < before.size(); ++i) {
    for (size_t j = i + 1; j < before.size(); ++j) {
      EXPECT_NEAR((after[i] - after[j]).norm(), (before[i] - before[j]).norm(), 1e-12);
    }
  }
  EXPECT_GT((centres(scene_, "l_foot")[0] - centres(rest_, "l_foot")[0]).norm(), 1.0);
  for (const char* n :
       {"r_thigh", "r_knee", "r_lower_leg", "r_ankle", "r_foot", "pelvis", "torso", "head"}) {
    EXPECT_EQ(centres(scene_, n), centres(rest_, n)) << n;
  }
}

TEST_F(DanceOnDancer, LinkPivotsAboutTheJointThatReachedIt) {
  // The pelvis is reached from the anchor waist with t = (0,2,0): that point stays on the
  // waist whatever the movement, and the rest swings about it.
  positionPosed(
      scene_,
      poseAt(scene_, {element(1, 2, {movement(MovementKind::Plane, id("pelvis"), {60, 90})})}, 2));
  const Mat4& pelvis = comp(scene_, "pelvis").world;
  expectNear(transformPoint(Vec3(0, 2, 0), pelvis), Vec3::Zero());
  // Its origin, 2 below the waist at rest, swings forward by 60 degrees (plane beta=90).
  expectNear(transformPoint(Vec3::Zero(), pelvis), 2.0 * Vec3(0, -0.5, -kCos30));
}

TEST_F(DanceOnDancer, TranslatingTheAnchorMovesEverything) {
  positionPosed(
      scene_,
      poseAt(scene_,
             {element(1, 4, {movement(MovementKind::Translate, id("waist"), {}, Vec3(0, 20, 0))})},
             2));  // half of (0,20,0)
  for (size_t i = 0; i < rest_.primitives.size(); ++i) {
    EXPECT_EQ(scene_.primitives[i].center - rest_.primitives[i].center, Vec3(0, 10, 0)) << i;
  }
}

TEST_F(DanceOnDancer, TranslatingALimbMovesItsSubtreeOnly) {
  positionPosed(
      scene_,
      poseAt(scene_,
             {element(1, 1,
                      {movement(MovementKind::Translate, id("l_lower_leg"), {}, Vec3(1, 2, 3))})},
             1));
  for (const char* n : {"l_lower_leg", "l_ankle", "l_foot"}) {
    const auto a = centres(scene_, n), b = centres(rest_, n);
    for (size_t i = 0; i < a.size(); ++i) expectNear(Vec3(a[i] - b[i]), Vec3(1, 2, 3));
  }
  EXPECT_EQ(centres(scene_, "l_thigh"), centres(rest_, "l_thigh"));
  EXPECT_EQ(centres(scene_, "l_knee"), centres(rest_, "l_knee"));
}

TEST_F(DanceOnDancer, MovementsOfOneLimbComposeInScriptOrder) {
  // rotatory 90 then plane (90, 0): the front (-Z) first turns to -X, then swings down.
  const Pose pose = poseAt(scene_,
                           {element(1, 1,
                                    {movement(MovementKind::Rotatory, id("head"), {90}),
                                     movement(MovementKind::Plane, id("head"), {90, 0})})},
                           1);
  const Mat4& m = pose.movement[static_cast<size_t>(id("head"))];
  expectNear(transformPoint(Vec3(0, 0, -1), m), Vec3(0, -1, 0));
  expectNear(m, rotatoryMatrix(90) * planeMatrix(90, 0));
}

TEST_F(DanceOnDancer, ThesisExampleOfSection482) {
  // Fig 4.9: elements at times 1-2 and 1-5; at t = 3 all of the first and 3/5 of the
  // second have been applied.
  const std::vector<MotionElement> elements{
      element(1, 2,
              {movement(MovementKind::Rotatory, id("torso"), {40}),
               movement(MovementKind::Plane, id("l_upper_arm"), {-50, 0})}),
      element(1, 5,
              {movement(MovementKind::Rotatory, id("torso"), {50}),
               movement(MovementKind::Plane, id("r_upper_arm"), {75, 90})})};
  const Pose pose = poseAt(scene_, elements, 3);
  expectNear(pose.movement[static_cast<size_t>(id("torso"))], rotationY(70));  // 40 + 30
  expectNear(pose.movement[static_cast<size_t>(id("l_upper_arm"))], planeMatrix(-50, 0));
  expectNear(pose.movement[static_cast<size_t>(id("r_upper_arm"))], planeMatrix(45, 90));
  EXPECT_EQ(pose.movement[static_cast<size_t>(id("head"))], Mat4::Identity());
  const Pose first = poseAt(scene_, elements, 1);
  expectNear(first.movement[static_cast<size_t>(id("torso"))], rotationY(20 + 10));
}

TEST(Dance, MovementIsAboutTheNeutralAxesBeforeTheScriptRotation) {
  Scene s = test::sceneFromText(R"(iso 0.5
object O
  component a
    point (0,0,0) POV 1 1
  component j
    point (0,0,0) POV 1 1
  component b r (0,0,90)
    point (0,0,-1) POV 1 1
  joint j between a (0,-5,0) b (0,0,0)
  anchor a (0,0,0)
end)");
  const int b = s.findComponent("O/b");
  positionPosed(s, poseAt(s, {element(1, 1, {movement(MovementKind::Rotatory, b, {90})})}, 1));
  // world = Ry(90) * Rz(90) * T(0,-5,0): the front (0,0,-1) turns to (-1,0,0), Rz(90)
  // takes that to (0,-1,0), then onto the joint at (0,-5,0).
  expectNear(s.primitives[s.components[static_cast<size_t>(b)].firstPrimitive].center,
             Vec3(0, -6, 0));
}

TEST_F(DanceOnDancer, BrokenPreconditionsAndBadTimesAreRefused) {
  EXPECT_THROW(positionPosed(scene_, neutralPose(3)), InternalError);
  EXPECT_THROW(poseAt(scene_, {element(1, 2, {movement(MovementKind::Rotatory, 1000, {10})})}, 1),
               InternalError);
  EXPECT_THROW(poseAt(scene_, {element(3, 2, {})}, 1), ModelError);
}

}  // namespace
}  // namespace clay::anim
