// SPDX-License-Identifier: Apache-2.0
// The animation language (docs/animation-language.md): the thesis's Fig 4.11 on the Dancer,
// every statement into the AST, overrides, exact diagnostics, and no crash on any input.
#include "anim/anim_parser.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "tests/anim/anim_parser_test_support.h"
#include "tests/core/test_support.h"

namespace clay::anim {
namespace {

using parser_test::comp;
using parser_test::dancer;
using parser_test::kDancerJump;
using parser_test::parse;

TEST(AnimParser, ParsesTheThesisJumpOnTheDancer) {
  EXPECT_EQ(SourceText::fromFile(test::sourcePath("examples/dancer-jump.anim")).text(),
            kDancerJump);
  const AnimScript s = parseAnimation(SourceText("dancer-jump.anim", kDancerJump), dancer());
  EXPECT_EQ(s.file, "dancer-jump.anim");
  ASSERT_EQ(s.elements.size(), 7u);
  const int firsts[] = {1, 2, 2, 4, 5, 6, 7}, lasts[] = {1, 2, 3, 6, 6, 6, 7};
  const size_t counts[] = {7, 4, 3, 1, 6, 6, 1};
  for (size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(s.elements[i].first, firsts[i]) << i;
    EXPECT_EQ(s.elements[i].last, lasts[i]) << i;
    EXPECT_EQ(s.elements[i].movements.size(), counts[i]) << i;
    EXPECT_TRUE(s.elements[i].moves.empty());
  }
  const MotionElement& e0 = s.elements[0];
  EXPECT_EQ(e0.location.line, 3);
  EXPECT_EQ(e0.movements[0].kind, MovementKind::Translate);
  EXPECT_EQ(e0.movements[0].component, comp("waist"));
  EXPECT_EQ(e0.movements[0].translation, Vec3(0, -1, 0));
  const char* limbs[] = {"l_thigh",     "r_thigh",     "l_lower_leg",
                         "r_lower_leg", "l_upper_arm", "r_upper_arm"};
  const double alphas[] = {-20, 20, 30, -30, -5, 5};
  for (size_t i = 0; i < 6; ++i) {
    const Movement& m = e0.movements[i + 1];
    EXPECT_EQ(m.kind, MovementKind::Plane) << i;
    EXPECT_EQ(m.component, comp(limbs[i])) << i;
    EXPECT_EQ(m.angles[0], alphas[i]) << i;
    EXPECT_EQ(m.angles[1], 0.0) << i;
    EXPECT_EQ(m.location.line, static_cast<int>(i) + 5);
    EXPECT_EQ(m.location.column, 1);
  }
  const Movement& lc = s.elements[5].movements[4];
  EXPECT_EQ(lc.kind, MovementKind::Conical);
  EXPECT_EQ(lc.component, comp("l_upper_arm"));
  EXPECT_EQ(lc.angles, (std::array<double, 4>{60, 45, 45, 60}));
  EXPECT_EQ(s.elements[5].movements[5].angles, (std::array<double, 4>{-60, 45, 135, 60}));
  const Movement& last = s.elements[6].movements[0];
  EXPECT_EQ(last.kind, MovementKind::Plane);
  EXPECT_EQ(last.component, comp("torso"));
  EXPECT_EQ(last.angles[0], 20.0);
  EXPECT_EQ(last.angles[1], 45.0);
  EXPECT_EQ(s.lastElementFrame(), 7);
  // No parameter statements: every default of anim_script.h.
  EXPECT_EQ(s.parameters.firmness, (Firmness{0.9, 0.8}));
  EXPECT_EQ(s.parameters.network, NetworkKind::Chain);
  EXPECT_TRUE(s.parameters.connectAdjacent);
  EXPECT_FALSE(s.parameters.frames.has_value());
  EXPECT_FALSE(s.parameters.floor.has_value());
  EXPECT_EQ(s.parameters.physics.drag, 1.0);
  EXPECT_TRUE(s.parameters.physics.radialBounce);
  EXPECT_EQ(s.parameters.settleFrames, 0);
  EXPECT_TRUE(s.connections.empty() && s.coats.empty() && s.strands.empty());
}

TEST(AnimParser, EveryStatementKindRoundTripsIntoTheAst) {
  const AnimScript s = parse(R"(# parameters before the first object
frames 0 12
firmness 0.7 0.6
flesh firmness 0.4 0.8
flesh motion geometric
network neighbours
adjacent off
iterate 3
floor (0, 2, 0) -20
gravity (0, -5, 0)
damping 0.9 0.1
drag 0.3 bounce full
timestep 0.05
substeps 4
settle 40
mass 2.5
lennard_jones cutoff 3 n 6 b1 7 m 3
velocity_adjust 0.25
knob squash_stretch -0.5
knob follow_through 1
knob exaggeration 0.25
object Dancer
firmness torso 0.5 0.4
firmness low_neck 0.3 0.2     # every instance
network head none
network groin#2 chain
connect head 0 neck 0 firmness 0.6 0.7
connect l_hand 1 r_hand 1
coat torso radius 1.5 strength -0.8 steps 20 40
coat pelvis
strand head 1 count 6 at (0,8,0) direction (0,2,0) radius 1 strength 0.5 tip 0.5 0.25
times 0 0
times 2 4
  rotatory torso (30)
  conical l_upper_arm (1, 2, 3, 4)
  move l_foot 2 (0.5, 0, -0.25)
  translate Dancer/waist (0, 2, 0)
  plane low_neck#2 (10, 20)
end)");
  const AnimParameters& p = s.parameters;
  ASSERT_TRUE(p.frames.has_value());
  EXPECT_EQ(p.frames->first, 0);
  EXPECT_EQ(p.frames->last, 12);
  EXPECT_EQ(p.firmness, (Firmness{0.7, 0.6}));
  EXPECT_EQ(p.fleshFirmness, (Firmness{0.4, 0.8}));
  EXPECT_EQ(p.fleshMotion, FleshMotion::Geometric);
  EXPECT_EQ(p.network, NetworkKind::Neighbours);
  EXPECT_FALSE(p.connectAdjacent);
  EXPECT_EQ(p.iterations, 3);
  ASSERT_TRUE(p.floor.has_value());
  EXPECT_EQ(p.floor->normal, Vec3(0, 1, 0));  // normalised
  EXPECT_EQ(p.floor->offset, -20.0);
  EXPECT_EQ(p.physics.gravity, Vec3(0, -5, 0));
  EXPECT_EQ(p.physics.damping, (std::vector<double>{0.9, 0.1}));
  EXPECT_EQ(p.physics.drag, 0.3);
  EXPECT_FALSE(p.physics.radialBounce);
  EXPECT_EQ(p.physics.timeStep, 0.05);
  EXPECT_EQ(p.physics.substeps, 4);
  EXPECT_EQ(p.settleFrames, 40);
  EXPECT_EQ(p.physics.massScale, 2.5);
  EXPECT_EQ(p.physics.ljCutoff, 3.0);
  EXPECT_EQ(p.physics.ljN, 6);
  EXPECT_EQ(p.physics.ljB1, 7.0);
  EXPECT_EQ(p.physics.ljM, 3);
  EXPECT_EQ(p.physics.velocityAdjust, 0.25);
  EXPECT_EQ(p.knobs, (std::array<double, 3>{-0.5, 1.0, 0.25}));

  using FirmnessFor = std::pair<int, Firmness>;
  EXPECT_EQ(p.componentFirmness, (std::vector<FirmnessFor>{{comp("torso"), {0.5, 0.4}},
                                                           {comp("low_neck#1"), {0.3, 0.2}},
                                                           {comp("low_neck#2"), {0.3, 0.2}},
                                                           {comp("low_neck#3"), {0.3, 0.2}}}));
  using NetworkFor = std::pair<int, NetworkKind>;
  EXPECT_EQ(p.componentNetwork, (std::vector<NetworkFor>{{comp("head"), NetworkKind::None},
                                                         {comp("groin#2"), NetworkKind::Chain}}));
  ASSERT_EQ(s.connections.size(), 2u);
  const ConnectDef& c0 = s.connections[0];
  EXPECT_EQ(c0.a, comp("head"));
  EXPECT_EQ(c0.aIndex, 0);
  EXPECT_EQ(c0.b, comp("neck"));
  EXPECT_EQ(c0.bIndex, 0);
  EXPECT_EQ(c0.firmness, (Firmness{0.6, 0.7}));
  EXPECT_EQ(c0.location.line, 27);
  EXPECT_EQ(s.connections[1].a, comp("l_hand"));
  EXPECT_EQ(s.connections[1].bIndex, 1);
  EXPECT_FALSE(s.connections[1].firmness.has_value());
  ASSERT_EQ(s.coats.size(), 2u);
  EXPECT_EQ(s.coats[0].component, comp("torso"));
  EXPECT_EQ(s.coats[0].radius, 1.5);
  EXPECT_EQ(s.coats[0].strength, -0.8);
  EXPECT_EQ(s.coats[0].dPhi, 20.0);
  EXPECT_EQ(s.coats[0].dPsi, 40.0);
  EXPECT_EQ(s.coats[1].component, comp("pelvis"));
  EXPECT_FALSE(s.coats[1].radius || s.coats[1].strength);
  EXPECT_EQ(s.coats[1].dPhi, 30.0);
  ASSERT_EQ(s.strands.size(), 1u);
  const StrandDef& st = s.strands[0];
  EXPECT_EQ(st.component, comp("head"));
  EXPECT_EQ(st.index, 1);
  EXPECT_EQ(st.attachment, Vec3(0, 8, 0));
  EXPECT_EQ(st.direction, Vec3(0, 2, 0));  // as written: the strand module scales it
  EXPECT_EQ(st.count, 6);
  EXPECT_EQ(st.radius, 1.0);
  EXPECT_EQ(st.strength, 0.5);
  EXPECT_EQ(st.tipRadius, 0.5);
  EXPECT_EQ(st.tipStrength, 0.25);

  ASSERT_EQ(s.elements.size(), 2u);
  EXPECT_TRUE(s.elements[0].movements.empty());  // an empty element is allowed
  EXPECT_EQ(s.elements[0].first, 0);
  const MotionElement& e = s.elements[1];
  ASSERT_EQ(e.movements.size(), 4u);
  EXPECT_EQ(e.movements[0].kind, MovementKind::Rotatory);
  EXPECT_EQ(e.movements[0].angles, (std::array<double, 4>{30, 0, 0, 0}));
  EXPECT_EQ(e.movements[1].angles, (std::array<double, 4>{1, 2, 3, 4}));
  EXPECT_EQ(e.movements[2].component, comp("waist"));
  EXPECT_EQ(e.movements[3].component, comp("low_neck#2"));
  ASSERT_EQ(e.moves.size(), 1u);
  EXPECT_EQ(e.moves[0].component, comp("l_foot"));
  EXPECT_EQ(e.moves[0].index, 2);
  EXPECT_EQ(e.moves[0].perFrame, Vec3(0.5, 0, -0.25));
  EXPECT_EQ(e.moves[0].location.line, 36);
  EXPECT_EQ(e.moves[0].location.column, 3);
}

TEST(AnimParser, TheLastSettingWins) {
  const AnimScript s = parse(R"(object Dancer
floor (0, 0, -3) 1  firmness 0.1 0.1  firmness 0.2 0.3
firmness torso 0.1 0.1  firmness torso 0.4 0.5
coat head radius 1  coat head strength 2
connect head 0 neck 0  connect neck 0 head 0 firmness 0.5 0.5
damping 0.1 0.2 0.3  damping 0.4
lennard_jones n 8 m 6  lennard_jones m 1
floor off)");
  const AnimParameters& p = s.parameters;
  EXPECT_EQ(p.firmness, (Firmness{0.2, 0.3}));
  ASSERT_EQ(p.componentFirmness.size(), 1u);
  EXPECT_EQ(p.componentFirmness[0].second, (Firmness{0.4, 0.5}));
  ASSERT_EQ(s.coats.size(), 1u);
  EXPECT_FALSE(s.coats[0].radius.has_value());
  EXPECT_EQ(s.coats[0].strength, 2.0);
  ASSERT_EQ(s.connections.size(), 1u);
  EXPECT_EQ(s.connections[0].a, comp("neck"));
  EXPECT_EQ(s.connections[0].firmness, (Firmness{0.5, 0.5}));
  EXPECT_EQ(p.physics.damping, (std::vector<double>{0.4}));
  EXPECT_EQ(p.physics.ljN, 8);
  EXPECT_EQ(p.physics.ljM, 1);
  EXPECT_FALSE(p.floor.has_value());
  // A floor's normal is normalised, even a huge one.
  const AnimScript f = parse("floor (0, 0, -1e300) 2");
  EXPECT_EQ(f.parameters.floor->normal, Vec3(0, 0, -1));
}

TEST(AnimParser, PreserveVolumeDefaultsToOnePercentAndCanBeTurnedOff) {
  EXPECT_FALSE(parse("damping 0.5").parameters.preserveVolume.has_value());
  const AnimParameters d = parse("preserve volume").parameters;
  ASSERT_TRUE(d.preserveVolume.has_value());
  EXPECT_EQ(d.preserveVolume->tolerance, 0.01);
  EXPECT_EQ(d.preserveVolume->spacing, 0.0);
  const AnimParameters g = parse("preserve volume 0.02 spacing 0.1  damping 0.5").parameters;
  ASSERT_TRUE(g.preserveVolume.has_value());
  EXPECT_EQ(g.preserveVolume->tolerance, 0.02);
  EXPECT_EQ(g.preserveVolume->spacing, 0.1);
  EXPECT_EQ(g.physics.damping, (std::vector<double>{0.5}));
  EXPECT_FALSE(parse("preserve volume 0.02 preserve volume off").parameters.preserveVolume);
}

TEST(AnimParser, OverridesWinOverTheScript) {
  const std::vector<SourceText> overrides = {
      SourceText("--set", "firmness 0.3 0.2  knob exaggeration 0.5"),
      SourceText("--set", "firmness torso 0.1 0.2  firmness Dancer/head 0.6 0.6"),
      SourceText("--knob", "knob exaggeration -1")};
  const AnimScript s = parse(R"(firmness 0.5 0.5  knob exaggeration 0.9
object Dancer  firmness torso 0.9 0.9  times 1 3  plane torso (10, 0))",
                             overrides);
  EXPECT_EQ(s.parameters.firmness, (Firmness{0.3, 0.2}));
  EXPECT_EQ(s.parameters.knobs[static_cast<size_t>(Knob::Exaggeration)], -1.0);
  ASSERT_EQ(s.parameters.componentFirmness.size(), 2u);
  EXPECT_EQ(s.parameters.componentFirmness[0].first, comp("torso"));
  EXPECT_EQ(s.parameters.componentFirmness[0].second, (Firmness{0.1, 0.2}));
  EXPECT_EQ(s.parameters.componentFirmness[1].first, comp("head"));
  EXPECT_EQ(s.elements.size(), 1u);
}

const char* const kTwoObjects = R"(iso 0.5
object A
  component body
    point (0,0,0) POV 2 1
end
object B
  component body
    point (10,0,0) POV 2 1
    point (12,0,0) POV 2 1
  component arm
    point (0,0,0) POV 1 1
  joint arm attachedto body (1,0,0)
  anchor body (0,0,0)
end
)";

TEST(AnimParser, NamesResolveInTheCurrentObjectSection) {
  const Scene scene = test::sceneFromText(kTwoObjects);
  const AnimScript s = parseAnimation(SourceText("two.anim", R"(firmness B/arm 0.5 0.5
object A  times 1 2  translate body (1,0,0)
object B  times 3 4  plane arm (1,2)  translate A/body (0,1,0)  move body 1 (0,0,1)
)"),
                                      scene);
  ASSERT_EQ(s.elements.size(), 2u);
  EXPECT_EQ(s.elements[0].movements[0].component, scene.findComponent("A/body"));
  EXPECT_EQ(s.elements[1].movements[0].component, scene.findComponent("B/arm"));
  EXPECT_EQ(s.elements[1].movements[1].component, scene.findComponent("A/body"));
  EXPECT_EQ(s.elements[1].moves[0].component, scene.findComponent("B/body"));
  EXPECT_EQ(s.parameters.componentFirmness[0].first, scene.findComponent("B/arm"));
  try {  // Outside a section an unqualified name is ambiguous with several objects.
    parseAnimation(SourceText("two.anim", "firmness body 0.5 0.5"), scene);
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.location().column, 10);
    EXPECT_EQ(e.message(),
              "'body' needs its object here: write 'Object/body' or put the "
              "statement in an `object` section");
  }
}

// The `anim` code block of docs/animation-language.md whose first line starts with
// `firstLine` (tests/python/test_docs_blocks.py animates every such block too).
std::string docExample(const std::string& firstLine) {
  std::ifstream in(test::sourcePath("docs/animation-language.md"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string doc = buffer.str();
  const std::string fence = "```anim\n";
  const size_t at = doc.find(fence + firstLine);
  if (at == std::string::npos) return {};
  const size_t begin = at + fence.size();
  return doc.substr(begin, doc.find("```", begin) - begin);
}

TEST(AnimParser, TheDocumentsJumpIsFig411WithParameters) {
  const std::string text = docExample("frames 0 8");
  ASSERT_FALSE(text.empty());
  const AnimScript doc = parseAnimation(SourceText("doc.anim", text), dancer());
  const AnimScript fig = parse(kDancerJump);
  ASSERT_EQ(doc.elements.size(), fig.elements.size());
  for (size_t i = 0; i < doc.elements.size(); ++i) {
    const MotionElement &a = doc.elements[i], &b = fig.elements[i];
    EXPECT_EQ(a.first, b.first);
    EXPECT_EQ(a.last, b.last);
    ASSERT_EQ(a.movements.size(), b.movements.size()) << i;
    for (size_t k = 0; k < a.movements.size(); ++k) {
      EXPECT_EQ(a.movements[k].kind, b.movements[k].kind);
      EXPECT_EQ(a.movements[k].component, b.movements[k].component) << i << " " << k;
      EXPECT_EQ(a.movements[k].angles, b.movements[k].angles);
      EXPECT_EQ(a.movements[k].translation, b.movements[k].translation);
    }
  }
  EXPECT_EQ(doc.parameters.frames->last, 8);
  EXPECT_EQ(doc.parameters.knobs[static_cast<size_t>(Knob::FollowThrough)], 0.5);
}

// The Tripod of 3.5 with its motion table, as docs/animation-language.md shows it on
// examples/tripod.model.
TEST(AnimParser, TripodStyleMovesArePerFramePrimitiveTranslations) {
  const Scene tripod = test::loadExample("tripod.model");
  const std::string text = docExample("frames 0 75");
  ASSERT_FALSE(text.empty());
  const AnimScript s = parseAnimation(SourceText("tripod.anim", text), tripod);
  ASSERT_EQ(s.elements.size(), 7u);
  EXPECT_EQ(s.parameters.firmness, (Firmness{0.9, 0.8}));
  EXPECT_EQ(s.elements[0].moves[0].component, tripod.findComponent("Tripod/right_leg"));
  EXPECT_EQ(s.elements[0].moves[0].index, 0);
  EXPECT_EQ(s.elements[0].moves[0].perFrame, Vec3(0.1, 0, 0.05));
  EXPECT_EQ(s.elements[2].moves[0].component, tripod.findComponent("Tripod/trunkhead"));
  EXPECT_EQ(s.elements[2].first, 11);
  EXPECT_EQ(s.elements[5].moves[0].perFrame, Vec3(-0.05, -0.05, -0.15));
  EXPECT_EQ(s.lastElementFrame(), 75);
}

TEST(AnimParser, LoadAnimationReadsAFileOrThrowsIoError) {
  const std::string path = testing::TempDir() + "anim_parser_test.anim";
  {
    std::ofstream out(path);
    out << kDancerJump;
  }
  EXPECT_EQ(loadAnimation(path, dancer()).elements.size(), 7u);
  std::remove(path.c_str());
  EXPECT_THROW(loadAnimation(path, dancer()), IoError);
}

TEST(AnimParser, EmptyAndCommentOnlyScriptsHaveNoElements) {
  EXPECT_TRUE(parse("").elements.empty());
  EXPECT_TRUE(parse("# nothing\n  # at all\n").elements.empty());
  EXPECT_TRUE(parse("object Dancer end").elements.empty());
}

}  // namespace
}  // namespace clay::anim
