// SPDX-License-Identifier: Apache-2.0
// Motion caches (anim/motion_cache.h, docs/motion-cache.md): round trips on the Dancer,
// complete-state frames, derived flesh components, random access, and the diagnostics of
// malformed caches.
#include "anim/motion_cache.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "tests/core/test_support.h"

namespace clay::anim {
namespace {

const Scene& dancer() {
  static const Scene scene = test::loadExample("dancer.model");
  return scene;
}

// Writes `text` to a file of the test's temporary directory and returns its path.
std::string writeCache(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "clay_motion_" + name + ".jsonl";
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

const std::string kHeader = R"({"model": "examples/dancer.model"})";

// One primitive's JSON, with optional extra members (", \"end\": [...]").
std::string prim(const std::string& component, int index, const std::string& center,
                 double radius = 2.0, double strength = 1.0, const std::string& extra = "") {
  return fmt::format(R"({{"component": "{}", "index": {}, "center": {}, "radius": {}, )"
                     R"("strength": {}{}}})",
                     component, index, center, radius, strength, extra);
}

std::string frameLine(int frame, const std::vector<std::string>& prims,
                      const std::string& extra = "") {
  std::string list;
  for (const auto& p : prims) list += (list.empty() ? "" : ", ") + p;
  return fmt::format(R"({{"frame": {}, "primitives": [{}]{}}})", frame, list, extra);
}

int count(const Scene& s, const std::string& name) {
  const int c = s.findComponent(name);
  EXPECT_GE(c, 0) << name;
  return c < 0 ? -1 : static_cast<int>(s.components[static_cast<size_t>(c)].primitiveCount);
}

const Primitive& primOf(const Scene& s, const std::string& name, std::uint32_t k) {
  const auto& c = s.components[static_cast<size_t>(s.findComponent(name))];
  return s.primitives[c.firstPrimitive + k];
}

void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.iso, b.iso);
  ASSERT_EQ(a.componentNames(), b.componentNames());
  EXPECT_EQ(a.blending, b.blending);
  ASSERT_EQ(a.primitives.size(), b.primitives.size());
  for (size_t i = 0; i < a.components.size(); ++i) {
    EXPECT_EQ(a.components[i].firstPrimitive, b.components[i].firstPrimitive);
    EXPECT_EQ(a.components[i].primitiveCount, b.components[i].primitiveCount);
  }
  for (size_t i = 0; i < a.primitives.size(); ++i) {
    const Primitive &p = a.primitives[i], &q = b.primitives[i];
    EXPECT_EQ(p.center, q.center);
    EXPECT_EQ(p.end, q.end);
    EXPECT_EQ(p.generator, q.generator);
    EXPECT_EQ(p.potential.kind(), q.potential.kind());
    EXPECT_EQ(p.radius(), q.radius());
    EXPECT_EQ(p.strength(), q.strength());
  }
}

TEST(MotionCache, RoundTripOfPositionsRadiiStrengthsSegmentsAndPotentials) {
  const std::string text =
      kHeader + "\n" +
      frameLine(
          1, {prim("Dancer/torso", 0, "[0.5, 6.25, -1]", 4.5, -0.5),
              prim("Dancer/head", 2, "[0, 13, 0]", 5, 1.2),
              prim("Dancer/head", 0, "[-1.5, 17.5, 0]", 5, 1.2,
                   R"(, "end": [1.5, 17.5, 0], "potential": "wyvill")"),
              prim("Dancer/l_hand", 7, "[1, 2, 3]", 1.5, 2,
                   R"(, "potential": "blinn", "blobbiness": 8)"),
              prim("Dancer/groin#2", 0, "[3, -7.5, 0]", 1, 1, R"(, "potential": "nishimura")")}) +
      "\n";
  MotionCache cache(dancer(), writeCache("roundtrip", text));
  EXPECT_EQ(cache.frames().first, 1);
  EXPECT_EQ(cache.frames().last, 1);
  EXPECT_EQ(cache.modelName(), "examples/dancer.model");
  EXPECT_EQ(cache.iso(), dancer().iso);
  EXPECT_EQ(cache.derivedComponentCount(), 0);
  const Scene s = cache.sceneAt(1);
  EXPECT_NO_THROW(s.validate());
  EXPECT_EQ(s.iso, 0.8);
  EXPECT_EQ(s.componentNames(), dancer().componentNames());
  EXPECT_EQ(s.blending, dancer().blending);
  EXPECT_EQ(s.primitives.size(), 5u);
  ASSERT_EQ(s.localPrimitives.size(), 5u);
  for (const auto& c : s.components) EXPECT_TRUE(c.world.isIdentity());

  ASSERT_EQ(count(s, "Dancer/head"), 2);  // sorted by index: 0 then 2
  const Primitive& seg = primOf(s, "Dancer/head", 0);
  EXPECT_EQ(seg.generator, GeneratorKind::Segment);
  EXPECT_EQ(seg.center, Vec3(-1.5, 17.5, 0));
  EXPECT_EQ(seg.end, Vec3(1.5, 17.5, 0));
  EXPECT_EQ(seg.potential.kind(), PotentialKind::Wyvill);
  const Primitive& head2 = primOf(s, "Dancer/head", 1);
  EXPECT_EQ(head2.generator, GeneratorKind::Point);
  EXPECT_EQ(head2.center, Vec3(0, 13, 0));
  EXPECT_EQ(head2.potential.kind(), PotentialKind::Pov);  // the model's
  EXPECT_EQ(head2.radius(), 5.0);
  EXPECT_EQ(head2.strength(), 1.2);

  const Primitive& torso = primOf(s, "Dancer/torso", 0);
  EXPECT_EQ(torso.center, Vec3(0.5, 6.25, -1));
  EXPECT_EQ(torso.radius(), 4.5);
  EXPECT_EQ(torso.strength(), -0.5);
  const Primitive& hand = primOf(s, "Dancer/l_hand", 0);  // index 7: gaps are allowed
  EXPECT_EQ(hand.potential.kind(), PotentialKind::Blinn);
  EXPECT_EQ(hand.potential.blobbiness(), 8.0);
  EXPECT_EQ(primOf(s, "Dancer/groin#2", 0).potential.kind(), PotentialKind::Nishimura);
  EXPECT_EQ(count(s, "Dancer/neck"), 0);
  for (size_t i = 0; i < s.primitives.size(); ++i) {
    EXPECT_EQ(s.primitives[i].center, s.localPrimitives[i].center);
  }
}

TEST(MotionCache, EachFrameIsTheCompleteState) {
  const std::string text =
      kHeader + "\n" +
      frameLine(1, {prim("Dancer/head", 0, "[0, 1, 0]"), prim("Dancer/torso", 0, "[0, 2, 0]")}) +
      "\n" + frameLine(2, {prim("Dancer/neck", 0, "[0, 3, 0]")}) + "\n" + frameLine(3, {}) + "\n";
  MotionCache cache(dancer(), writeCache("complete", text));
  const Scene one = cache.sceneAt(1), two = cache.sceneAt(2), three = cache.sceneAt(3);
  EXPECT_EQ(count(one, "Dancer/head"), 1);
  EXPECT_EQ(count(one, "Dancer/neck"), 0);
  EXPECT_EQ(count(two, "Dancer/head"), 0);  // not carried over from frame 1
  EXPECT_EQ(count(two, "Dancer/torso"), 0);
  EXPECT_EQ(count(two, "Dancer/neck"), 1);
  EXPECT_TRUE(three.primitives.empty());
  EXPECT_NO_THROW(three.validate());
}

TEST(MotionCache, KindBlobbinessAndGeneratorDefaultToTheModelsPrimitive) {
  const Scene bar = test::sceneFromText(
      "iso 0.5\nobject Bar\ncomponent a\n  segment (0,0,0) (1,0,0) Blinn 2 1 6\n"
      "  point (3,0,0) Wyvill 1 1\nend\n");
  const std::string header = R"({"model": "bar"})";
  MotionCache cache(
      bar,
      writeCache("defaults",
                 header + "\n" +
                     frameLine(1, {prim("Bar/a", 0, "[0, 1, 0]", 2, 1, R"(, "end": [1, 1, 0])"),
                                   prim("Bar/a", 1, "[3, 1, 0]"), prim("Bar/a", 2, "[5, 1, 0]")})));
  const Scene s = cache.sceneAt(1);
  ASSERT_EQ(s.primitives.size(), 3u);
  EXPECT_EQ(s.primitives[0].generator, GeneratorKind::Segment);
  EXPECT_EQ(s.primitives[0].potential.kind(), PotentialKind::Blinn);
  EXPECT_EQ(s.primitives[0].potential.blobbiness(), 6.0);
  EXPECT_EQ(s.primitives[1].generator, GeneratorKind::Point);
  EXPECT_EQ(s.primitives[1].potential.kind(), PotentialKind::Wyvill);
  EXPECT_EQ(s.primitives[2].potential.kind(), PotentialKind::Pov);  // no model primitive 2

  const std::string noEnd = header + "\n" + frameLine(1, {prim("Bar/a", 0, "[0, 1, 0]")});
  try {
    MotionCache bad(bar, writeCache("defaults_no_end", noEnd));
    FAIL() << "a model segment without \"end\" must be refused";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.location().line, 2);
    EXPECT_EQ(e.location().column, 29);
    EXPECT_NE(e.message().find("is a segment in the model"), std::string::npos) << e.what();
  }
}

TEST(MotionCache, DerivedFleshComponentsBlendWithTheirParentAndItsNeighbours) {
  const std::string text =
      kHeader + "\n" + frameLine(1, {prim("Dancer/head/strand#3", 0, "[0, 20, 0]", 0.5)}) + "\n" +
      frameLine(2, {prim("Dancer/head/flesh", 0, "[0, 15, 0]"),
                    prim("Dancer/head/strand#3", 0, "[0, 21, 0]", 0.5)}) +
      "\n" + frameLine(3, {prim("Dancer/torso/flesh", 1, "[0, 5, 0]")}) + "\n";
  MotionCache cache(dancer(), writeCache("derived", text));
  EXPECT_EQ(cache.derivedComponentCount(), 3);
  const size_t model = dancer().components.size();
  for (int f = 1; f <= 3; ++f) {
    const Scene s = cache.sceneAt(f);
    EXPECT_NO_THROW(s.validate());
    ASSERT_EQ(s.components.size(), model + 3);
    // Model components first, then derived ones in order of first appearance.
    EXPECT_EQ(s.components[model].name, "Dancer/head/strand#3");
    EXPECT_EQ(s.components[model + 1].name, "Dancer/head/flesh");
    EXPECT_EQ(s.components[model + 2].name, "Dancer/torso/flesh");
  }
  const Scene s = cache.sceneAt(2);
  EXPECT_EQ(count(s, "Dancer/head/flesh"), 1);
  EXPECT_EQ(count(s, "Dancer/torso/flesh"), 0);
  const int head = s.findComponent("Dancer/head"), flesh = s.findComponent("Dancer/head/flesh");
  const int strand = s.findComponent("Dancer/head/strand#3");
  const int torsoFlesh = s.findComponent("Dancer/torso/flesh");
  const SceneComponent& f = s.components[static_cast<size_t>(flesh)];
  EXPECT_EQ(f.definition, "flesh");
  EXPECT_EQ(s.components[static_cast<size_t>(strand)].definition, "strand#3");
  EXPECT_EQ(f.object, s.components[static_cast<size_t>(head)].object);
  EXPECT_FALSE(f.joint);
  EXPECT_EQ(f.colour.r, s.components[static_cast<size_t>(head)].colour.r);
  const auto& members = s.objects[static_cast<size_t>(f.object)].components;
  EXPECT_NE(std::find(members.begin(), members.end(), flesh), members.end());

  const BlendingGraph& g = s.blending;
  EXPECT_TRUE(g.blendable(flesh, head));
  EXPECT_TRUE(g.blendable(flesh, s.findComponent("Dancer/top_spine")));  // head blends with it
  EXPECT_TRUE(g.blendable(flesh, s.findComponent("Dancer/neck")));       // `blendable neck head`
  EXPECT_FALSE(g.blendable(flesh, s.findComponent("Dancer/torso")));     // the head does not
  EXPECT_TRUE(g.blendable(flesh, strand));                               // same parent
  EXPECT_FALSE(g.blendable(flesh, torsoFlesh));
  EXPECT_TRUE(g.blendable(torsoFlesh, s.findComponent("Dancer/torso")));
  EXPECT_TRUE(g.blendable(torsoFlesh, s.findComponent("Dancer/waist")));
  EXPECT_FALSE(g.blendable(torsoFlesh, head));
  // The model's own pairs are unchanged.
  for (const auto& [a, b] : dancer().blending.pairs()) EXPECT_TRUE(g.blendable(a, b));
  EXPECT_FALSE(g.blendable(head, s.findComponent("Dancer/torso")));
}

TEST(MotionCache, FramesInAnyOrderGiveTheSameScenes) {
  std::string text = kHeader + "\n";
  for (int f = 5; f <= 9; ++f) {
    text += frameLine(f, {prim("Dancer/head", 0, fmt::format("[{}, 17.5, 0]", f * 0.25)),
                          prim("Dancer/l_hand", 1, fmt::format("[-6, {}, 0]", -9.5 + f)),
                          prim("Dancer/l_hand/flesh", 0, "[-6, -8, 0]", 2.5, 0.5)}) +
            "\n";
  }
  const std::string path = writeCache("order", text);
  MotionCache inOrder(dancer(), path);
  ASSERT_EQ(inOrder.frames().first, 5);
  ASSERT_EQ(inOrder.frames().last, 9);
  std::vector<Scene> expected;
  for (int f = 5; f <= 9; ++f) expected.push_back(inOrder.sceneAt(f));
  MotionCache shuffled(dancer(), path);
  for (int f : {9, 5, 7, 6, 9, 8, 5}) {
    SCOPED_TRACE(f);
    expectSameScene(shuffled.sceneAt(f), expected[static_cast<size_t>(f - 5)]);
  }
  EXPECT_EQ(primOf(expected[2], "Dancer/head", 0).center.x(), 7 * 0.25);
  EXPECT_THROW(shuffled.sceneAt(4), ModelError);
  EXPECT_THROW(shuffled.sceneAt(10), ModelError);
}

TEST(MotionCache, HeaderIsoOverridesTheModels) {
  const std::string text = R"({"model": "dancer", "iso": 0.6})"
                           "\n" +
                           frameLine(1, {prim("Dancer/head", 0, "[0, 0, 0]")});
  MotionCache cache(dancer(), writeCache("iso", text));
  EXPECT_EQ(cache.iso(), 0.6);
  EXPECT_EQ(cache.sceneAt(1).iso, 0.6);
}

TEST(MotionCache, ChangedHintsAndConnectionsAreParsed) {
  const std::string text =
      R"({"model": "dancer", "connections": [{"a": ["Dancer/head", 0], "b": ["Dancer/neck", 0], )"
      R"("r_min": 1.0, "r_max": 2.5}]})"
      "\n" +
      frameLine(1, {prim("Dancer/head", 0, "[0, 0, 0]")}) + "\n" +
      frameLine(2, {prim("Dancer/head", 0, "[0, 1, 0]")},
                R"(, "changed": [["Dancer/head", 0], ["Dancer/head/flesh", 3]])") +
      "\n";
  MotionCache cache(dancer(), writeCache("changed", text));
  ASSERT_EQ(cache.connections().size(), 1u);
  const MotionConnection& c = cache.connections()[0];
  EXPECT_EQ(c.a, "Dancer/head");
  EXPECT_EQ(c.aIndex, 0);
  EXPECT_EQ(c.b, "Dancer/neck");
  EXPECT_EQ(c.rMin, 1.0);
  EXPECT_EQ(c.rMax, 2.5);
  // The "changed" hint names a model component and a derived one: both check out.
  EXPECT_NO_THROW(cache.sceneAt(2).validate());
}

TEST(MotionCache, BlankLinesCarriageReturnsAndAMissingFinalNewline) {
  const std::string text = "\n" + kHeader + "\r\n\r\n" +
                           frameLine(-2, {prim("Dancer/head", 0, "[0, 0, 0]")}) + "\r\n   \n" +
                           frameLine(-1, {prim("Dancer/head", 0, "[1, 0, 0]")});
  MotionCache cache(dancer(), writeCache("blank", text));
  EXPECT_EQ(cache.frames().first, -2);
  EXPECT_EQ(cache.frames().count(), 2);
  EXPECT_EQ(cache.sceneAt(-1).primitives.at(0).center.x(), 1.0);
  EXPECT_EQ(cache.sceneAt(-2).primitives.at(0).center.x(), 0.0);
}

TEST(MotionCache, ManyFramesAreIndexedNotLoaded) {
  std::string text = kHeader + "\n";
  for (int f = 0; f < 2000; ++f) {
    text += frameLine(f, {prim("Dancer/torso", 0, fmt::format("[{}, 0, 0]", f)),
                          prim("Dancer/head", f % 7, "[0, 1, 0]")}) +
            "\n";
  }
  MotionCache cache(dancer(), writeCache("many", text));
  EXPECT_EQ(cache.frames().count(), 2000);
  for (int f : {1999, 0, 1234, 77}) {
    EXPECT_EQ(primOf(cache.sceneAt(f), "Dancer/torso", 0).center.x(), f);
  }
}

TEST(MotionCache, UnreadableFilesAreIoErrors) {
  EXPECT_THROW(MotionCache(dancer(), testing::TempDir() + "no/such/cache.jsonl"), IoError);
  EXPECT_THROW(MotionCache(dancer(), testing::TempDir()), IoError);
}

TEST(MotionCache, BundledExampleLoadsAndEveryFrameValidates) {
  MotionCache cache(dancer(), test::sourcePath("examples/dancer-sway.motion.jsonl"));
  EXPECT_GE(cache.frames().count(), 3);
  EXPECT_LE(cache.frames().count(), 5);
  EXPECT_EQ(cache.derivedComponentCount(), 0);
  for (int f = cache.frames().first; f <= cache.frames().last; ++f) {
    SCOPED_TRACE(f);
    const Scene s = cache.sceneAt(f);
    EXPECT_NO_THROW(s.validate());
    ASSERT_EQ(s.primitives.size(), dancer().primitives.size());
    for (size_t c = 0; c < s.components.size(); ++c) {
      EXPECT_EQ(s.components[c].primitiveCount, dancer().components[c].primitiveCount);
    }
  }
  // The first frame is the rest pose: the model's world primitives.
  const Scene first = cache.sceneAt(cache.frames().first);
  for (size_t i = 0; i < first.primitives.size(); ++i) {
    EXPECT_NEAR((first.primitives[i].center - dancer().primitives[i].center).norm(), 0.0, 1e-9);
    EXPECT_EQ(first.primitives[i].radius(), dancer().primitives[i].radius());
  }
  // Only the arms move.
  const Scene mid = cache.sceneAt(cache.frames().first + 2);
  const int torso = dancer().findComponent("Dancer/torso");
  const int hand = dancer().findComponent("Dancer/l_hand");
  const auto& t = dancer().components[static_cast<size_t>(torso)];
  const auto& h = dancer().components[static_cast<size_t>(hand)];
  EXPECT_EQ(mid.primitives[t.firstPrimitive].center, dancer().primitives[t.firstPrimitive].center);
  EXPECT_GT((mid.primitives[h.firstPrimitive].center - dancer().primitives[h.firstPrimitive].center)
                .norm(),
            0.5);
}

// --- Malformed caches: each gives one diagnostic at one place. ---

struct BadCache {
  const char* name;
  std::string text;
  int line;
  int column;
  std::string message;  // a substring of the message
};

std::string frame1(const std::string& body) {
  return kHeader + "\n" + R"({"frame": 1, "primitives": [)" + body + "]}\n";
}
const std::string kHead0 = R"({"component": "Dancer/head", "index": 0, )";

std::vector<BadCache> badCaches() {
  const std::string ok = frameLine(1, {prim("Dancer/head", 0, "[0, 0, 0]")});
  return {
      {"empty_file", "", 1, 1, "empty motion cache: expected a header line"},
      {"blank_lines_only", "\n  \n\n", 1, 1, "empty motion cache: expected a header line"},
      {"header_bad_json", R"({"model": "dancer", "iso": })", 1, 28, "invalid JSON"},
      {"header_not_an_object", R"(["dancer"])", 1, 1,
       "expected the header line to be an object {\"model\": NAME, \"iso\": VALUE}, found an "
       "array of 1 element(s)"},
      {"missing_header", ok + "\n", 1, 1,
       "expected a header line {\"model\": NAME, ...} before the frames, found a frame line"},
      {"header_without_model", R"({"iso": 0.5})", 1, 1,
       "expected \"model\" (a string) in the header line"},
      {"header_model_not_a_string", R"({"model": 3})", 1, 2,
       "expected \"model\" to be a string, found 3"},
      {"header_iso_negative", R"({"model": "d", "iso": -0.5})", 1, 16,
       "expected \"iso\" to be a positive number, found -0.5"},
      {"header_key_typo", R"({"modle": "d"})", 1, 2,
       "unknown key \"modle\" in the header line; did you mean \"model\"?"},
      {"connection_r_max_below_r_min",
       R"({"model": "d", "connections": [{"a": ["Dancer/head", 0], "b": ["Dancer/neck", 0], )"
       R"("r_min": 2, "r_max": 1}]})",
       1, 95, "expected \"r_max\" >= \"r_min\" (2), found 1"},
      {"connection_unknown_component",
       R"({"model": "d", "connections": [{"a": ["Dancer/nek", 0], "b": ["Dancer/neck", 0], )"
       R"("r_min": 0, "r_max": 1}]})",
       1, 33, "unknown component 'Dancer/nek'; did you mean 'Dancer/neck'?"},
      {"no_frames", kHeader + "\n", 2, 1, "expected a frame line"},
      {"frame_bad_json", kHeader + "\n" + R"({"frame": 1, "primitives": [}])" + "\n", 2, 29,
       "invalid JSON"},
      {"truncated_last_line", kHeader + "\n" + ok + "\n" + R"({"frame": 2, "primitives": [{"comp)",
       3, 35, "invalid JSON: the line ends inside a value (is the file truncated?)"},
      {"binary_garbage", kHeader + "\n\x01\xff\xfe\x80garbage\n", 2, 1, "invalid JSON"},
      {"nul_byte", kHeader + "\n" + std::string(R"({"frame": 1,)") + '\0' + "}\n", 2, 13,
       "invalid JSON: a NUL byte"},
      {"frame_not_an_object", kHeader + "\n[1, 2]\n", 2, 1,
       "expected a frame line to be an object {\"frame\": N, \"primitives\": [...]}, found an "
       "array of 2 element(s)"},
      {"frame_missing", kHeader + "\n" + R"({"primitives": []})" + "\n", 2, 1,
       "expected \"frame\" (an integer) in a frame line"},
      {"frame_as_string", kHeader + "\n" + R"({"frame": "1", "primitives": []})" + "\n", 2, 2,
       "expected \"frame\" to be an integer, found the string \"1\""},
      {"frame_too_large", kHeader + "\n" + R"({"frame": 3000000000, "primitives": []})" + "\n", 2,
       2, "expected \"frame\" to be an integer from -1073741824 to 1073741823, found 3000000000"},
      {"primitives_not_an_array", kHeader + "\n" + R"({"frame": 1, "primitives": {}})" + "\n", 2,
       14, "expected \"primitives\" to be an array, found an object"},
      {"primitive_not_an_object", frame1("1"), 2, 29,
       "expected primitives[0] to be an object {\"component\": ..., \"index\": ..., ...}, found 1"},
      {"missing_radius", frame1(kHead0 + R"("center": [0, 0, 0], "strength": 1})"), 2, 29,
       "expected \"radius\" (a positive number) in primitives[0]"},
      {"negative_radius", frame1(kHead0 + R"("center": [0, 0, 0], "radius": -1, "strength": 1})"),
       2, 91, "expected \"radius\" to be a positive number, found -1"},
      {"nan_radius_as_string",
       frame1(kHead0 + R"("center": [0, 0, 0], "radius": "NaN", "strength": 1})"), 2, 91,
       "expected \"radius\" to be a positive number, found the string \"NaN\""},
      {"radius_out_of_range",
       frame1(kHead0 + R"("center": [0, 0, 0], "radius": 1e200, "strength": 1})"), 2, 91,
       "radius of influence 1e+200 is out of range"},
      {"zero_strength", frame1(kHead0 + R"("center": [0, 0, 0], "radius": 1, "strength": 0})"), 2,
       104, "expected \"strength\" to be a non-zero number, found 0"},
      {"huge_number", frame1(kHead0 + R"("center": [0, 1e999, 0], "radius": 1, "strength": 1})"), 2,
       84, "invalid JSON: a number too large for a double"},
      {"center_of_two", frame1(kHead0 + R"("center": [0, 0], "radius": 1, "strength": 1})"), 2, 70,
       "expected \"center\" to be [x, y, z], found an array of 2 element(s)"},
      {"center_with_null",
       frame1(kHead0 + R"("center": [0, null, 0], "radius": 1, "strength": 1})"), 2, 70,
       "expected \"center\"[1] to be a number, found null"},
      {"unknown_component_typo", frame1(prim("Dancer/haed", 0, "[0, 0, 0]")), 2, 30,
       "unknown component 'Dancer/haed'; did you mean 'Dancer/head'?"},
      {"unknown_derived_parent", frame1(prim("Dancer/haed/flesh", 0, "[0, 0, 0]")), 2, 30,
       "unknown component 'Dancer/haed/flesh'; did you mean 'Dancer/head/flesh'?"},
      {"unknown_component_far", frame1(prim("Robot/arm", 0, "[0, 0, 0]")), 2, 30,
       "unknown component 'Robot/arm' (expected a model component such as 'Dancer/head'"},
      {"negative_index", frame1(prim("Dancer/head", -1, "[0, 0, 0]")), 2, 58,
       "expected \"index\" to be a non-negative integer, found -1"},
      {"duplicate_index",
       frame1(prim("Dancer/head", 1, "[0, 0, 0]") + ", " + prim("Dancer/neck", 1, "[0, 0, 0]") +
              ", " + prim("Dancer/head", 1, "[1, 0, 0]")),
       2, 240, "duplicate index 1 for component 'Dancer/head' (also in primitives[0])"},
      {"unknown_potential",
       frame1(prim("Dancer/head", 0, "[0, 0, 0]", 1, 1, R"(, "potential": "POV")")), 2, 119,
       "unknown potential \"POV\"; did you mean \"pov\"?"},
      {"blobbiness_without_blinn",
       frame1(prim("Dancer/head", 0, "[0, 0, 0]", 1, 1, R"(, "blobbiness": 3)")), 2, 119,
       "\"blobbiness\" applies to the \"blinn\" potential only"},
      {"primitive_key_typo", frame1(kHead0 + R"("center": [0, 0, 0], "radius": 1, "strenght": 1})"),
       2, 104, "unknown key \"strenght\" in primitives[0]; did you mean \"strength\"?"},
      {"changed_entry_of_one",
       kHeader + "\n" + R"({"frame": 1, "primitives": [], )" + R"("changed": [["Dancer/head"]]})" +
           "\n",
       2, 44, "expected changed[0] to be [\"Obj/comp\", index], found an array of 1 element(s)"},
      {"frames_not_increasing", kHeader + "\n" + ok + "\n" + ok + "\n", 3, 2,
       "expected a frame number greater than 1 (line 2), found 1: frames must increase strictly"},
      {"missing_frame",
       kHeader + "\n" + frameLine(5, {}) + "\n" + frameLine(6, {}) + "\n" + frameLine(8, {}) +
           "\n" + frameLine(9, {}) + "\n",
       4, 2, "frame 7 is missing (frames go from 5 to 9)"},
      {"missing_frames", kHeader + "\n" + frameLine(1, {}) + "\n" + frameLine(4, {}) + "\n", 3, 2,
       "frames 2 to 3 are missing (frames go from 1 to 4)"},
  };
}

class MotionCacheBad : public testing::TestWithParam<BadCache> {};

TEST_P(MotionCacheBad, ReportsTheExpectedDiagnostic) {
  const BadCache& c = GetParam();
  const std::string path = writeCache(std::string("bad_") + c.name, c.text);
  try {
    MotionCache cache(dancer(), path);
    FAIL() << "opened without error; expected " << c.message;
  } catch (const ScriptError& e) {
    SCOPED_TRACE(e.what());
    EXPECT_EQ(e.location().file, path);
    EXPECT_EQ(e.location().line, c.line);
    EXPECT_EQ(e.location().column, c.column);
    EXPECT_NE(e.message().find(c.message), std::string::npos)
        << "message: " << e.message() << "\nexpected to contain: " << c.message;
    const std::string prefix = fmt::format("{}:{}:{}: ", path, c.line, c.column);
    EXPECT_EQ(std::string(e.what()).compare(0, prefix.size(), prefix), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(MotionCache, MotionCacheBad, testing::ValuesIn(badCaches()),
                         [](const testing::TestParamInfo<BadCache>& p) { return p.param.name; });

TEST(MotionCache, AtLeastFifteenBadCaches) {
  EXPECT_GE(badCaches().size(), 15u);
}

// Never crash or hang: deep nesting, and every prefix and many corruptions of a valid cache
// either open or throw a clay::Error.
TEST(MotionCache, DeepNestingIsAnError) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string text =
      kHeader + "\n" + R"({"frame": 1, "primitives": [], "changed": [)" + deep + "]}\n";
  EXPECT_THROW(MotionCache(dancer(), writeCache("deep", text)), ScriptError);
}

TEST(MotionCache, TruncatedAndCorruptedCachesNeverCrash) {
  const std::string valid =
      R"({"model": "d", "iso": 0.7, "connections": [{"a": ["Dancer/head", 0], )"
      R"("b": ["Dancer/neck", 0], "r_min": 0, "r_max": 1}]})"
      "\n" +
      frameLine(1,
                {prim("Dancer/head", 0, "[0, 1, 2]", 2, 1, R"(, "end": [1, 1, 2])"),
                 prim("Dancer/head/flesh", 2, "[0, 1, 2]", 2, 1, R"(, "potential": "blinn")")},
                R"(, "changed": [["Dancer/head", 0]])") +
      "\n" + frameLine(2, {prim("Dancer/neck", 0, "[0, 0, 0]")}) + "\n";
  auto tryOpen = [&](const std::string& text) {
    try {
      MotionCache cache(dancer(), writeCache("fuzz", text));
      for (int f = cache.frames().first; f <= cache.frames().last; ++f) {
        cache.sceneAt(f).validate();
      }
    } catch (const Error&) {
    }
  };
  // Every few bytes, not every byte: each case writes a file, slow on a busy disk.
  for (size_t n = 0; n <= valid.size(); n += 3) tryOpen(valid.substr(0, n));
  std::mt19937 random(1996);
  const std::string junk = "{}[]\",:0-9eE.\\ \n\x01\xff";
  for (int k = 0; k < 200; ++k) {
    std::string text = valid;
    for (int e = 0; e < 3; ++e) {
      const size_t at = random() % text.size();
      text[at] = junk[random() % junk.size()];
    }
    tryOpen(text);
  }
}

}  // namespace
}  // namespace clay::anim
