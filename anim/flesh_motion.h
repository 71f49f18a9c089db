// SPDX-License-Identifier: Apache-2.0
// Motion of the flesh layer (thesis 4.9): each flesh primitive follows its parent through
// the distance constraint of its connection (the geometric restriction, 4.9.1), optionally
// combined with gravity, Lennard-Jones interaction between flesh primitives and damping
// (4.9.2, READING-NOTES 9 and 10). World units; time in the script's time units.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "anim/anim_script.h"
#include "anim/flesh.h"
#include "core/math.h"
#include "core/primitive.h"

namespace clay::anim {

/// The Lennard-Jones force on a primitive at gi from one at gj with equilibrium distance
/// rij > 0 (READING-NOTES 9): a(D) (b1 / D^m - b2 / D^n) (gj - gi) with D = |gj - gi|,
/// n = p.ljN > m = p.ljM, b1 = p.ljB1, b2 = b1 rij^(n - m). Zero at D = rij, attracting
/// (towards gj) beyond, repelling closer. The printed cut-off factor is dimensionally
/// inconsistent; Clay uses a(D) = (1 - (D / Dc)^2)^2 for D < Dc = p.ljCutoff * rij and 0
/// beyond, which is 1 at D = 0 and falls smoothly (C1) to 0 at the cut-off. Closer than
/// D = rij / 2 the bracket times D keeps the magnitude it has there, only a(D) still
/// varying (softened: the bare 1/D^3 growth cannot be integrated with frame-sized time
/// steps). Zero when D = 0 or rij <= 0. Antisymmetric: swapping gi and gj negates it.
Vec3 lennardJonesForce(const Vec3& gi, const Vec3& gj, double rij, const PhysicsParameters& p);

/// Animates a FleshLayer frame by frame from the component layer's motion.
class FleshSimulator {
 public:
  /// Throws ModelError for unusable parameters: empty damping, timeStep <= 0,
  /// substeps < 1, ljN <= ljM, ljCutoff <= 0, drag < 0, or a zero floor normal (others are
  /// normalised). Computes d_max once per pair of distinct flesh potentials.
  FleshSimulator(FleshLayer layer, PhysicsParameters physics, FleshMotion motion,
                 std::optional<FloorPlane> floor = std::nullopt);

  /// Advances one animation frame. `componentsBefore` and `componentsAfter` are the
  /// component layer's world primitives (Scene::primitives, the indices the layer's
  /// parents refer to) before and after this frame's component motion.
  /// Geometric: every flesh primitive follows its parent's anchor with followMotion
  /// (3.4.2), parents before children. Physical: `substeps` time steps of `timeStep`; in
  /// each, the parents' anchors sit at the linear interpolation between before and after,
  /// forces F = m g + sum L_ij move every primitive (s += v dt + F/m dt^2, v += F/m dt as
  /// printed in 4.9.2; then v *= max(0, 1 - drag dt)), then clampToShell keeps it in its
  /// range around its parent's new position; a clamped primitive's velocity gets
  /// c (P1 - P0)/|P1 - P0| added and is then reversed and damped, v = -D v, with
  /// D = damping[time steps so far % damping.size()]. The floor, if any, lifts primitives
  /// to normal . p = offset + r_iso after each time step, reflecting and damping (by D) a
  /// velocity into it; it wins over the range.
  /// Throws ModelError if a parent index is outside either vector.
  void step(const std::vector<Primitive>& componentsBefore,
            const std::vector<Primitive>& componentsAfter);

  /// The flesh primitives now (world), in the layer's order; velocity is current.
  const std::vector<FleshPrimitive>& primitives() const { return flesh_.primitives; }
  const FleshLayer& layer() const { return flesh_; }
  /// Sum of 1/2 m |v|^2 (0 under geometric motion, which carries no velocity).
  double kineticEnergy() const;
  /// Time steps taken since construction (one per frame under geometric motion).
  long stepCount() const { return steps_; }
  /// About how many bytes a copy of the simulator holds (its flesh primitives, potential
  /// classes and d_max table), for a budget of copies (anim/state_checkpoints.h).
  std::size_t stateBytes() const;
  /// The equilibrium distance r_ij of flesh primitives i and j (4.9.2): their rest
  /// distance if it is at most d_max(i, j), else d_max(i, j). 0 (no interaction) for
  /// near-duplicates closer at rest than 1/4 of their mean r_iso. Precondition: i, j <
  /// primitives().size().
  double equilibriumDistance(size_t i, size_t j) const;
  /// The pairs of flesh primitives now within the largest cut-off of each other: what a
  /// time step of physical motion evaluates (0 under geometric motion), for the budget.
  /// Counting stops past `cap`.
  std::uint64_t pairsInReach(std::uint64_t cap) const;

 private:
  void geometricStep(const std::vector<Primitive>& before, const std::vector<Primitive>& after);
  void physicalStep(const std::vector<Primitive>& before, const std::vector<Primitive>& after,
                    double fraction, double damping);
  std::vector<Vec3> forces() const;
  void applyFloor(double damping);

  FleshLayer flesh_;
  PhysicsParameters physics_;
  FleshMotion motion_;
  std::optional<FloorPlane> floor_;
  std::vector<int> potentialClass_;  // per primitive: index into the distinct potentials
  std::vector<double> dMax_;         // classes x classes, d_max per potential pair
  size_t classes_ = 0;
  double searchRadius_ = 0.0;  // the largest cut-off distance of any pair
  long steps_ = 0;
};

}  // namespace clay::anim
