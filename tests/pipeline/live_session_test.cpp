// SPDX-License-Identifier: Apache-2.0
// The live authoring loop's session (pipeline/live_session.h) with an animation script: a
// save simulates only from the first frame the edit can change, the frames before it taken
// over from the previous version; a set-up or model edit simulates everything again.
#include "pipeline/live_session.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/support/temp_dir.h"

namespace clay::pipeline {
namespace {

const char* const kModel = R"(iso 0.5
object Left colour Blue
  component ball
    point (-3,0,0) POV 1 1
end
object Right colour Green
  component ball
    point (3,0,0) POV 1 1
end
)";

const char* const kAnim = R"(object Right
frames 0 6
times 1 4
  translate ball (0,0.2,0)
times 3 6
  translate ball (0.1,0,0)
end
)";

class LiveSessionAnim : public test::TempDirTest {
 protected:
  void write(const std::string& name, const std::string& text) {
    std::ofstream(path(name), std::ios::binary) << text;
  }
  // The balls and their animation, written as given.
  FrameInputOptions options(const std::string& model = kModel, const std::string& anim = kAnim) {
    write("balls.model", model);
    write("balls.anim", anim);
    FrameInputOptions o;
    o.input = path("balls.model");
    o.anim = path("balls.anim");
    o.voxel = 0.1;
    return o;
  }
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }
};

// Frame 6 of a session opened on the scripts as they are now.
Scene freshFrame(const FrameInputOptions& o) {
  LiveSession fresh(o);
  return *fresh.frame(6).scene;
}

void expectSameScene(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.primitives.size(), b.primitives.size());
  for (size_t i = 0; i < a.primitives.size(); ++i) {
    EXPECT_EQ(a.primitives[i].center, b.primitives[i].center) << i;
    EXPECT_EQ(a.primitives[i].radius(), b.primitives[i].radius()) << i;
  }
}

TEST_F(LiveSessionAnim, AnElementEditSimulatesFromItsFirstFrameOnly) {
  const FrameInputOptions o = options();
  LiveSession session(o);
  EXPECT_FALSE(session.frame(6).animation);  // reported on reloads only
  write("balls.anim", replaced(kAnim, "translate ball (0.1,0,0)", "translate ball (0.2,0,0)"));
  const LiveFrame edited = session.reload(6);
  ASSERT_TRUE(edited.animation);
  EXPECT_EQ(edited.animation->framesKept, 3);
  EXPECT_EQ(edited.animation->framesSimulated, 4);  // frames 3 to 6
  EXPECT_EQ(edited.animation->edit, "the elements from frame 3 on changed");
  expectSameScene(*edited.scene, freshFrame(o));
}

TEST_F(LiveSessionAnim, AParameterOrModelEditSimulatesEveryFrameAgain) {
  const FrameInputOptions o = options();
  LiveSession session(o);
  session.frame(6);
  write("balls.anim", "damping 0.6\n" + std::string(kAnim));
  const LiveFrame parameter = session.reload(6);
  ASSERT_TRUE(parameter.animation);
  EXPECT_EQ(parameter.animation->framesKept, 0);
  EXPECT_EQ(parameter.animation->framesSimulated, 7);
  EXPECT_EQ(parameter.animation->edit, "the parameters changed");
  write("balls.model", replaced(kModel, "point (-3,0,0) POV 1 1", "point (-3,0,0) POV 1.2 1"));
  const LiveFrame model = session.reload(6);
  ASSERT_TRUE(model.animation);
  EXPECT_EQ(model.animation->framesKept, 0);
  EXPECT_EQ(model.animation->framesSimulated, 7);
  EXPECT_EQ(model.animation->edit, "the model changed");
  expectSameScene(*model.scene, freshFrame(o));
  // Saved again unchanged: only the frame shown is made again, from the states kept.
  const LiveFrame same = session.reload(6);
  EXPECT_EQ(same.animation->framesKept, 7);
  EXPECT_EQ(same.animation->framesSimulated, 0);
  EXPECT_EQ(same.animation->edit, "nothing changed");
}

}  // namespace
}  // namespace clay::pipeline
