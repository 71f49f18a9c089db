// SPDX-License-Identifier: Apache-2.0
#include "io/frame_pattern.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace clay {
namespace {

TEST(FramePattern, HashesPadToTheirCount) {
  EXPECT_EQ(io::FramePattern("out/dancer.####.vdb", false).path(7), "out/dancer.0007.vdb");
  EXPECT_EQ(io::FramePattern("out/dancer.####.vdb", false).path(12345), "out/dancer.12345.vdb");
  EXPECT_EQ(io::FramePattern("d_##.vdb", false).path(3), "d_03.vdb");
}

TEST(FramePattern, OneHashDoesNotPad) {
  EXPECT_EQ(io::FramePattern("dancer.#.vdb", false).path(7), "dancer.7.vdb");
}

TEST(FramePattern, PrintfStyle) {
  EXPECT_EQ(io::FramePattern("dancer.%04d.vdb", false).path(42), "dancer.0042.vdb");
  EXPECT_EQ(io::FramePattern("dancer.%d.vdb", false).path(42), "dancer.42.vdb");
}

TEST(FramePattern, NegativeFramesKeepTheirSign) {
  EXPECT_EQ(io::FramePattern("d.####.vdb", false).path(-3), "d.-0003.vdb");
}

TEST(FramePattern, PlainNameOnlyForOneFrame) {
  EXPECT_EQ(io::FramePattern("dancer.vdb", true).path(1), "dancer.vdb");
  EXPECT_THROW(io::FramePattern("dancer.vdb", false), Error);
}

TEST(FramePattern, RejectsMisplacedOrRepeatedTokens) {
  EXPECT_THROW(io::FramePattern("dancer.####.bgeo", false), Error);
  EXPECT_THROW(io::FramePattern("####/dancer.vdb", false), Error);
  EXPECT_THROW(io::FramePattern("d.####_x.vdb", false), Error);
  EXPECT_THROW(io::FramePattern("d.##.##.vdb", false), Error);
  try {
    io::FramePattern("d.##.x.vdb", false);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("right before .vdb"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace clay
