// The `smooth R` contact option (core/contact.h): a local blend of range R around the
// exterior rims where two unblendable components meet, so that the surface is tangent-
// continuous there (thesis 5.2, Fig 5.1 c-d; the derivation is in docs/contact.md).
//
// Where two unblendable components X and Y meet outside every collision, the ABC field is
// T + max(F_X, F_Y) (T the blending terms they share): it has a crease along F_X = F_Y, and
// so has the surface where that switch meets it. With e = F_X - F_Y and a range k = R g in
// field units (g the mean gradient magnitude of X's and Y's deformed fields), the blend
// adds
//     C = gamma * w * k/4 * (1 - |e|/k)^2      for |e| < k, else 0,
// whose -|e|/2 cancels max's +|e|/2: T + (F_X + F_Y)/2 + k/4 + e^2/(4k) is smooth across the
// switch (the quadratic smooth maximum, localised). Its two factors keep it local:
//   - w = 1 outside the two deformed components (wherever the surface can be) and falls
//     smoothly to 0 at an estimated distance R from the rim inside them, so the contact
//     surface is exact (the thesis's F = Iso) farther than R from the rim;
//   - gamma falls to 0 where a third component competing with X or Y comes within k of
//     their mean field, so a pair's blend fades out near triple lines instead of jumping.
// Outside |e| < k the field is unchanged: the blend reaches about R from the rim along each
// surface (Rockwood's range: distance from the other surface) and moves the surface out by
// at most about R/4. Like every range-controlled blend it also joins surfaces that come
// closer than about R/2 without touching.
#pragma once

#include <cstddef>

#include "core/blending.h"
#include "core/field.h"
#include "core/math.h"

namespace clay {

/// A component's deformed field outside collisions, Phi = F_C + its blending term, with its
/// gradient: the field whose isosurface is C's surface near a rim.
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

/// The blend at a point from the n terms of combineTerms (their F_C and gradients g) and
/// each one's RimSide, summed over the unblendable pairs with positive fields.
/// Preconditions: range > 0; iso > 0; the terms' g are filled; component indices <
/// blending.size().
RimBlend rimBlend(const ComponentTerm* terms, const RimSide* sides, size_t n,
                  const BlendingGraph& blending, double iso, double range);

}  // namespace clay
