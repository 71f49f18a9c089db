// SPDX-License-Identifier: Apache-2.0
// `preserve volume [TOLERANCE]` (docs/animation-language.md; thesis 5.2.2, where volume
// conservation is named as missing): each frame's primitives' strengths are adjusted so
// that every object keeps its rest volume within the tolerance, the way Desbrun and
// Gascuel (1995) correct the field functions of the primitives whose sampling changed.
//
// Each frame:
//  1. every object's volume, and each primitive's share of it, is estimated on a lattice
//     (anim/volume_estimate.h), as `clay volume` measures volumes;
//  2. an object outside a dead band of a quarter of the tolerance around its rest volume is
//     brought back to the band's edge (so the correction is continuous in time, and frames
//     inside the band keep their strengths), leaving the other three quarters to the
//     estimator's error (validated against `clay volume` in docs/benchmarks/volume.md);
//  3. the correction is local: the strengths of the object's positive primitives are scaled
//     by 1 + lambda w_i, w_i in [0, 1] proportional to the share of volume primitive i lost
//     since the rest pose (or gained, when the object must shrink). So volume that a
//     contact takes away reappears as a bulge around the contact, and a stretched limb
//     fills out where it thinned;
//  4. lambda is found by the secant method on the estimate recomputed from the points near
//     the surface (the field is linear in the strengths); objects in contact are solved in
//     turn, three sweeps;
//  5. the corrected frame is estimated afresh: where the correction moved the surface
//     beyond those points (a large, local correction), the solve is repeated from that
//     estimate, up to three passes, until it agrees with the target.
// The correction is a function of the frame's uncorrected scene and the rest pose only:
// deterministic, the same whatever order frames are asked in, and not fed back into the
// simulation (coherence and flesh see the animator's strengths).
#pragma once

#include <vector>

#include "core/scene.h"

namespace clay::anim {

/// What the correction of one frame did, per object.
struct VolumeCorrection {
  std::vector<double> before;  ///< Estimated volume / rest volume - 1, uncorrected.
  std::vector<double> after;   ///< The same after the correction (its fresh estimate).
  std::vector<double> lambda;  ///< The scalings' amplitudes, summed over passes (0: none).
  int estimates = 0;           ///< Volume evaluations: from the band, and fresh ones.
};

class VolumeKeeper {
 public:
  /// Measures the rest volumes of `rest` (a frame scene: world primitives, the components
  /// every frame has; the animation engine gives its frame 0 uncorrected). `spacing` 0
  /// picks volumeSpacing(rest). Preconditions: tolerance in (0, 1); spacing >= 0.
  VolumeKeeper(const Scene& rest, double tolerance, double spacing = 0.0);

  /// Scales the strengths of `frame`'s primitives (world and local) as described above.
  /// Precondition: frame has rest's components and primitive counts.
  VolumeCorrection correct(Scene& frame) const;

  double spacing() const { return spacing_; }
  double tolerance() const { return tolerance_; }

 private:
  double tolerance_;
  double spacing_;
  std::vector<double> rest_;            // per object
  std::vector<double> restPrimitives_;  // per primitive: its share at rest
};

}  // namespace clay::anim
