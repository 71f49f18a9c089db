// SPDX-License-Identifier: Apache-2.0
// The contact rules of core/contact.h: `contact sum` (the thesis's collision term, the
// default), `contact max` (the largest unblendable field only) and `contact overlap` (no
// contact surface). Two components meet alike under sum and max; where three or more
// meet, max leaves no cavity in the union.
#include "core/contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/error.h"
#include "core/field.h"
#include "tests/core/test_support.h"
#include "tests/vdb/vdb_test_support.h"

namespace clay {
namespace {

Scene withContact(Scene scene, ContactRule rule) {
  scene.contact.rule = rule;
  return scene;
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(Contact, TheScriptChoosesTheRuleAndTheThesisSumIsTheDefault) {
  const std::string body = "object A\n component c\n point (0,0,0) POV 2 1\nend\n";
  EXPECT_EQ(test::sceneFromText("iso 0.5\n" + body).contact, ContactOptions{});
  const Scene max = test::sceneFromText("iso 0.5\ncontact max\n" + body);
  EXPECT_EQ(max.contact.rule, ContactRule::Max);
  EXPECT_EQ(max.contact.smooth, 0.0);
  const Scene smooth = test::sceneFromText("iso 0.5\n" + body + "contact sum smooth 0.25\n");
  EXPECT_EQ(smooth.contact.rule, ContactRule::Sum);
  EXPECT_EQ(smooth.contact.smooth, 0.25);
  EXPECT_THROW(test::sceneFromText("iso 0.5\ncontact most\n" + body), ScriptError);
  EXPECT_EQ(test::sceneFromText("iso 0.5\ncontact overlap\n" + body).contact.rule,
            ContactRule::Overlap);
  // Overlapping objects have no contact surface, so no rim to blend.
  EXPECT_THROW(test::sceneFromText("iso 0.5\ncontact overlap smooth 1\n" + body), ScriptError);
  try {
    test::sceneFromText("iso 0.5\ncontact overlp\n" + body);
    FAIL() << "a misspelt rule parsed";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos) << e.what();
  }
}

// Wherever the winner has at most one influencing unblendable component the two rules are
// the same computation: identical bits, not merely close values.
TEST(Contact, TwoComponentsInContactGiveIdenticalFieldsUnderBothRules) {
  for (const char* name : {"collision-two.model", "self-collision.model", "hip-legs.model"}) {
    SCOPED_TRACE(name);
    const Scene scene = test::loadExample(name);
    const SceneField sum(withContact(scene, ContactRule::Sum));
    const SceneField max(withContact(scene, ContactRule::Max));
    const Aabb box = scene.influenceBounds();
    std::mt19937 rng(4);
    int inside = 0;
    for (int i = 0; i < 20000; ++i) {
      Vec3 p;
      for (int a = 0; a < 3; ++a) {
        p[a] = std::uniform_real_distribution<double>(box.min[a], box.max[a])(rng);
      }
      const FieldSample a = sum.sample(p), b = max.sample(p);
      ASSERT_TRUE(sameBits(a.value, b.value)) << p.transpose();
      ASSERT_EQ(a.component, b.component);
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(sameBits(a.gradient[k], b.gradient[k]));
      inside += a.value >= scene.iso;
    }
    EXPECT_GT(inside, 1000);
  }
}

TEST(Contact, TheThreeBallJunctionIsACavityUnderSumAndInsideUnderMax) {
  const Scene scene = test::loadExample("collision-three.model");
  const Vec3 centre = Vec3::Zero();
  EXPECT_NEAR(SceneField(scene).value(centre), -0.136006, 1e-6);
  const double max = SceneField(withContact(scene, ContactRule::Max)).value(centre);
  // The three fields (nearly: the script's anchors are rounded) tie at the centre, where
  // F_W - max F_U + iso = iso.
  EXPECT_GE(max, scene.iso);
  EXPECT_NEAR(max, scene.iso, 1e-6);
}

// Counts the lattice points of the union's interior (some component's undeformed field
// reaches iso) where the scene field is below iso.
struct CavityCount {
  int interior = 0;
  int below = 0;
};

CavityCount cavities(const Scene& scene, int perAxis) {
  const SceneField field(scene);
  const Aabb box = scene.influenceBounds();
  CavityCount out;
  for (int i = 0; i < perAxis; ++i) {
    for (int j = 0; j < perAxis; ++j) {
      for (int k = 0; k < perAxis; ++k) {
        const Vec3 t((i + 0.5) / perAxis, (j + 0.5) / perAxis, (k + 0.5) / perAxis);
        const Vec3 p = box.min + (box.max - box.min).cwiseProduct(t);
        double largest = 0.0;
        for (const ComponentTerm& c : field.componentValues(p)) largest = std::max(largest, c.f);
        if (largest < scene.iso) continue;
        ++out.interior;
        out.below += field.value(p) < scene.iso;
      }
    }
  }
  return out;
}

// Random clusters of 3 to 6 unblendable balls (some of two primitives) around the origin.
Scene randomCluster(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.2, 1.2), r(2.5, 4.0);
  const int n = 3 + static_cast<int>(seed % 4);
  std::vector<std::vector<Primitive>> components(static_cast<size_t>(n));
  for (auto& c : components) {
    const Vec3 at(u(rng), u(rng), u(rng));
    c.push_back(Primitive::point(at, Potential(PotentialKind::Pov, r(rng), 1.0)));
    if (seed % 2) c.push_back(Primitive::point(at * 1.6, Potential(PotentialKind::Pov, 2.5, 1.0)));
  }
  return test::assembleScene(components);
}

TEST(Contact, UnderMaxNoPointOfTheUnionsInteriorIsBelowIso) {
  std::vector<Scene> scenes = {test::loadExample("collision-three.model"),
                               test::loadExample("collision-four.model"),
                               test::loadExample("two-objects-self-collision.model")};
  for (unsigned seed = 1; seed <= 8; ++seed) scenes.push_back(randomCluster(seed));
  int sumCavities = 0;
  for (size_t s = 0; s < scenes.size(); ++s) {
    SCOPED_TRACE(s);
    const CavityCount max = cavities(withContact(scenes[s], ContactRule::Max), 40);
    EXPECT_GT(max.interior, 1000);
    EXPECT_EQ(max.below, 0);
    sumCavities += cavities(withContact(scenes[s], ContactRule::Sum), 40).below;
  }
  // The lattice reaches the junctions: the thesis's rule has cavities there.
  EXPECT_GT(sumCavities, 100);
  EXPECT_GT(cavities(test::loadExample("collision-three.model"), 40).below, 0);
}

// max of continuous fields is continuous: across the triple line (where the largest
// unblendable field changes hands) and across contact surfaces the field has no step.
TEST(Contact, MaxIsContinuousAcrossTheTripleLineAndTheContactSurfaces) {
  const Scene scene = withContact(test::loadExample("collision-three.model"), ContactRule::Max);
  const SceneField field(scene);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  const double step = 5e-4;
  for (int line = 0; line < 40; ++line) {
    // Lines through the z axis (the triple line) in random directions.
    const Vec3 a(u(rng), u(rng), u(rng)), dir = Vec3(-a.x(), -a.y(), u(rng)).normalized();
    double previous = field.value(a);
    for (double t = step; t < 6.0; t += step) {
      const double v = field.value(a + t * dir);
      // The field's gradient is below 2 here: a step bigger than that is a jump.
      ASSERT_LT(std::abs(v - previous), 2.0 * step) << (a + t * dir).transpose();
      previous = v;
    }
  }
}

// Fig 3.7, left: under `contact overlap` objects are superimposed. The inside is the union
// of the objects' own volumes, and the later object is the winner wherever it is inside
// (it covers the earlier one in a cross-section), with its undeformed field as the value.
TEST(Contact, UnderOverlapTheLaterObjectCoversTheEarlierAndTheInsideIsTheUnion) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    const Scene scene = withContact(randomCluster(seed), ContactRule::Overlap);
    const SceneField field(scene);
    const Aabb box = scene.influenceBounds();
    std::mt19937 rng(seed);
    int covered = 0;
    for (int i = 0; i < 20000; ++i) {
      Vec3 p;
      for (int a = 0; a < 3; ++a) {
        p[a] = std::uniform_real_distribution<double>(box.min[a], box.max[a])(rng);
      }
      int top = -1;
      double largest = 0.0;
      for (const ComponentTerm& c : field.componentValues(p)) {
        largest = std::max(largest, c.f);
        if (c.f >= scene.iso) top = c.component;  // increasing component order
      }
      const FieldSample s = field.sample(p);
      ASSERT_EQ(s.value >= scene.iso, largest >= scene.iso) << p.transpose();
      if (top < 0) continue;
      ASSERT_EQ(s.component, top) << p.transpose();
      for (const ComponentTerm& c : field.componentValues(p)) {
        if (c.component == top) {
          ASSERT_EQ(s.value, c.f);
        }
        covered += c.component != top && c.f > s.value;  // a larger field painted over
      }
    }
    EXPECT_GT(covered, 100);
  }
}

// For two objects the union's outer surface is the same under overlap as under the
// thesis's contact: "no difference can be seen in 3D" (3.3, Fig 3.7's top row).
TEST(Contact, TwoObjectsLookTheSameIn3DOverlappingAndInContact) {
  const Scene scene = test::loadExample("collision-two.model");
  const SceneField sum(scene), overlap(withContact(scene, ContactRule::Overlap));
  EXPECT_EQ(overlap.sample(Vec3::Zero()).component, 1);  // Right covers Left
  const Aabb box = scene.influenceBounds();
  std::mt19937 rng(5);
  int inside = 0, differ = 0;
  for (int i = 0; i < 40000; ++i) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) {
      p[a] = std::uniform_real_distribution<double>(box.min[a], box.max[a])(rng);
    }
    const bool in = sum.value(p) >= scene.iso;
    ASSERT_EQ(in, overlap.value(p) >= scene.iso) << p.transpose();
    inside += in;
    differ += in && sum.sample(p).component != overlap.sample(p).component;
  }
  EXPECT_GT(inside, 2000);
  EXPECT_GT(differ, 100);  // but inside, Left's half of the lens is Right's
}

}  // namespace
}  // namespace clay
