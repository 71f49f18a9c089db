// SPDX-License-Identifier: Apache-2.0
// A scene in the world: component instances of every object with their world transforms,
// the primitives in world coordinates, the appearance graph and the blending properties.
// Built from a script by `buildScene` or assembled by code (tests, animation, flesh).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/blending.h"
#include "core/colour.h"
#include "core/contact.h"
#include "core/math.h"
#include "core/primitive.h"

namespace clay {

/// One component instance: a link, or one placement of a joint. A joint placed by k > 1
/// `between` lines has k instances named `Object/joint#1` ... `#k` in script order.
struct SceneComponent {
  std::string name;        ///< "Object/component" or "Object/joint#k".
  std::string definition;  ///< The component's name in the script ("joint").
  int object = 0;
  bool joint = false;
  Colour colour;
  Vec3 rotation = Vec3::Zero();   ///< Local rotation (ax, ay, az), degrees.
  Mat4 world = Mat4::Identity();  ///< Local to world, row-vector convention.
  /// The component's primitives are scene.primitives[first, first + count).
  std::uint32_t firstPrimitive = 0;
  std::uint32_t primitiveCount = 0;
};

/// An edge of the appearance graph: `displacement` is the joint instance's origin in the
/// link's local coordinates.
struct AppearanceEdge {
  int joint = 0;
  int link = 0;
  Vec3 displacement = Vec3::Zero();
};

struct SceneObject {
  std::string name;
  std::vector<int> components;  ///< Its component instances, in script order.
  int anchor = -1;
  Vec3 anchorTranslation = Vec3::Zero();
  std::vector<AppearanceEdge> edges;
  /// Breadth-first order from the anchor, with each component's parent (-1 for the anchor)
  /// and the edge that reached it: the positioning order of thesis 3.2.3.
  std::vector<int> order;
  std::vector<int> parent;      ///< Indexed like `order`.
  std::vector<int> parentEdge;  ///< Index into `edges`; -1 for the anchor.
};

/// A coat of flesh requested by `skin radius R cover ...` (created by the flesh layer).
struct SceneSkin {
  int object = 0;
  double radius = 0.0;
  std::vector<int> components;
};

class Scene {
 public:
  double iso = 0.5;
  std::vector<SceneObject> objects;
  std::vector<SceneComponent> components;
  /// Primitives in local coordinates, grouped by component in component order.
  std::vector<Primitive> localPrimitives;
  /// The same primitives in world coordinates.
  std::vector<Primitive> primitives;
  BlendingGraph blending;
  /// How unblendable components meet (`contact` in the script; the thesis's rule by default).
  ContactOptions contact;
  std::vector<SceneSkin> skins;
  /// The script the scene came from ("" when assembled by code).
  std::string sourceFile;

  /// The component instance named `name` ("Object/component", "Object/joint#2"), or -1.
  int findComponent(std::string_view name) const;
  /// Index of the component owning primitive i. Precondition: i < primitives.size().
  int componentOfPrimitive(std::uint32_t i) const;
  /// Box around every primitive's area of influence: the field is zero outside it.
  Aabb influenceBounds() const;
  /// Every component name, in order (for suggestions).
  std::vector<std::string> componentNames() const;
  /// Every component's colour as linear RGB, in order (as blendColours takes them).
  std::vector<Vec3> componentColours() const;

  /// Checks the invariants the field relies on: iso > 0 and finite, a contact range >= 0
  /// and finite, primitives grouped by component, every primitive evaluable, blending graph
  /// sized to the components.
  /// Throws ModelError naming the offending primitive ("Dancer/head primitive 2: ...").
  void validate() const;

  /// Appends a component owning `localPrims` (placed by `world`); returns its index.
  /// Components must be added in order, so primitives stay grouped.
  int addComponent(SceneComponent component, const std::vector<Primitive>& localPrims);
  /// Recomputes every world primitive from its local primitive and its component's
  /// world transform.
  void updateWorldPrimitives();
};

}  // namespace clay
