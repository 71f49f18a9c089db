// SPDX-License-Identifier: Apache-2.0
// The `smooth R` contact option (core/contact.h): a local blend of range R around the
// exterior rims where two unblendable components meet, so that the surface is tangent-
// continuous there (thesis 5.2, Fig 5.1 c-d; the derivation is in docs/contact.md).
//
// Where two unblendable components X and Y meet outside every collision, the ABC field is
// T + max(F_X, F_Y) (T the blending terms they share): it has a crease along F_X = F_Y, and
// so has the surface where that switch meets it. With e = F_X - F_Y the blend adds
//     C = gamma * w * k/4 * (1 - |e|/k)^2      for |e| < k, else 0,
// whose -|e|/2 cancels max's +|e|/2: T + (F_X + F_Y)/2 + k/4 + e^2/(4k) is smooth across the
// switch (the quadratic smooth maximum, localised). The range in field units is
// k = R g sin(theta), g the mean gradient magnitude of X's and Y's deformed fields and theta
// the angle between their normals, so the blend spans about R of surface either side of
// the rim whatever the crease's angle, and vanishes where the surfaces only touch (theta =
// 180 degrees) or already meet tangentially. g and theta come from the tapered gradients
// of ComponentTerm::rimGradient: the true gradients' derivatives jump where a primitive's
// area of influence ends (8 s / R² for POV), and k would crease the surface there (a
// normal turning by about R s / (R_p² |grad F|), 10 degrees on the arm at R = 1).
// Two factors keep it local:
//   - w = 1 outside the two deformed components (wherever the surface can be) and falls
//     smoothly to 0 at an estimated distance R/2 from the rim inside them, so the contact
//     surface keeps the thesis's exact F = Iso farther than about R/2 (measured: < R);
//   - gamma falls from 1 to 0 as a third component competing with X or Y rises from half
//     their mean field to it, so a pair's blend fades out near triple lines (where all
//     three are equal) instead of jumping.
// Where |e| >= k the field is unchanged. The blend moves the surface out by at most about
// R/4 sin(theta); surfaces that come within about that of each other without touching join.
#pragma once

#include <cstddef>

#include "core/blending.h"
#include "core/field.h"
#include "core/math.h"
#include "core/primitive.h"

namespace clay {

/// A component's deformed field outside collisions, Phi = F_C + its blending term, with its
/// tapered gradient (ComponentTerm::rimGradient): the field whose isosurface is C's surface
/// near a rim.
struct RimSide {
  double phi = 0.0;
  Vec3 gradient = Vec3::Zero();
};

struct RimBlend {
  double value = 0.0;  ///< C, to add to the ABC field (>= 0).
  /// dC, neglecting the derivatives of the gradient magnitudes (second derivatives of F);
  /// SceneField::sample differentiates the blended field numerically instead.
  Vec3 gradient = Vec3::Zero();
};

/// The factor 1 / (1 - r_iso²/R²) of p's term in ComponentTerm::rimGradient (r_iso its
/// radius in isolation at `iso`; 1 when it has none), so that the tapered term equals the
/// gradient at r_iso. Capped at 10 for primitives whose r_iso nears R.
double rimTaper(const Primitive& p, double iso);

/// The blend at a point from the n terms of combineTerms (their F_C, gradients g and
/// rimGradient) and each one's RimSide, summed over the unblendable pairs with positive
/// fields. Preconditions: range > 0; iso > 0; the terms' g and rimGradient are filled;
/// component indices < blending.size().
RimBlend rimBlend(const ComponentTerm* terms, const RimSide* sides, size_t n,
                  const BlendingGraph& blending, double iso, double range);

}  // namespace clay
