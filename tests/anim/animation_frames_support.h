// SPDX-License-Identifier: Apache-2.0
// Helpers of the animation tests that compare frames bit for bit: scripts from the examples'
// texts, edited, and frames with the reports of their simulation.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "anim/anim_parser.h"
#include "anim/animation.h"
#include "tests/core/test_support.h"

namespace clay::anim::test {

using clay::test::loadExample;
using clay::test::sourcePath;

inline std::string exampleText(const std::string& anim) {
  std::ifstream in(sourcePath("examples/" + anim));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline AnimScript parsed(const Scene& model, const std::string& text,
                         const std::vector<std::string>& sets = {}) {
  std::vector<SourceText> overrides;
  for (const auto& s : sets) overrides.emplace_back("--set", s);
  return parseAnimation(SourceText("edited.anim", text), model, overrides);
}

// `text` with its only occurrence of `from` replaced by `to`.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// A frame as sceneAt gives it, with the report of its simulation.
struct Frame {
  Scene scene;
  AnimationFrameReport report;
};

inline Frame frameOf(AnimationSource& source, int f) {
  Scene s = source.sceneAt(f);
  return {std::move(s), source.lastReport()};
}

inline void expectSameFrame(const Frame& a, const Frame& b, int frame) {
  ASSERT_EQ(a.scene.primitives.size(), b.scene.primitives.size()) << "frame " << frame;
  for (size_t i = 0; i < a.scene.primitives.size(); ++i) {
    const Primitive& p = a.scene.primitives[i];
    const Primitive& q = b.scene.primitives[i];
    ASSERT_EQ(p.generator, q.generator) << "frame " << frame << " primitive " << i;
    ASSERT_EQ(p.center, q.center) << "frame " << frame << " primitive " << i;
    ASSERT_EQ(p.end, q.end) << "frame " << frame << " primitive " << i;
    ASSERT_EQ(p.potential.kind(), q.potential.kind());
    ASSERT_EQ(p.radius(), q.radius()) << "frame " << frame << " primitive " << i;
    ASSERT_EQ(p.strength(), q.strength()) << "frame " << frame << " primitive " << i;
    ASSERT_EQ(p.potential.blobbiness(), q.potential.blobbiness());
  }
  ASSERT_EQ(a.scene.components.size(), b.scene.components.size());
  for (size_t c = 0; c < a.scene.components.size(); ++c) {
    ASSERT_EQ(a.scene.components[c].name, b.scene.components[c].name);
    ASSERT_EQ(a.scene.components[c].firstPrimitive, b.scene.components[c].firstPrimitive);
  }
  const AnimationFrameReport& r = a.report;
  const AnimationFrameReport& s = b.report;
  EXPECT_EQ(r.frame, s.frame);
  EXPECT_EQ(r.coherenceMoved, s.coherenceMoved) << "frame " << frame;
  EXPECT_EQ(r.breached, s.breached) << "frame " << frame;
  EXPECT_EQ(r.floorLifted, s.floorLifted) << "frame " << frame;
  EXPECT_EQ(r.kineticEnergy, s.kineticEnergy) << "frame " << frame;
  EXPECT_EQ(r.changed, s.changed) << "frame " << frame;
  ASSERT_EQ(r.volume.has_value(), s.volume.has_value());
  if (r.volume) {
    EXPECT_EQ(r.volume->before, s.volume->before) << "frame " << frame;
    EXPECT_EQ(r.volume->after, s.volume->after) << "frame " << frame;
  }
}

}  // namespace clay::anim::test
