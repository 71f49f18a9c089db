// SPDX-License-Identifier: Apache-2.0
#include "frames/frame_write_queue.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "frames/frame_reader.h"
#include "tests/core/test_support.h"
#include "tests/vdb/vdb_test_support.h"
#include "vdb/frame_sampler.h"

namespace clay {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("clay-queue-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A bake's frames through the queue, each updated while the one before is written: every
// file reads back as the frame it was pushed as, and `done` comes in order.
TEST(FrameWriteQueue, FramesWrittenBesideTheNextAreThoseFrames) {
  const fs::path dir = tempDir("order");
  vdb::SamplerOptions o(0.1);
  o.policy = vdb::UpdatePolicy::Incremental;
  vdb::FrameSampler sampler(o);
  Scene scene = test::loadExample("collision-two.model");
  std::vector<frames::Frame> want;
  std::vector<int> done;
  {
    frames::FrameWriteQueue queue(true);
    for (int f = 0; f < 4; ++f) {
      if (f > 0) scene.primitives[0].center.x() += 0.25;
      sampler.update(scene);
      vdb::FrameSampler full(o);
      full.sampleFull(scene);
      want.push_back(full.frame());
      queue.push((dir / (std::to_string(f) + ".vdb")).string(), sampler.frame(), {},
                 [&done, f](const frames::WrittenFrame& w) {
                   EXPECT_GT(w.bytes, 0u);
                   done.push_back(f);
                 });
    }
    queue.drain();
  }
  EXPECT_EQ(done, (std::vector<int>{0, 1, 2, 3}));
  for (int f = 0; f < 4; ++f) {
    const frames::Frame got = frames::readFrame((dir / (std::to_string(f) + ".vdb")).string());
    EXPECT_TRUE(test::sameFrame(got, want[size_t(f)])) << "frame " << f;
  }
}

// A write that fails is reported by the next push or drain, and nothing is left behind.
TEST(FrameWriteQueue, AFailedWriteIsReportedAndLeavesNoFile) {
  vdb::FrameSampler sampler{vdb::SamplerOptions(0.2)};
  sampler.sampleFull(test::loadExample("collision-two.model"));
  const fs::path dir = tempDir("fail");
  const std::string bad = (dir / "no-such-dir" / "f.vdb").string();
  for (bool overlap : {true, false}) {
    frames::FrameWriteQueue queue(overlap);
    int calls = 0;
    const auto count = [&calls](const frames::WrittenFrame&) { ++calls; };
    if (overlap) {
      queue.push(bad, sampler.frame(), {}, count);
      EXPECT_THROW(queue.drain(), IoError);
    } else {
      EXPECT_THROW(queue.push(bad, sampler.frame(), {}, count), IoError);
    }
    queue.drain();  // nothing pending any more
    EXPECT_EQ(calls, 0);
    EXPECT_FALSE(fs::exists(dir / "no-such-dir"));
  }
}

}  // namespace
}  // namespace clay
