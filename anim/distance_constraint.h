// SPDX-License-Identifier: Apache-2.0
// Distance constraints between two primitives (thesis 3.4.2): the maximum coherence
// distance d_max, firmness and the push-pull action. Shared by the coherence network
// (anim/coherence.h) and the flesh layer (anim/flesh_motion.h). Distances are world units.
#pragma once

#include "core/math.h"
#include "core/potential.h"

namespace clay::anim {

/// The exact maximum coherence distance (READING-NOTES decision 7): the largest distance d
/// between two generators at which the field f_a(x) + f_b(d - x) stays >= iso at every
/// point of the segment between them (the two equations of 3.4.2, solved numerically to
/// about 1e-9 relative). 0 when even coincident generators stay below iso (s_a + s_b <
/// iso). Precondition: iso > 0 and both potentials valid. Costs ~40k potential evaluations;
/// cache it per connection.
double maxCoherenceDistance(const Potential& a, const Potential& b, double iso);

/// Firmness of a connection (3.4.2): f_min ("squashability") and f_max ("stretchability"),
/// each in [0, 1]; higher is firmer.
struct Firmness {
  double fMin = 0.9;
  double fMax = 0.8;
  bool operator==(const Firmness& o) const { return fMin == o.fMin && fMax == o.fMax; }
};

/// The interval [R_min, R_max] a connection keeps (world units).
struct DistanceRange {
  double rMin = 0.0;
  double rMax = 0.0;
  bool contains(double d, double tolerance = 1e-9) const {
    return d >= rMin - tolerance && d <= rMax + tolerance;
  }
};

/// R_min = d_min + f_min (d_init - d_min) with d_min = 0, and
/// R_max = d_max + f_max (d_init - d_max). When d_init > d_max (a connection the model
/// already breaks, warned about at load) R_max is raised to d_init so the rest pose holds.
/// Preconditions: d_init >= 0, d_max >= 0, firmness values in [0, 1].
DistanceRange firmnessRange(double dInit, double dMax, Firmness firmness);

enum class FollowAction { None, Push, Pull };

struct FollowResult {
  FollowAction action = FollowAction::None;
  Vec3 position = Vec3::Zero();  ///< P_f1, the follower's new position (P_f0 if None).
};

/// The push-pull action of 3.4.2 (Fig 3.25). The moving primitive goes from pm0 to pm1;
/// the follower is at pf0. With M = pm1 - pm0:
/// - push when (pm0 - pf0) . M < 0 and |pm1 - pf0| < R_min: along the ray from pf0 in the
///   direction pm0 -> pf0, to its intersection with the sphere (pm1, R_min);
/// - pull when (pm0 - pf0) . M > 0 and |pm1 - pf0| > R_max: along the ray from pf0 towards
///   pm1, to its intersection with the sphere (pm1, R_max).
/// The thesis leaves two cases open; Clay closes them so that the connection always holds
/// afterwards: a distance outside [R_min, R_max] that the direction test does not select
/// (a sideways or overshooting move) is resolved by a pull towards pm1 (too far) or a push
/// along pm1 -> pf0 (too near); if pf0 and pm0 coincide the push goes along M.
/// Afterwards |position - pm1| is R_min or R_max to rounding, or unchanged if inside.
FollowResult followMotion(const Vec3& pm0, const Vec3& pm1, const Vec3& pf0,
                          const DistanceRange& range);

/// The point nearest `p` whose distance to `centre` lies in `range`, moving along the line
/// centre -> p (the geometric restriction of 4.9.1 applied to a free position). Sets
/// *clamped when p had to move. If p == centre and R_min > 0, moves along +y.
Vec3 clampToShell(const Vec3& centre, const Vec3& p, const DistanceRange& range,
                  bool* clamped = nullptr);

}  // namespace clay::anim
