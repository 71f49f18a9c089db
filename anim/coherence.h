// SPDX-License-Identifier: Apache-2.0
// The coherence network of thesis 3.4: distance constraints (connections) between the
// primitives of a scene, within components (3.4.3) and between adjacent components
// (3.4.4), and the propagation of one primitive's motion through them (push-pull of
// 3.4.2 along a breadth-first traversal), with Clay's optional relaxation sweeps and the
// floor contact of 3.5. Every position is a primitive's reference point in world units.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "anim/anim_script.h"
#include "anim/distance_constraint.h"
#include "core/math.h"
#include "core/primitive.h"
#include "core/scene.h"

namespace clay::anim {

/// The points connections measure from: each primitive's Primitive::referencePoint, in
/// order. A segment follows its reference point by translation, so its length and direction
/// never change under coherence.
std::vector<Vec3> referencePoints(const std::vector<Primitive>& prims);

/// r_iso = f^-1(iso) of every primitive (A.2.2), 0 for one that never reaches iso alone
/// (s < iso): such a primitive only keeps its generator above the floor.
std::vector<double> isoRadii(const std::vector<Primitive>& prims, double iso);

/// A distance constraint between two scene primitives (3.4.2).
struct Connection {
  std::uint32_t a = 0;  ///< Global scene primitive indices, a != b.
  std::uint32_t b = 0;
  double dInit = 0.0;  ///< Rest distance between the reference points (world units).
  double dMax = 0.0;   ///< Maximum coherence distance of the two potentials.
  DistanceRange range;
  bool betweenComponents = false;
  Firmness firmness;
};

/// What one propagation did.
struct PropagationReport {
  int moved = 0;       ///< Primitives whose position changed, the driven one included.
  int breached = 0;    ///< Connections left outside [R_min, R_max] (tolerance 1e-9).
  int iterations = 0;  ///< Relaxation sweeps run (0 for the thesis's single traversal).
};

/// The connection network of a scene, built once from the rest pose.
///
/// Build order (which is also the traversal order, hence part of the result):
/// 1. each component in scene order, its own automatic network:
///    - NetworkKind::Chain: primitive k - k+1 in script order (the thesis's default);
///    - NetworkKind::Neighbours: every pair (i < j, lexicographic) whose rest distance is
///      at most its d_max. If those pairs leave the component disconnected the chain edges
///      are added as well, so that the automatic network always spans the component;
///    - NetworkKind::None: nothing (explicit connects only);
/// 2. the explicit connects in script order. One that repeats an existing pair adds no
///    connection but, if it gives a firmness, sets that pair's firmness (the animator's
///    word beats the automatic network; among connects the last setting wins, like every
///    other script setting);
/// 3. if connectAdjacent, for every appearance-graph edge (joint instance - link) of every
///    object, the closest pair of reference points of the two components (ties: the
///    lowest indices), unless those components are already connected by an explicit one.
/// Self pairs and repeated unordered pairs are never added.
///
/// Firmness: a connect's own, else for a within-component connection the component's
/// (the last componentFirmness entry for it, else params.firmness), else for a
/// between-components one the mean of the two components' fMin and fMax.
class CoherenceNetwork {
 public:
  /// `scene` is the rest pose: its world primitives give d_init. ConnectDef components
  /// are scene component indices, their primitive indices 0-based within the component.
  /// Throws ModelError for a connect naming a component or primitive that does not exist.
  CoherenceNetwork(const Scene& scene, const AnimParameters& params,
                   const std::vector<ConnectDef>& connects);

  const std::vector<Connection>& connections() const { return connections_; }
  std::size_t primitiveCount() const { return adjacency_.size(); }

  /// Problems of the rest pose, for the caller to print: one per connection whose rest
  /// distance exceeds its d_max (3.4.3), one per component whose own connections do not
  /// join all its primitives. Primitives are named "Object/component primitive k", k
  /// 0-based as in `connect`.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Moves primitive `moved` by `delta` (world units) and propagates the motion (3.4.3):
  /// a breadth-first traversal from it over connections in build order, each primitive
  /// visited once, where each newly discovered neighbour f of a processed primitive m
  /// follows m's motion by followMotion. A neighbour that does not move is still visited,
  /// and nothing is propagated through it (its neighbours see zero motion and stay, even
  /// if already out of range). Then, if iterations N > 0, up to N relaxation sweeps (see
  /// the .cpp); `moved` itself is never moved again. `positions` are the current
  /// reference points of every scene primitive.
  /// Throws ModelError unless positions.size() == primitiveCount() > moved.
  PropagationReport propagate(std::vector<Vec3>& positions, std::uint32_t moved,
                              const Vec3& delta) const;

  /// Connections whose current length lies outside [R_min, R_max] (tolerance 1e-9).
  int breachedCount(const std::vector<Vec3>& positions) const;

 private:
  // Sweeps over the breached connections, projecting each back into its range (both
  // endpoints move, the driven primitive does not; see the .cpp). Returns sweeps run.
  int relax(std::vector<Vec3>& positions, std::uint32_t moved, const std::vector<int>& depth) const;
  // The rest pose's problems (see warnings()).
  void warnRestPose(const Scene& scene);

  std::vector<Connection> connections_;
  // Per primitive: (neighbour, connection index), in build order.
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> adjacency_;
  std::vector<std::string> warnings_;
  int iterations_ = 0;
};

/// Floor contact (3.5): every position with n . p < offset + r_iso is lifted along n to
/// exactly offset + r_iso; the thesis approximates contact the same way. Runs after
/// propagation and may breach connections again (the floor has the last word). Returns
/// how many positions moved. Preconditions: isoRadius.size() == positions.size(), the
/// normal is unit length.
int applyFloor(std::vector<Vec3>& positions, const std::vector<double>& isoRadius,
               const FloorPlane& floor);

}  // namespace clay::anim
