// SPDX-License-Identifier: Apache-2.0
#include "core/potential.h"

#include <gtest/gtest.h>

#include <cmath>

namespace clay {
namespace {

const PotentialKind kAllKinds[] = {PotentialKind::Pov, PotentialKind::Wyvill,
                                   PotentialKind::Nishimura, PotentialKind::Blinn};

TEST(Potential, PovMatchesItsFormula) {
  const Potential p(PotentialKind::Pov, 5.0, 1.2);
  for (double r : {0.0, 0.5, 1.0, 2.5, 4.0, 4.99}) {
    const double q = 1.0 - r * r / 25.0;
    EXPECT_DOUBLE_EQ(p.value(r), 1.2 * q * q) << r;
    EXPECT_NEAR(p.derivative(r), -4.0 * 1.2 * r / 25.0 * q, 1e-14) << r;
  }
}

TEST(Potential, WyvillMatchesSoftObjects) {
  const Potential p(PotentialKind::Wyvill, 2.0, 0.7);
  for (double r : {0.0, 0.3, 1.0, 1.7}) {
    const double a = r / 2.0;
    const double expected =
        0.7 * (1.0 - 4.0 / 9.0 * std::pow(a, 6) + 17.0 / 9.0 * std::pow(a, 4) - 22.0 / 9.0 * a * a);
    EXPECT_NEAR(p.value(r), expected, 1e-15) << r;
  }
}

TEST(Potential, NishimuraMatchesMetaballsOnBothPieces) {
  const Potential p(PotentialKind::Nishimura, 3.0, 2.0);
  EXPECT_DOUBLE_EQ(p.value(0.5), 2.0 * (1.0 - 3.0 * (0.5 / 3.0) * (0.5 / 3.0)));
  EXPECT_NEAR(p.value(2.0), 1.5 * 2.0 * (1.0 - 2.0 / 3.0) * (1.0 - 2.0 / 3.0), 1e-15);
  // The two pieces meet with equal value and slope at R/3.
  EXPECT_NEAR(p.value(1.0 - 1e-9), p.value(1.0 + 1e-9), 1e-8);
  EXPECT_NEAR(p.derivative(1.0 - 1e-9), p.derivative(1.0 + 1e-9), 1e-7);
}

TEST(Potential, BlinnIsTruncatedGaussian) {
  const Potential p(PotentialKind::Blinn, 2.0, 1.5, 12.0);
  EXPECT_DOUBLE_EQ(p.value(1.0), 1.5 * std::exp(-12.0 * 0.25));
  EXPECT_EQ(p.value(2.0), 0.0);
  EXPECT_GT(p.value(1.999999), 0.0);  // the truncation jump the thesis warns about
}

TEST(Potential, VanishesAtAndBeyondRadius) {
  for (auto k : kAllKinds) {
    const Potential p(k, 3.0, 1.0);
    EXPECT_EQ(p.value(3.0), 0.0) << potentialName(k);
    EXPECT_EQ(p.value(7.0), 0.0) << potentialName(k);
    EXPECT_EQ(p.derivative(3.5), 0.0) << potentialName(k);
    EXPECT_DOUBLE_EQ(p.value(0.0), 1.0) << potentialName(k);  // s * g(0), g(0) = 1
  }
}

TEST(Potential, DerivativeVanishesAtRadiusWhereTheThesisReliesOnIt) {
  // 3.3.3: C1 continuity of contact surfaces needs f'(R) = 0.
  for (auto k : {PotentialKind::Pov, PotentialKind::Wyvill, PotentialKind::Nishimura}) {
    const Potential p(k, 4.0, 1.3);
    EXPECT_NEAR(p.derivative(4.0 * (1.0 - 1e-9)), 0.0, 1e-7) << potentialName(k);
    EXPECT_NEAR(p.value(4.0 * (1.0 - 1e-6)), 0.0, 1e-10) << potentialName(k);
  }
}

TEST(Potential, DerivativeMatchesFiniteDifferences) {
  for (auto k : kAllKinds) {
    const Potential p(k, 2.5, 0.9);
    for (double r : {0.2, 0.7, 1.1, 1.9, 2.3}) {
      const double h = 1e-6;
      const double fd = (p.value(r + h) - p.value(r - h)) / (2 * h);
      EXPECT_NEAR(p.derivative(r), fd, 1e-7) << potentialName(k) << " r=" << r;
    }
  }
}

TEST(Potential, NegativeStrengthMirrorsTheField) {
  const Potential pos(PotentialKind::Pov, 2.0, 1.0), neg(PotentialKind::Pov, 2.0, -1.0);
  EXPECT_DOUBLE_EQ(neg.value(0.7), -pos.value(0.7));
  EXPECT_FALSE(neg.isoRadius(0.5).has_value());
}

TEST(Potential, PovIsoRadiusClosedForm) {
  // A.2.2: r_iso = R sqrt(1 - sqrt(Iso / s)); the Dancer's R = 5, s = 1.2 at Iso 0.8.
  const Potential p(PotentialKind::Pov, 5.0, 1.2);
  const double expected = 5.0 * std::sqrt(1.0 - std::sqrt(0.8 / 1.2));
  ASSERT_TRUE(p.isoRadius(0.8).has_value());
  EXPECT_DOUBLE_EQ(*p.isoRadius(0.8), expected);
  EXPECT_NEAR(*p.isoRadius(0.8), 2.14186, 1e-5);
  EXPECT_NEAR(p.value(expected), 0.8, 1e-14);
}

TEST(Potential, NumericIsoRadiusAgreesWithAnalytic) {
  const Potential p(PotentialKind::Pov, 3.7, 2.1);
  for (double iso : {0.01, 0.5, 1.0, 2.0, 2.1}) {
    EXPECT_NEAR(*p.isoRadiusNumeric(iso), *p.isoRadius(iso), 1e-12) << iso;
  }
}

TEST(Potential, IsoRadiusInvertsEveryKind) {
  for (auto k : kAllKinds) {
    const Potential p(k, 4.0, 1.0);
    for (double iso : {0.1, 0.5, 0.9}) {
      const auto r = p.isoRadius(iso);
      ASSERT_TRUE(r.has_value()) << potentialName(k);
      EXPECT_NEAR(p.value(*r), iso, 1e-12) << potentialName(k) << " iso=" << iso;
      EXPECT_GT(*r, 0.0);
      EXPECT_LT(*r, 4.0);
    }
  }
}

TEST(Potential, NoIsoRadiusWhenStrengthBelowIso) {
  EXPECT_FALSE(Potential(PotentialKind::Pov, 1.0, 0.5).isoRadius(0.8).has_value());
  EXPECT_FALSE(Potential(PotentialKind::Wyvill, 1.0, 0.5).isoRadius(0.8).has_value());
  EXPECT_DOUBLE_EQ(*Potential(PotentialKind::Pov, 1.0, 0.8).isoRadius(0.8), 0.0);
}

TEST(Potential, BlinnIsoRadiusBelowTruncationIsTheRadius) {
  const Potential p(PotentialKind::Blinn, 2.0, 1.0, 2.0);  // f(R) = e^-2 = 0.135
  EXPECT_DOUBLE_EQ(*p.isoRadius(0.1), 2.0);
}

TEST(Potential, ProblemsNameTheParameter) {
  EXPECT_FALSE(Potential(PotentialKind::Pov, 1.0, -2.0).problem().has_value());
  using P = PotentialProblem::Parameter;
  EXPECT_EQ(Potential(PotentialKind::Pov, 0.0, 1.0).problem()->parameter, P::Radius);
  EXPECT_NE(Potential(PotentialKind::Pov, -1.0, 1.0).problem()->message.find("radius"),
            std::string::npos);
  EXPECT_EQ(Potential(PotentialKind::Pov, 1e-200, 1.0).problem()->parameter, P::Radius);
  EXPECT_EQ(Potential(PotentialKind::Pov, 1e200, 1.0).problem()->parameter, P::Radius);
  EXPECT_EQ(Potential(PotentialKind::Pov, 1.0, 0.0).problem()->parameter, P::Strength);
  EXPECT_TRUE(Potential(PotentialKind::Pov, NAN, 1.0).problem().has_value());
  EXPECT_TRUE(Potential(PotentialKind::Pov, 1.0, INFINITY).problem().has_value());
  EXPECT_EQ(Potential(PotentialKind::Blinn, 1.0, 1.0, -1.0).problem()->parameter, P::Blobbiness);
}

TEST(Potential, NamesRoundTrip) {
  for (auto k : kAllKinds) EXPECT_EQ(potentialFromName(potentialName(k)), k);
  EXPECT_FALSE(potentialFromName("gauss").has_value());
}

}  // namespace
}  // namespace clay
