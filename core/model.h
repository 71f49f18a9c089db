// SPDX-License-Identifier: Apache-2.0
// A modelling script as written (thesis 3.2.2): objects, their components in local
// coordinates, and the lines that form the appearance graph. Names are unresolved here;
// `buildScene` (scene_builder.h) checks them and positions everything in the world.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/colour.h"
#include "core/contact.h"
#include "core/math.h"
#include "core/primitive.h"
#include "core/source.h"

namespace clay {

/// A name as written in a script, with where it was written.
struct NameRef {
  std::string name;
  SourceLocation location;
};

struct ComponentDef {
  std::string name;
  SourceLocation location;
  Vec3 rotation = Vec3::Zero();       ///< (ax, ay, az) in degrees: M_R = Rx * Ry * Rz.
  std::optional<Colour> colour;       ///< Overrides the object's colour.
  std::vector<Primitive> primitives;  ///< In the component's local coordinates.
  std::vector<SourceLocation> primitiveLocations;
};

/// `joint J between A (tA) B (tB)`: tA is the position of J's origin in A's local
/// coordinates, tB likewise in B's (READING-NOTES decision 1).
struct ArticulationDef {
  SourceLocation location;
  NameRef joint;
  NameRef linkA;
  Vec3 tA = Vec3::Zero();
  NameRef linkB;
  Vec3 tB = Vec3::Zero();
};

/// `joint J attachedto L (t)`: t is J's origin in L's local coordinates.
struct AttachmentDef {
  SourceLocation location;
  NameRef joint;
  NameRef link;
  Vec3 t = Vec3::Zero();
};

/// `anchor C (t)`: C's origin is placed at t in world coordinates.
struct AnchorDef {
  SourceLocation location;
  NameRef component;
  Vec3 t = Vec3::Zero();
};

/// `blendable A B`: A and B blend although the graph would not make them. Names may be
/// qualified (`Other/comp`) to reach another object, and may name one instance (`J#2`).
struct BlendableDef {
  SourceLocation location;
  NameRef a;
  NameRef b;
};

/// `skin radius R cover C1 C2 ... end` (Fig 4.21): a coat of flesh of radius R over the
/// listed components. The model only checks the names; the flesh layer (anim/flesh.h)
/// makes the coat.
struct SkinDef {
  SourceLocation location;
  double radius = 0.0;
  std::vector<NameRef> cover;
};

struct ObjectDef {
  std::string name;
  SourceLocation location;
  std::optional<Colour> colour;
  std::vector<ComponentDef> components;
  std::vector<NameRef> singleJoints;  ///< `joint J` alone.
  std::vector<ArticulationDef> articulations;
  std::vector<AttachmentDef> attachments;
  std::optional<AnchorDef> anchor;
  std::optional<SourceLocation> blendAll;  ///< `blendable all`: every pair blends.
  std::vector<BlendableDef> blendables;
  std::vector<SkinDef> skins;
};

struct ModelDef {
  std::string file;  ///< Where the script came from, for diagnostics and metadata.
  double iso = 0.0;
  SourceLocation isoLocation;
  ContactOptions contact;                      ///< `contact sum|max [smooth R]`.
  std::optional<SourceLocation> contactLocation;  ///< Where it was given, if it was.
  std::vector<ObjectDef> objects;
};

}  // namespace clay
