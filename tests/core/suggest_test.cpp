#include "core/suggest.h"

#include <gtest/gtest.h>

#include "core/colour.h"

namespace clay {
namespace {

TEST(Suggest, EditDistanceCountsTypos) {
  EXPECT_EQ(editDistance("component", "component"), 0u);
  EXPECT_EQ(editDistance("compnent", "component"), 1u);
  EXPECT_EQ(editDistance("l_thihg", "l_thigh"), 1u);  // a transposition
  EXPECT_EQ(editDistance("Wheat", "wheat"), 0u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
}

TEST(Suggest, NearestNameOnlyForPlausibleTypos) {
  const std::vector<std::string> names = {"l_thigh", "r_thigh", "torso"};
  EXPECT_EQ(nearestName("l_thig", names), "l_thigh");
  EXPECT_EQ(nearestName("r_thihg", names), "r_thigh");
  EXPECT_FALSE(nearestName("elephant", names).has_value());
  EXPECT_EQ(didYouMean("trso", names), "; did you mean 'torso'?");
  EXPECT_EQ(didYouMean("xyzzy", names), "");
}

TEST(Colour, PovRayNamesWithColorsIncValues) {
  EXPECT_NEAR(povColour("Grey")->r, 0.752941, 1e-9);
  EXPECT_NEAR(povColour("Wheat")->b, 0.74902, 1e-9);
  EXPECT_NEAR(povColour("Flesh")->g, 0.80, 1e-9);
  EXPECT_NEAR(povColour("Brown")->r, 0.647059, 1e-9);
  EXPECT_NEAR(povColour("Gold")->g, 0.498039, 1e-9);
  EXPECT_NEAR(povColour("Gray50")->g, 0.5, 1e-12);
  EXPECT_EQ(povColour("wheat"), povColour("Wheat"));
  EXPECT_FALSE(povColour("Wheaty").has_value());
  EXPECT_GT(povColourNames().size(), 120u);
}

}  // namespace
}  // namespace clay
