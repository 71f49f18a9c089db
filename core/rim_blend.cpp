// SPDX-License-Identifier: Apache-2.0
#include "core/rim_blend.h"

#include <algorithm>
#include <cmath>

namespace clay {
namespace {

// C1 step from 0 at x <= 0 to 1 at x >= 1, and its derivative.
double smoothStep(double x, double* slope = nullptr) {
  if (x <= 0.0 || x >= 1.0) {
    if (slope) *slope = 0.0;
    return x <= 0.0 ? 0.0 : 1.0;
  }
  if (slope) *slope = 6.0 * x * (1.0 - x);
  return x * x * (3.0 - 2.0 * x);
}

// The weight w of the header: 1 outside both deformed components (a + b >= 0, a and b the
// first-order signed distances to their surfaces, positive outside), falling to 0 at an
// estimated distance R/2 from their rim measured along the bisector of their normals (half
// of R, so that the first-order estimate's error keeps the contact surface exact beyond R).
// For two surfaces crossing at an angle theta between their normals, a point at depth t
// inside both on the bisector is t / cos(theta/2) from the rim.
double interiorWeight(const RimSide& x, const RimSide& y, double gx, double gy, double cosTheta,
                      double iso, double range) {
  const double a = (iso - x.phi) / gx, b = (iso - y.phi) / gy;
  if (a + b >= 0.0) return 1.0;
  const double cosHalf = std::sqrt(0.5 * (1.0 + cosTheta));
  // Normals opposite: the surfaces only touch, and any depth is far from their rim.
  if (!(cosHalf > 1e-9)) return 0.0;
  const double fromRim = -(a + b) / (2.0 * cosHalf);
  return 1.0 - smoothStep(2.0 * fromRim / range);
}

}  // namespace

double rimTaper(const Primitive& p, double iso) {
  const auto rIso = p.potential.isoRadius(iso);
  const double u = rIso ? std::min(0.9, *rIso * *rIso / (p.radius() * p.radius())) : 0.0;
  return 1.0 / (1.0 - u);
}

RimBlend rimBlend(const ComponentTerm* terms, const RimSide* sides, size_t n,
                  const BlendingGraph& blending, double iso, double range) {
  RimBlend out;
  for (size_t x = 0; x < n; ++x) {
    if (!(terms[x].f > 0.0)) continue;
    for (size_t y = x + 1; y < n; ++y) {
      if (!(terms[y].f > 0.0)) continue;
      const int cx = terms[x].component, cy = terms[y].component;
      if (blending.blendable(cx, cy)) continue;
      const double gx = sides[x].gradient.norm(), gy = sides[y].gradient.norm();
      if (!(gx > 0.0) || !(gy > 0.0)) continue;
      // The range in field units: R times the fields' rate of change across the switch
      // along the surface, |grad Phi| sin(theta), so that the blend spans about R of surface
      // on either side of the rim whatever the crease's angle theta (and vanishes where the
      // surfaces only touch, theta = 180 degrees, or meet tangentially).
      const double cosTheta =
          std::clamp(sides[x].gradient.dot(sides[y].gradient) / (gx * gy), -1.0, 1.0);
      const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
      const double k = range * 0.5 * (gx + gy) * sinTheta;
      if (!(k > 0.0)) continue;
      const double e = terms[x].f - terms[y].f;
      if (!(std::abs(e) < k)) continue;
      // The strongest third component competing with X or Y.
      const ComponentTerm* third = nullptr;
      for (size_t z = 0; z < n; ++z) {
        if (z == x || z == y) continue;
        const int cz = terms[z].component;
        if (blending.blendable(cz, cx) && blending.blendable(cz, cy)) continue;
        if (!third || terms[z].f > third->f) third = &terms[z];
      }
      // 1 while the third's field is at most half the pair's mean, 0 once it reaches the
      // mean (on the triple line all three are equal). A third just entering with F = 0
      // changes nothing, so gamma is continuous where components start to influence.
      const double mean = 0.5 * (terms[x].f + terms[y].f);
      double gammaSlope = 0.0;
      const double gamma = third ? smoothStep(2.0 * (1.0 - third->f / mean), &gammaSlope) : 1.0;
      if (!(gamma > 0.0)) continue;
      const double w = interiorWeight(sides[x], sides[y], gx, gy, cosTheta, iso, range);
      if (!(w > 0.0)) continue;
      const double h = 1.0 - std::abs(e) / k;
      const double bump = 0.25 * k * h * h;
      out.value += gamma * w * bump;
      // d(bump)/de = -h sign(e) / 2.
      const double sign = e > 0.0 ? 1.0 : e < 0.0 ? -1.0 : 0.0;
      out.gradient += -0.5 * gamma * w * h * sign * (terms[x].g - terms[y].g);
      if (third && gammaSlope > 0.0) {
        // d gamma = gamma' * 2 (F_third grad mean - mean grad F_third) / mean^2.
        const Vec3 dMean = 0.5 * (terms[x].g + terms[y].g);
        const Vec3 dx = 2.0 * (third->f * dMean - mean * third->g) / (mean * mean);
        out.gradient += w * bump * gammaSlope * dx;
      }
    }
  }
  return out;
}

}  // namespace clay
