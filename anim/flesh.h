// SPDX-License-Identifier: Apache-2.0
// Generation of the flesh layer (thesis 4.4, 4.5): coats of flesh sampled around a
// component's primitives and migrated onto its isosurface, and strands of flesh grown from
// an attachment point. Each flesh primitive remembers its parent and the distance range
// (3.4.2) its connection to that parent keeps; anim/flesh_motion.h animates them.
// Everything is in world coordinates (world units) of the component layer at rest.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "anim/anim_script.h"
#include "anim/distance_constraint.h"
#include "core/math.h"
#include "core/potential.h"
#include "core/primitive.h"
#include "core/scene.h"

namespace clay::anim {

/// One derived flesh component: the coat of `component` (suffix "flesh", named
/// "Obj/comp/flesh" by the integrator) or its k-th strand in script order ("strand#k").
struct FleshGroup {
  int component = 0;   ///< Scene component index the flesh belongs to.
  std::string suffix;  ///< "flesh" or "strand#k" (k from 1, counting every strand on it).
};

struct FleshPrimitive {
  Primitive primitive;  ///< World coordinates, point generator.
  int group = 0;        ///< Index into FleshLayer::groups.
  /// Scene primitive index (into Scene::primitives) of the component parent, or -1.
  int parent = -1;
  /// Index into FleshLayer::primitives of the flesh parent (strand chains), or -1.
  /// Exactly one of parent and parentFlesh is >= 0; a flesh parent comes first.
  int parentFlesh = -1;
  /// Where on a component parent's generator the connection attaches: the parameter
  /// t in [0, 1] of the point a + t (b - a) of a segment (0 for a point generator), the
  /// closest generator point at rest. See parentAnchor().
  double anchor = 0.0;
  DistanceRange range;               ///< [R_min, R_max] to the parent's anchor point.
  double isoRadius = 0.0;            ///< r_iso of the flesh primitive's own potential at iso.
  double mass = 0.0;                 ///< massScale * 4/3 pi r_iso^3 (4.9.2).
  Vec3 velocity = Vec3::Zero();      ///< World units per time unit.
  Vec3 restPosition = Vec3::Zero();  ///< The generator at generation time.
};

struct FleshLayer {
  double iso = 0.5;                ///< The scene's iso value the layer was generated for.
  std::vector<FleshGroup> groups;  ///< Coats in script order, then strands in script order.
  /// Grouped by group in group order; a strand root first, then along the chain.
  std::vector<FleshPrimitive> primitives;
  std::vector<std::string> warnings;  ///< For the caller to print.
};

/// How the search of one sample of the generation ended (Figs 4.2 and 4.3, top rows).
enum class SampleOutcome : std::uint8_t {
  Kept,            ///< Reached the isosurface: a flesh primitive there.
  StartsInside,    ///< A coat sample whose start is already inside the isovolume.
  NoCrossing,      ///< Reached the parent (or left its area) without crossing: a cross.
  OtherComponent,  ///< Crossed where another component wins.
  Suppressed,      ///< A strand primitive inside the isovolume, with those after it: a square.
};

/// One sample of the generation, world coordinates: a coat sample's search from its start
/// at the parent's radius of influence towards the parent, a strand root's from its
/// attachment point, or a strand primitive placed along the strand.
struct FleshSample {
  Vec3 start = Vec3::Zero();
  Vec3 end = Vec3::Zero();  ///< The crossing when kept; where the search stopped otherwise.
  int parent = -1;          ///< Scene primitive index of the parent.
  bool strand = false;      ///< A strand's sample (else a coat's).
  SampleOutcome outcome = SampleOutcome::Kept;
};

/// The point of a component parent the connection of `flesh` attaches to: the centre of a
/// point generator, a + anchor (b - a) of a segment. `parent` is the parent's primitive in
/// the pose wanted (world).
Vec3 parentAnchor(const Primitive& parent, double anchor);

/// Generates the flesh layer over `rest`, the component layer at rest (world primitives
/// filled; its iso is used). Coats (4.5.1): spherical samples at each primitive's radius
/// of influence R_i around its reference point (centre, or segment midpoint), in the
/// component's local axes, phi = dPhi .. 180 (the pole once), psi = dPsi .. 360, migrated
/// towards the reference point (linear search, step R_i / 64, then 30 bisections) onto the
/// isosurface; samples starting inside, never crossing, or crossing where another
/// component wins are dropped. Strands (4.5.2): the root migrates from the attachment
/// towards (from outside) or away from (from inside) the parent's generator onto the
/// isosurface, then count - 1 primitives follow r_iso apart along the direction, cut at the
/// first one inside the component layer's isovolume. Flesh potentials take the parent's
/// kind; radius defaults to half the parent's radius, strength to the parent's. A coat
/// with no primitive, an invalid strand or a flesh potential with no r_iso (s < iso) is
/// dropped with a warning. Deterministic.
/// Throws ModelError for a component or primitive index out of range, an invalid flesh
/// potential, a strand count < 1, or massScale <= 0. Precondition: rest.validate() passes.
/// With `trace`, every sample's search is appended to it, kept or not, in generation order.
FleshLayer generateFlesh(const Scene& rest, const std::vector<CoatDef>& coats,
                         const std::vector<StrandDef>& strands, Firmness fleshFirmness,
                         double massScale, std::vector<FleshSample>* trace = nullptr);

/// Number of samples a coat takes around one primitive with steps dPhi, dPsi (degrees):
/// (phi steps below 180) * (psi steps up to 360), plus one for the pole phi = 180 when
/// dPhi divides 180. 61 for 30/30. Precondition: dPhi, dPsi > 0.
int coatSampleCount(double dPhi, double dPsi);

}  // namespace clay::anim
