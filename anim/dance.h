// SPDX-License-Identifier: Apache-2.0
// The Eshkol-Wachmann dance notation of thesis 4.8: elementary movements (4.8.1) as
// matrices, motion elements applied by fractions (4.8.2, READING-NOTES 11), location change
// (4.8.3) and the forward kinematics that poses a scene.
//
// Conventions (Clay's reading of 4.8.1; docs/decisions.md):
// - Row vectors, p' = [p 1] * M, so a product applies left to right; angles in degrees.
// - A limb's longitudinal axis is its local -Y (the limb hangs from its articulation at
//   the local origin), its front is local -Z.
// - The printed matrices of 4.8.1 are rotationY (rotatory), rotationZ and rotationY of
//   core/math.h.
// - The printed plane product Ry(beta) * Rz(alpha) neither keeps the axis in the chosen
//   plane nor is the identity at alpha = 0 (it twists the limb by beta). Clay uses the
//   conjugate Ry(-beta) * Rz(alpha) * Ry(beta): the axis sweeps the XY plane rotated by
//   beta about Y; beta = 0 gives Rz(alpha) (a positive alpha swings the limb towards +X),
//   beta = 90 swings it towards -Z (forward).
// - Conical: Rz(beta) * Ry(alpha) * plane(gamma, delta), the printed product with the
//   plane movement above.
#pragma once

#include <vector>

#include "anim/anim_script.h"
#include "core/math.h"
#include "core/scene.h"

namespace clay::anim {

/// Rotatory movement (4.8.1): a turn of `alpha` degrees about the limb's longitudinal
/// axis, rotationY(alpha).
Mat4 rotatoryMatrix(double alpha);

/// Plane movement (4.8.1): the limb's axis swings by `alpha` degrees within the plane
/// obtained by rotating the XY plane by `beta` degrees about Y:
/// rotationY(-beta) * rotationZ(alpha) * rotationY(beta). Exactly the identity when
/// alpha == 0; equals rotationZ(alpha) when beta == 0.
Mat4 planeMatrix(double alpha, double beta);

/// Conical movement (4.8.1): the axis tilts by the cone's half-angle `beta`, goes `alpha`
/// degrees around the cone, and the cone's axis is then placed by the plane movement
/// (gamma, delta): rotationZ(beta) * rotationY(alpha) * planeMatrix(gamma, delta).
/// The limb's axis stays at `beta` degrees from the cone's axis, (0,-1,0) * plane(gamma,
/// delta). Exactly the identity when alpha, beta and gamma are all 0.
Mat4 conicalMatrix(double alpha, double beta, double gamma, double delta);

/// The fraction of a motion element `times first last` applied at `frame`
/// (READING-NOTES 11): clamp((frame - first + 1) / (last - first + 1), 0, 1), so the
/// element is complete on its last frame and 0 before its first.
/// Precondition: first <= last (throws ModelError otherwise).
double elementFraction(int frame, int first, int last);

/// Movement `m` applied by `fraction` (usually in [0, 1]; other values extrapolate):
/// rotatory alpha*f; plane alpha*f with beta fixed (it chooses the plane); conical alpha*f,
/// beta*f, gamma*f with delta fixed (fraction 0 is the identity and the limb moves
/// continuously onto and around the cone); translate translationMatrix(translation*f)
/// (world units).
Mat4 movementMatrix(const Movement& m, double fraction);

/// The state of every component at one frame, indexed by scene component.
struct Pose {
  /// Product of the component's rotation movements in script order (elements in order,
  /// movements in order within each): the first listed applies first, and each is about
  /// the limb's neutral local axes.
  std::vector<Mat4> movement;
  /// Sum of the component's `translate` movements, world units.
  std::vector<Vec3> translation;
};

/// The neutral pose of `componentCount` components: identity movements, zero translations.
Pose neutralPose(size_t componentCount);

/// The pose at `frame` of `elements`: every movement at its element's fraction
/// (elementFraction); elements not yet started contribute the identity, finished ones
/// their full movement. Throws ModelError if a movement names a component outside the
/// scene or an element has first > last.
Pose poseAt(const Scene& scene, const std::vector<MotionElement>& elements, int frame);

/// Positions `scene` in `pose` (forward kinematics), like positionScene but with each
/// component's movement about its articulation and its translation:
/// - the articulation of a link is its local point t of the edge that reached it (where the
///   joint's origin is), of a joint or the anchor its local origin; the movement comes
///   before the component's own script rotation M_R:
///   link from a joint:  world = T(-t) * Move * M_R * M_parent
///   joint from a link:  world = Move * M_R * T(t) * M_parent
///   anchor:             world = Move * M_R * T(anchorTranslation)
/// - then world = world * T(translation): the component and everything reached from it
///   through the traversal move by the translation in world coordinates.
/// Finally updates the world primitives. The neutral pose gives exactly positionScene's
/// result. Objects' traversal (`order`) must be filled. Throws ModelError if the pose is
/// not sized to scene.components.
void positionPosed(Scene& scene, const Pose& pose);

}  // namespace clay::anim
