// SPDX-License-Identifier: Apache-2.0
#include "core/suggest.h"

#include <gtest/gtest.h>

#include <random>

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

// The banded distance agrees with the full one wherever it is within the limit, on random
// strings of a small alphabet (many near-misses, transpositions included).
TEST(Suggest, BoundedEditDistanceIsTheDistanceWithinItsLimit) {
  std::mt19937 random(14);
  const auto word = [&] {
    std::string w(random() % 12, 'a');
    for (char& c : w) c = static_cast<char>("abcA"[random() % 4]);
    return w;
  };
  for (int trial = 0; trial < 20000; ++trial) {
    const std::string a = word(), b = word();
    const size_t limit = random() % 6;
    const size_t full = editDistance(a, b);
    EXPECT_EQ(boundedEditDistance(a, b, limit), full <= limit ? full : limit + 1)
        << a << " " << b << " " << limit;
  }
}

// The fault run's 600 names of 1000 characters took 5.5 s in the "did you mean" search
// (1000 names of 3000 characters, over 120 s): bounded comparisons take milliseconds.
TEST(Suggest, LongNamesAreComparedInLinearTime) {
  std::mt19937 random(7);
  std::vector<std::string> names(1000, std::string(3000, 'a'));
  for (auto& n : names) {
    for (char& c : n) c = static_cast<char>('a' + random() % 2);
  }
  std::string typo = names[777];
  typo[1500] = typo[1500] == 'a' ? 'b' : 'a';
  // Quadratic comparisons would take minutes here; the test's timeout catches them.
  EXPECT_EQ(nearestName(typo, names), names[777]);
  EXPECT_FALSE(nearestName(std::string(3000, 'c'), names).has_value());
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
