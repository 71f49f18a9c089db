// SPDX-License-Identifier: Apache-2.0
#include "pipeline/frame_numbering.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"
#include "pipeline/grid_selection.h"
#include "pipeline/progress_line.h"

namespace clay::pipeline {
namespace {

TEST(FrameNumbering, TheFileNumberIsTheAnimationFramePlusTheOffset) {
  EXPECT_EQ(fileNumber(0, 0), 0);
  EXPECT_EQ(fileNumber(0, 1001), 1001);
  EXPECT_EQ(fileNumber(29, 1001), 1030);
  EXPECT_EQ(fileNumber(5, -5), 0);
}

TEST(FrameNumbering, ANumberPastAnIntIsAUsageErrorNamingTheOffset) {
  constexpr int kMax = std::numeric_limits<int>::max();
  EXPECT_EQ(fileNumber(0, kMax), kMax);
  EXPECT_THROW(fileNumber(1, kMax), UsageError);
  EXPECT_THROW(fileNumber(std::numeric_limits<int>::min(), -1), UsageError);
  try {
    fileNumber(1, kMax);
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--frame-offset 2147483647"), std::string::npos);
  }
}

TEST(ProgressLine, TheFrameLineStartsWithItsFileNumber) {
  EXPECT_EQ(frameLine(1001, "out.1001.vdb in 0.5 s"), "frame 1001: out.1001.vdb in 0.5 s");
  EXPECT_EQ(frameLine(-3, "x"), "frame -3: x");
  EXPECT_STREQ(kFrameLinePattern, R"(^frame (-?\d+): )");
}

TEST(GridSelection, NamesAndAliasesRoundTrip) {
  EXPECT_EQ(gridNames(parseGrids({})),
            (std::vector<std::string>{"density", "surface", "vel", "component", "Cd"}));
  EXPECT_EQ(gridNames(parseGrids({"all"})), (std::vector<std::string>{"field", "density",
                                                                       "surface", "vel",
                                                                       "component", "Cd"}));
  EXPECT_EQ(gridNames(parseGrids({"velocity", "colour"})),
            (std::vector<std::string>{"vel", "Cd"}));
  EXPECT_EQ(gridNames(parseGrids({"surface"})), std::vector<std::string>{"surface"});
  EXPECT_THROW(parseGrids({"densty"}), UsageError);
}

}  // namespace
}  // namespace clay::pipeline
