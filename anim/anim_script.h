// SPDX-License-Identifier: Apache-2.0
// An animation script (thesis 4.8, with Clay's extensions; docs/animation-language.md):
// motion elements of dance-notation movements and primitive-level moves, plus the
// parameters of coherence (3.4), flesh (4.5, 4.9) and the knobs (4.10). Names are already
// resolved against the model scene by the parser (anim/anim_parser.h): every component here
// is an index into that Scene's components.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "anim/distance_constraint.h"
#include "anim/frame_source.h"
#include "core/math.h"
#include "core/potential.h"
#include "core/source.h"

namespace clay::anim {

enum class MovementKind { Rotatory, Plane, Conical, Translate };

/// One elementary movement of a motion element (4.8.1, 4.8.3). Angles in degrees:
/// rotatory (alpha), plane (alpha, beta), conical (alpha, beta, gamma, delta); the
/// translation (world units) for `translate`.
struct Movement {
  MovementKind kind = MovementKind::Rotatory;
  int component = 0;  ///< Scene component index (the limb).
  std::array<double, 4> angles{0.0, 0.0, 0.0, 0.0};
  Vec3 translation = Vec3::Zero();
  SourceLocation location;
};

/// `move COMPONENT INDEX (x, y, z)`: primitive `index` of the component is translated by
/// `perFrame` (world units) at every frame of its element, then coherence propagates the
/// motion (3.5, READING-NOTES decision 12).
struct PrimitiveMove {
  int component = 0;
  int index = 0;  ///< 0-based, in script order within the component.
  Vec3 perFrame = Vec3::Zero();
  SourceLocation location;
};

/// `times a b` and the statements under it: frames a..b inclusive (READING-NOTES 11).
struct MotionElement {
  int first = 1;
  int last = 1;
  SourceLocation location;
  std::vector<Movement> movements;
  std::vector<PrimitiveMove> moves;
};

/// How the connections within a component are made (3.4.3).
enum class NetworkKind {
  Chain,       ///< Consecutive primitives in script order (the thesis's default).
  Neighbours,  ///< Every pair whose rest distance is at most their d_max.
  None,        ///< Only the explicit `connect` lines.
};

/// `connect A I B J [firmness fmin fmax]`: an explicit connection between primitive I of
/// component A and primitive J of component B (A may equal B).
struct ConnectDef {
  int a = 0;
  int aIndex = 0;
  int b = 0;
  int bIndex = 0;
  std::optional<Firmness> firmness;
  SourceLocation location;
};

/// `coat COMPONENT [radius R] [strength s] [steps dphi dpsi]` or the model's `skin radius R
/// cover ...`: a coat of flesh (4.5.1). Unset values default as documented in flesh.h.
struct CoatDef {
  int component = 0;
  std::optional<double> radius;    ///< Flesh primitives' radius of influence.
  std::optional<double> strength;  ///< Their strength.
  double dPhi = 30.0;              ///< Sampling steps, degrees.
  double dPsi = 30.0;
  SourceLocation location;
};

/// `strand COMPONENT INDEX at (x,y,z) direction (x,y,z) count N [radius R] [strength s]
/// [tip R s]`: a strand of flesh (4.5.2) on primitive INDEX of the component. `attachment`
/// and `direction` are in the component's local coordinates.
struct StrandDef {
  int component = 0;
  int index = 0;
  Vec3 attachment = Vec3::Zero();
  Vec3 direction = -Vec3::UnitY();
  int count = 5;
  std::optional<double> radius;
  std::optional<double> strength;
  std::optional<double> tipRadius;  ///< The last primitive's radius and strength (Fig 4.15).
  std::optional<double> tipStrength;
  SourceLocation location;
};

enum class FleshMotion { Geometric, Physical };

/// Parameters of the physical flesh of 4.9.2 (READING-NOTES 9, 10).
struct PhysicsParameters {
  Vec3 gravity{0.0, -10.0, 0.0};     ///< Acceleration, world units per time unit².
  std::vector<double> damping{0.5};  ///< D; several values alternate per time step (4.19d).
  /// Delta t per substep. A frame is timeStep * substeps = 0.1 time units by default; the
  /// small step keeps the explicit integration of the stiff Lennard-Jones forces stable.
  double timeStep = 0.01;
  int substeps = 10;  ///< Time steps per frame.
  /// Viscous drag (per time unit): v *= max(0, 1 - drag dt) each time step. Not in the
  /// thesis, whose flesh loses energy only at its range limits and so never quite comes
  /// to rest here (its rest pose is not an equilibrium of the capped Lennard-Jones forces);
  /// `drag 0` gives the thesis's rule.
  double drag = 1.0;
  /// At a range limit, 4.9.2 reverses and damps the whole velocity (v = -D v). That also
  /// stops any sliding along the limit, so a stretched strand cannot swing down under
  /// gravity as the thesis's own hair does (Fig 4.15, frame 0). By default Clay reverses
  /// and damps only the component along the parent direction and keeps the tangential
  /// one; `bounce full` gives the printed rule.
  bool radialBounce = true;
  double massScale = 1.0;  ///< mass = massScale * 4 pi / 3 * r_iso^3.
  double ljB1 = 10.0;      ///< Lennard-Jones b1; b2 = b1 r_ij^(n-m).
  int ljN = 4;
  int ljM = 2;
  double ljCutoff = 2.5;        ///< Forces fade smoothly to 0 at ljCutoff * r_ij.
  double velocityAdjust = 0.0;  ///< c of 4.9.2, world units per time unit.
};

// The floor (core/math.h FloorPlane): primitives keep n . p >= offset + r_iso (3.5).

enum class Knob { SquashStretch, FollowThrough, Exaggeration };

/// `preserve volume [TOLERANCE] [spacing H]` (anim/volume_keeper.h): keep every object's
/// volume within TOLERANCE (a fraction of its rest volume) on every frame.
struct VolumePreservation {
  double tolerance = 0.01;
  double spacing = 0.0;  ///< The estimator's lattice spacing, world units; 0: automatic.
};

/// Every parameter an animation script (or `--set`) can give. The last setting wins.
/// anim/script_edit.cpp compares every field (a new one must be compared there too).
struct AnimParameters {
  Firmness firmness{0.9, 0.8};  ///< Components' firmness unless set per component.
  std::vector<std::pair<int, Firmness>> componentFirmness;  ///< (component, firmness).
  Firmness fleshFirmness{0.5, 0.9};
  FleshMotion fleshMotion = FleshMotion::Physical;
  PhysicsParameters physics;
  NetworkKind network = NetworkKind::Chain;
  std::vector<std::pair<int, NetworkKind>> componentNetwork;
  bool connectAdjacent = true;  ///< Closest pair of each joint-link edge (3.4.4).
  int iterations = 0;           ///< 0: the thesis's single traversal; N: up to N sweeps.
  std::optional<FloorPlane> floor;
  std::array<double, 3> knobs{0.0, 0.0, 0.0};  ///< Indexed by Knob; each in [-1, 1].
  std::optional<FrameRange> frames;            ///< `frames a b`: the default range.
  /// `settle N`: N frames of flesh physics with the components at rest before frame 0, so
  /// that hair already hangs at frame 0 (Fig 4.15, frame 0).
  int settleFrames = 0;
  /// `preserve volume ...`; none by default (the thesis's animation, volume unchecked).
  std::optional<VolumePreservation> preserveVolume;
};

struct AnimScript {
  std::string file;
  std::vector<MotionElement> elements;  ///< In script order, over all `object` sections.
  std::vector<ConnectDef> connections;
  std::vector<CoatDef> coats;
  std::vector<StrandDef> strands;
  AnimParameters parameters;
  /// The last frame any element touches (0 if none).
  int lastElementFrame() const {
    int last = 0;
    for (const auto& e : elements) last = e.last > last ? e.last : last;
    return last;
  }
};

}  // namespace clay::anim
