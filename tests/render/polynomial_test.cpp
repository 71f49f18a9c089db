// SPDX-License-Identifier: Apache-2.0
// The exact renderer's root finder (render/polynomial.h): every sign change of low-degree
// polynomials, including close pairs that a Bernstein exclusion with too little margin
// would hide, checked against closed forms and against dense sampling.
#include "render/polynomial.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace clay::render {
namespace {

// prod (x - r_i) for the given roots, times k.
Polynomial fromRoots(const std::vector<double>& roots, double k = 1.0) {
  Polynomial p;
  p.c[0] = k;
  for (double r : roots) {
    Polynomial f;
    f.degree = 1;
    f.c[0] = -r;
    f.c[1] = 1;
    p = p.times(f);
  }
  return p;
}

TEST(Polynomial, FindsEverySignChangeOfAQuartic) {
  const Polynomial p = fromRoots({1, 2, 3, 4});
  std::vector<double> roots;
  signChanges(p, 0, 5, roots);
  ASSERT_EQ(roots.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(roots[size_t(i)], i + 1, 1e-14);
  roots.clear();
  signChanges(p, 1.5, 3.5, roots);  // only the two inside the interval
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_NEAR(roots[0], 2, 1e-14);
  EXPECT_NEAR(firstSignChange(p, 1.5, 3.5), 2, 1e-14);
  EXPECT_EQ(firstSignChange(p, 4.5, 9), std::numeric_limits<double>::infinity());
}

TEST(Polynomial, SeparatesAClosePairWhoseDipIsFarAboveRounding) {
  // (x - 1)(x - 1 - 1e-6): the dip, -2.5e-13, is tiny but far above the evaluation's
  // rounding; the Bernstein test must not declare the interval sign-constant.
  const Polynomial q = fromRoots({1, 1 + 1e-6});
  std::vector<double> roots;
  signChanges(q, 0, 2, roots);
  ASSERT_EQ(roots.size(), 2u);
  // The coefficients' rounding (1e-16) moves roots this close by ~1e-16 / p' = 1e-10.
  EXPECT_NEAR(roots[1] - roots[0], 1e-6, 1e-9);
  // The same pair inside a quartic, which is where the ray tracer meets it.
  const Polynomial p = fromRoots({1, 1 + 1e-6, -3, 7}, -0.25);
  EXPECT_NEAR(firstSignChange(p, 0, 2), 1, 1e-9);
}

TEST(Polynomial, NoChangeWhereThePolynomialKeepsItsSign) {
  Polynomial p;  // x^4 + 0.5 x^2 + 1e-3 > 0 everywhere
  p.degree = 4;
  p.c = {1e-3, 0, 0.5, 0, 1};
  std::vector<double> roots;
  signChanges(p, -10, 10, roots);
  EXPECT_TRUE(roots.empty());
  // Negative throughout, and touching zero from below counts as a change to "non-negative"
  // only where it is reached exactly: -(x - 0.5)^2 on [0, 1] touches at 0.5.
  const Polynomial touch = fromRoots({0.5, 0.5}, -1);
  EXPECT_LE(firstSignChange(touch, 0, 1), 0.5 + 1e-8);
}

TEST(Polynomial, AgreesWithDenseSamplingOnRandomPolynomials) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const int samples = 20000;
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int degree = 2 + trial % 5;  // 2..6
    std::vector<double> rootsIn;
    for (int i = 0; i < degree; ++i) rootsIn.push_back(u(rng));
    const Polynomial p = fromRoots(rootsIn, u(rng) < 0 ? -1.0 : 1.0);
    const double a = -1.1, b = 1.1;
    // Dense sampling: the sample changes of state, each located within one step.
    std::vector<double> sampled;
    bool negative = p(a) < 0;
    for (int k = 1; k <= samples; ++k) {
      const double x = a + (b - a) * k / samples;
      if ((p(x) < 0) != negative) {
        sampled.push_back(x);
        negative = !negative;
      }
    }
    std::vector<double> found;
    signChanges(p, a, b, found);
    // Sampling merges pairs closer than a step; where it saw them all, they must match.
    if (sampled.size() != size_t(degree)) continue;
    ++checked;
    ASSERT_EQ(found.size(), sampled.size()) << "trial " << trial;
    for (size_t k = 0; k < found.size(); ++k) {
      EXPECT_NEAR(found[k], sampled[k], (b - a) / samples) << "trial " << trial << " root " << k;
    }
    // firstSignChange isolates by Bernstein subdivision, signChanges through critical
    // points; both refine until Newton stops, within a few units in the last place of the
    // crossing. Near clustered roots of degree 6 the computed sign itself is noise over
    // ~1e-13, so the two may stop apart by that much.
    EXPECT_NEAR(firstSignChange(p, a, b), found.front(), 1e-11) << "trial " << trial;
  }
  EXPECT_GT(checked, 200);
}

}  // namespace
}  // namespace clay::render
