// SPDX-License-Identifier: Apache-2.0
#include "core/model_parser.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "tests/core/test_support.h"

namespace clay {
namespace {

ModelDef parse(const std::string& text) {
  return parseModel(SourceText("t.model", text));
}

TEST(ModelParser, ParsesTheThesisDancerAsIs) {
  const SourceText src = SourceText::fromFile(test::sourcePath("examples/dancer.model"));
  const ModelDef m = parseModel(src);
  EXPECT_DOUBLE_EQ(m.iso, 0.8);
  ASSERT_EQ(m.objects.size(), 1u);
  const ObjectDef& d = m.objects[0];
  EXPECT_EQ(d.name, "Dancer");
  EXPECT_EQ(*d.colour, *povColour("Grey"));
  EXPECT_EQ(d.components.size(), 28u);
  EXPECT_EQ(d.articulations.size(), 15u);
  EXPECT_EQ(d.components[0].name, "head");
  EXPECT_EQ(d.components[0].primitives.size(), 3u);
  EXPECT_EQ(d.components[0].primitives[1].center, Vec3(1.5, 6, 0));
  EXPECT_DOUBLE_EQ(d.components[0].primitives[1].radius(), 5.0);
  EXPECT_DOUBLE_EQ(d.components[0].primitives[1].strength(), 1.2);
  EXPECT_EQ(d.articulations[3].joint.name, "low_neck");
  EXPECT_EQ(d.articulations[3].tB, Vec3(-6, 7, 0));
  EXPECT_EQ(d.anchor->component.name, "waist");
}

TEST(ModelParser, AcceptsTheLanguagesSynonymsAndExtensions) {
  const ModelDef m = parse(R"(# comment line
iso 0.4
object A colour (0.5, 0.25, 1)   # trailing comment
  component c1 rotation (0, 90, 0) colour wheat
    point (1,2,3) POVfunction 4 1
    point (-1e-1,+2.5,3E1) pov 2 -0.5
    segment (0,0,0) (0,5,0) Wyvill 2 1
    point (0,0,0) soft 2 1
    point (0,0,0) Nishimura 2 1
    point (0,0,0) metaball 2 1
    point (0,0,0) Blinn 2 1
    point (0,0,0) Blinn 2 1 7.5
    blend SUM
  component c2 r (0,0,0)
    point (0,0,0) POV 1 1
  joint c2 attachedto c1 (0,1,0)
  skin radius 3 cover c1 end
  blendable all
  anchor c1 (0,0,0)
end
object B
  component x
    point (0,0,0) POV 1 1
  joint x
  blendable A/c1 x
end)");
  ASSERT_EQ(m.objects.size(), 2u);
  const ComponentDef& c1 = m.objects[0].components[0];
  EXPECT_EQ(c1.rotation, Vec3(0, 90, 0));
  EXPECT_EQ(*c1.colour, *povColour("Wheat"));
  EXPECT_EQ(m.objects[0].colour->g, 0.25);
  ASSERT_EQ(c1.primitives.size(), 8u);
  EXPECT_EQ(c1.primitives[1].center, Vec3(-0.1, 2.5, 30));
  EXPECT_DOUBLE_EQ(c1.primitives[1].strength(), -0.5);
  EXPECT_EQ(c1.primitives[2].generator, GeneratorKind::Segment);
  EXPECT_EQ(c1.primitives[2].end, Vec3(0, 5, 0));
  EXPECT_EQ(c1.primitives[3].potential.kind(), PotentialKind::Wyvill);
  EXPECT_EQ(c1.primitives[5].potential.kind(), PotentialKind::Nishimura);
  EXPECT_EQ(c1.primitives[6].potential.blobbiness(), kDefaultBlinnBlobbiness);
  EXPECT_EQ(c1.primitives[7].potential.blobbiness(), 7.5);
  EXPECT_EQ(c1.primitiveLocations[0].line, 5);
  EXPECT_TRUE(m.objects[0].blendAll.has_value());
  ASSERT_EQ(m.objects[0].skins.size(), 1u);
  EXPECT_EQ(m.objects[0].skins[0].cover[0].name, "c1");
  EXPECT_EQ(m.objects[1].blendables[0].a.name, "A/c1");
  EXPECT_EQ(m.objects[1].singleJoints[0].name, "x");
}

TEST(ModelParser, BlendSumIsOptionalBetweenComponents) {
  const ModelDef m = parse(R"(iso 0.5
object O
  component a
    point (0,0,0) POV 1 1
  component b
    point (1,0,0) POV 1 1
  joint a between b (0,0,0) c (1,1,1)
end)");
  EXPECT_EQ(m.objects[0].components.size(), 2u);
  EXPECT_EQ(m.objects[0].articulations[0].linkB.name, "c");  // resolved later
}

TEST(ModelParser, ErrorsCarryFileLineColumnExcerptAndCaret) {
  try {
    parse("iso 0.5\nobject O\n  component a\n    point (0,0,0) POV -1 1\nend\n");
    FAIL() << "no error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.location().line, 4);
    EXPECT_EQ(e.location().column, 23);
    EXPECT_EQ(std::string(e.what()),
              "t.model:4:23: primitive 1 of component 'O/a': radius of influence must be "
              "positive, got -1\n"
              "        point (0,0,0) POV -1 1\n"
              "                          ^");
  }
}

TEST(ModelParser, KeywordTyposSuggestTheKeyword) {
  try {
    parse("iso 0.5\nobject O\n  compnent a\nend\n");
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_NE(e.message().find("did you mean 'component'?"), std::string::npos) << e.what();
  }
}

TEST(Scene, UnknownNamesSuggestTheNearest) {
  try {
    test::sceneFromText(R"(iso 0.5
object O
  component l_thigh
    point (0,0,0) POV 1 1
  component knee
    point (0,0,0) POV 1 1
  component shin
    point (0,0,0) POV 1 1
  joint knee between l_thihg (0,0,0) shin (0,0,0)
  anchor knee (0,0,0)
end)");
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.location().line, 9);
    EXPECT_EQ(e.location().column, 22);
    EXPECT_EQ(e.message(), "unknown component 'l_thihg' in object 'O'; did you mean 'l_thigh'?");
  }
}

TEST(Scene, SingleComponentObjectsNeedNoAnchor) {
  const Scene s =
      test::sceneFromText("iso 0.5\nobject O\n component c\n point (1,2,3) POV 1 1\nend");
  EXPECT_EQ(s.primitives[0].center, Vec3(1, 2, 3));
  EXPECT_EQ(s.components[0].name, "O/c");
  EXPECT_FALSE(s.components[0].joint);
}

TEST(Scene, ColoursComeFromTheComponentThenTheObject) {
  const Scene s = test::loadExample("hip-legs.model");
  EXPECT_EQ(s.components[0].colour, *povColour("Wheat"));
  EXPECT_EQ(s.components[1].colour, *povColour("Red"));
  const Scene plain =
      test::sceneFromText("iso 0.5\nobject O\ncomponent c\npoint (0,0,0) POV 1 1\nend");
  EXPECT_EQ(plain.components[0].colour, *povColour("Grey"));
}

TEST(Scene, BlendingDirectivesAddPairs) {
  const Scene s = test::sceneFromText(R"(iso 0.5
object A
  component a1
    point (0,0,0) POV 1 1
  component j
    point (0,0,0) POV 1 1
  component a2
    point (0,0,0) POV 1 1
  component a3
    point (0,0,0) POV 1 1
  joint j between a1 (0,0,0) a2 (0,0,0)
  joint j between a2 (1,0,0) a3 (0,0,0)
  anchor a1 (0,0,0)
  blendable a1 a3
end
object B
  component b
    point (5,0,0) POV 1 1
  blendable A/j#2 b
end)");
  auto idx = [&](const char* n) { return s.findComponent(n); };
  const auto& g = s.blending;
  EXPECT_TRUE(g.blendable(idx("A/j#1"), idx("A/a1")));
  EXPECT_TRUE(g.blendable(idx("A/j#1"), idx("A/a2")));
  EXPECT_FALSE(g.blendable(idx("A/j#1"), idx("A/a3")));
  EXPECT_TRUE(g.blendable(idx("A/j#2"), idx("A/a3")));
  EXPECT_TRUE(g.blendable(idx("A/a1"), idx("A/a3")));  // added by the script
  EXPECT_FALSE(g.blendable(idx("A/a1"), idx("A/a2")));
  EXPECT_TRUE(g.blendable(idx("A/j#2"), idx("B/b")));  // across objects
  EXPECT_FALSE(g.blendable(idx("A/j#1"), idx("B/b")));
  EXPECT_EQ(g.pairs().size(), 6u);
}

TEST(Scene, BlendAllMakesEveryPairOfTheObjectBlend) {
  const Scene s = test::loadExample("arm-blend-all.model");
  const size_t n = s.components.size();
  EXPECT_EQ(s.blending.pairs().size(), n * (n - 1) / 2);
}

TEST(Scene, ObjectsNeverBlendByDefault) {
  const Scene s = test::loadExample("two-objects-self-collision.model");
  for (auto [a, b] : s.blending.pairs()) {
    EXPECT_EQ(s.components[static_cast<size_t>(a)].object,
              s.components[static_cast<size_t>(b)].object);
  }
}

}  // namespace
}  // namespace clay
