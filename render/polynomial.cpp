// SPDX-License-Identifier: Apache-2.0
#include "render/polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace clay::render {

double Polynomial::operator()(double x) const {
  double v = c[degree];
  for (int i = degree - 1; i >= 0; --i) v = v * x + c[i];
  return v;
}

Polynomial Polynomial::derivative() const {
  Polynomial d;
  if (degree == 0) return d;
  d.degree = degree - 1;
  for (int i = 1; i <= degree; ++i) {
    d.c[static_cast<size_t>(i - 1)] = double(i) * c[i];
  }
  return d;
}

void Polynomial::addScaled(const Polynomial& q, double k) {
  for (int i = 0; i <= q.degree; ++i) c[i] += k * q.c[i];
  degree = std::max(degree, q.degree);
}

Polynomial Polynomial::times(const Polynomial& q) const {
  Polynomial r;
  r.degree = degree + q.degree;
  for (int i = 0; i <= degree; ++i) {
    for (int j = 0; j <= q.degree; ++j) {
      r.c[static_cast<size_t>(i + j)] += c[i] * q.c[j];
    }
  }
  return r;
}

namespace {

// A point of (lo, hi] where the state (p < 0) differs from `negativeAtLo`, given that it
// differs at hi and p is monotone in between: safeguarded Newton (a Newton step that
// leaves the bracket is replaced by bisection), which converges in a few steps where pure
// bisection needs ~60; it stops when the bracket is narrower than `tolerance` or Newton no
// longer moves, or when lo and hi are adjacent doubles.
double refine(const Polynomial& p, const Polynomial& dp, double lo, double hi, bool negativeAtLo,
              double tolerance) {
  double x = lo + 0.5 * (hi - lo);
  for (int i = 0; i < 200; ++i) {
    if (!(x > lo && x < hi)) return hi;
    const double v = p(x);
    if (v == 0.0) return x;
    if ((v < 0) == negativeAtLo)
      lo = x;
    else
      hi = x;
    if (hi - lo <= tolerance) return hi;
    const double d = dp(x);
    double next = d != 0.0 ? x - v / d : lo + 0.5 * (hi - lo);
    if (!(next > lo && next < hi)) next = lo + 0.5 * (hi - lo);
    if (next == x) return x;
    x = next;
  }
  return hi;
}

// Proves that p keeps one strict sign on [a, b] from its Bernstein coefficients there
// (the convex hull property: p lies between the smallest and the largest). A coefficient
// within rounding of zero proves nothing, so the answer is "no" whenever the computed
// coefficients could be wrong about a sign: callers then take the exact path.
bool provablySignConstant(const Polynomial& p, double a, double b) {
  const int n = p.degree;
  // q(s) = p(a + h s) by a Taylor shift (repeated synthetic division), then scaled.
  double q[kMaxPolynomialDegree + 1];
  double scale = 0, m = std::max(std::abs(a), std::abs(b)), power = 1;
  for (int i = 0; i <= n; ++i) {
    q[i] = p.c[i];
    scale += std::abs(q[i]) * power;
    power *= m;
  }
  for (int k = 0; k < n; ++k) {
    for (int i = n - 1; i >= k; --i) q[i] += a * q[i + 1];
  }
  const double h = b - a;
  double hp = h;
  for (int i = 1; i <= n; ++i, hp *= h) q[i] *= hp;
  // b_k = sum_{i <= k} C(k, i) / C(n, i) q_i.
  const double tolerance = 1e-13 * scale;
  bool allPositive = true, allNegative = true;
  double binomN[kMaxPolynomialDegree + 1];
  binomN[0] = 1;
  for (int i = 1; i <= n; ++i) binomN[i] = binomN[i - 1] * double(n - i + 1) / double(i);
  for (int k = 0; k <= n; ++k) {
    double bk = 0, binomK = 1;  // C(k, i)
    for (int i = 0; i <= k; ++i) {
      bk += binomK / binomN[i] * q[i];
      binomK = binomK * double(k - i) / double(i + 1);
    }
    allPositive = allPositive && bk > tolerance;
    allNegative = allNegative && bk < -tolerance;
    if (!allPositive && !allNegative) return false;
  }
  return true;
}

// signChanges's work, writing at most p.degree changes into out[] and returning how many.
int signChangesWithin(const Polynomial& p, double a, double b, double* out, double tolerance) {
  if (p.degree == 0 || !(a < b)) return 0;
  const bool negA = p(a) < 0;
  if (p.degree == 1) {
    // Closed form; the sign test keeps the "first point whose state differs" meaning.
    if (negA != (p(b) < 0)) {
      const double x = -p.c[0] / p.c[1];
      out[0] = x > a && x <= b ? x : b;
      return 1;
    }
    return 0;
  }
  // Most pieces a ray crosses hold no change at all: prove it cheaply first.
  if (provablySignConstant(p, a, b)) return 0;
  const Polynomial dp = p.derivative();
  // Critical points: where p' changes sign (where it only touches zero p stays monotone).
  // They only bracket monotone pieces, so a coarse tolerance is enough for them.
  double critical[kMaxPolynomialDegree + 1];
  int count = 0;
  count = signChangesWithin(dp, a, b, critical, 1e-12 * (b - a));
  critical[count++] = b;
  int found = 0;
  double x0 = a;
  bool negative = negA;
  for (int k = 0; k < count; ++k) {
    const double x1 = critical[k];
    if (!(x1 > x0)) continue;
    const bool negative1 = p(x1) < 0;
    if (negative1 != negative) {
      out[found++] = refine(p, dp, x0, x1, negative, tolerance);
      negative = negative1;
    }
    x0 = x1;
  }
  return found;
}

}  // namespace

void signChanges(const Polynomial& p, double a, double b, std::vector<double>& out) {
  double roots[kMaxPolynomialDegree + 1];
  const int n = signChangesWithin(p, a, b, roots, 0.0);
  out.insert(out.end(), roots, roots + n);
}

double firstSignChange(const Polynomial& p, double a, double b) {
  double roots[kMaxPolynomialDegree + 1];
  return signChangesWithin(p, a, b, roots, 0.0) > 0 ? roots[0]
                                                    : std::numeric_limits<double>::infinity();
}

}  // namespace clay::render
