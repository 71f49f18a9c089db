// SPDX-License-Identifier: Apache-2.0
// Every bundled example loads, and says which figure of the thesis it stands for.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/field.h"
#include "tests/core/test_support.h"

namespace clay {
namespace {

std::vector<std::string> exampleFiles() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("examples"))) {
    if (e.path().extension() == ".model") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Examples, EveryExampleLoadsAndHasASurface) {
  const auto files = exampleFiles();
  ASSERT_GE(files.size(), 12u);
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    Scene scene;
    ASSERT_NO_THROW(scene = loadScene(f));
    EXPECT_NO_THROW(scene.validate());
    // Some point of each example is inside its isovolume: the centre of a primitive.
    const SceneField field(scene);
    bool inside = false;
    for (const auto& p : scene.primitives) inside = inside || field.value(p.center) >= scene.iso;
    EXPECT_TRUE(inside);
    std::ifstream in(f);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("# ", 0), 0u) << "the first line should say what the example is";
  }
}

TEST(Examples, CollisionFiguresHaveTheirObjectCounts) {
  EXPECT_EQ(test::loadExample("collision-two.model").objects.size(), 2u);
  EXPECT_EQ(test::loadExample("collision-three.model").objects.size(), 3u);
  EXPECT_EQ(test::loadExample("collision-four.model").objects.size(), 4u);
  const Scene self = test::loadExample("self-collision.model");
  EXPECT_EQ(self.components.size(), 3u);
  EXPECT_EQ(self.blending.pairs().size(), 2u);  // the hinge with each link
  const Scene legs = test::loadExample("hip-legs.model");
  EXPECT_EQ(legs.primitives.size(), 13u);  // Fig 3.20: a hip and two legs of six
  const Scene two = test::loadExample("two-objects-self-collision.model");
  EXPECT_EQ(two.objects.size(), 2u);
  EXPECT_EQ(two.components.size(), 6u);
}

TEST(Examples, CollidingObjectsReallyOverlap) {
  // Each collision example must exercise the collision term somewhere: some point where
  // two unblendable components both reach the isovalue.
  for (const char* name : {"collision-two.model", "collision-three.model",
                           "collision-four.model", "self-collision.model", "hip-legs.model",
                           "two-objects-self-collision.model"}) {
    SCOPED_TRACE(name);
    const Scene scene = test::loadExample(name);
    const SceneField field(scene);
    bool collision = false;
    for (size_t i = 0; i < scene.primitives.size() && !collision; ++i) {
      for (size_t j = i + 1; j < scene.primitives.size() && !collision; ++j) {
        const Vec3 mid = 0.5 * (scene.primitives[i].center + scene.primitives[j].center);
        const auto values = field.componentValues(mid);
        for (const auto& a : values) {
          for (const auto& b : values) {
            if (a.component < b.component && !scene.blending.blendable(a.component, b.component) &&
                a.f >= scene.iso && b.f >= scene.iso) {
              collision = true;
            }
          }
        }
      }
    }
    EXPECT_TRUE(collision);
  }
}

}  // namespace
}  // namespace clay
