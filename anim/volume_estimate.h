// SPDX-License-Identifier: Apache-2.0
// Each object's volume estimated from the ABC field on a lattice, cheaply enough to run at
// every frame of an animation (`preserve volume`, anim/volume_keeper.h), and measured the
// way `clay volume` measures it (tet/object_volumes.h): the inside of the scene field,
// each point to the object of the component that wins there, contact faces included.
//
// Lattice points are at (i + 1/2) h. A point counts by its partial volume from its
// first-order distance to the surface in cells, d = (F - iso) / (|grad F| h): the fraction
// clamp(d + 1/2, 0, 1) of a cell on the inside of the surface's tangent plane is exact for
// a plane on average over positions and barely aliases as an object moves through the
// lattice (voxel counting changes by whole voxels), but it is off by a term in
// (h / curvature radius)² (-0.9% to -1.9% for Stickleg's flesh at its automatic spacing);
// the same fraction over a ramp twice as wide is off by four times that term, so each point
// counts (4 clamp(d + 1/2) - clamp(d / 2 + 1/2)) / 3, which cancels it. Across a
// contact between objects the point is split the same way by F_W - F_Z (W the winner, Z
// the strongest unblendable component of another object).
//
// The volume of each point also goes to the primitives of its winning component and of
// the components blending with it, in proportion to their (positive) fields there: the
// primitives' shares, which tell where an object's shape gained or lost volume.
//
// With `keepBand`, the points near the surface or a contact keep every primitive's
// contribution, so that the volumes after scaling the primitives' strengths (which the
// field is linear in) can be recomputed from them alone, the other points being fully
// inside one object and staying so for moderate scalings.
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"
#include "core/scene.h"

namespace clay::anim {

/// A primitive's term at a band point: its field f, slope (df/dr)/r, offset delta from the
/// generator and r² (so that both gradients combineTerms may need can be rebuilt).
struct BandContribution {
  std::uint32_t primitive = 0;
  double f = 0.0, slope = 0.0, r2 = 0.0;
  Vec3 delta = Vec3::Zero();
};

struct VolumeEstimate {
  double spacing = 0.0;           ///< h, world units.
  std::vector<double> objects;    ///< Per object (Scene::objects order), world units³.
  std::vector<double> primitives; ///< Per primitive: its share of its object's volume.
  std::vector<double> interior;   ///< Per object: the part not in the band.
  /// The band points' contributions, point k's in [bandStart[k], bandStart[k + 1]).
  std::vector<std::uint32_t> bandStart;
  std::vector<BandContribution> band;
  std::uint64_t points = 0;       ///< Lattice points evaluated (influenced by a primitive).
};

/// The estimate for `scene` at lattice spacing h (world units). Keeps the band if asked.
/// Preconditions: scene.validate() passes; spacing > 0. Deterministic whatever the number
/// of threads (blocks of the lattice are summed in order).
VolumeEstimate estimateVolumes(const Scene& scene, double spacing, bool keepBand = false);

/// A component's term at a band point split by a strength scaling 1 + lambda w_i of its
/// primitives (lambda per object): f + lambda df, and likewise its gradients. The field
/// is linear in the strengths, so the band's volumes for any lambda follow from these.
struct LinearTerm {
  int component = 0;
  double f = 0.0, df = 0.0;
  Vec3 g = Vec3::Zero(), dg = Vec3::Zero();
  Vec3 rim = Vec3::Zero(), drim = Vec3::Zero();  ///< ComponentTerm::rimGradient's parts.
};

struct LinearBand {
  std::vector<std::uint32_t> start;  ///< Point k's terms are [start[k], start[k + 1]).
  std::vector<LinearTerm> terms;
};

/// e's band split by the weights w (per primitive). Precondition: e kept its band.
LinearBand linearBand(const Scene& scene, const VolumeEstimate& e, const std::vector<double>& w);

/// The objects' volumes from e's interior and the linear band at lambda (per object).
std::vector<double> linearBandVolumes(const Scene& scene, const VolumeEstimate& e,
                                      const LinearBand& band, const std::vector<double>& lambda);

/// How far from the surface (first-order, in cells, at the band's strengths) the band
/// points lie that the strengths scaled by lambda (per object, as linearBandVolumes) bring
/// within the partial volumes' ramp (one cell): the largest such distance, 0 if none.
/// Well under the band's half-width (two cells), the ramp stays inside the band and
/// linearBandVolumes' volumes are the estimate's. Precondition: as linearBandVolumes.
double bandReach(const Scene& scene, const VolumeEstimate& e, const LinearBand& band,
                 const std::vector<double>& lambda);

/// The lattice spacing `preserve volume` uses for `scene`: a third of the smallest radius
/// in isolation of its primitives (the finest feature a partial volume must resolve),
/// enlarged if needed so that the lattice has at most maxPoints points in the primitives'
/// areas of influence.
double volumeSpacing(const Scene& scene, double maxPoints = 2e5);

}  // namespace clay::anim
