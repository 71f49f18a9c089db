// SPDX-License-Identifier: Apache-2.0
// Positioning a model in the world (thesis 3.2.3): a breadth-first traversal of each
// object's appearance graph from its anchor, composing row-vector matrices.
#pragma once

#include <vector>

#include "core/math.h"
#include "core/scene.h"

namespace clay {

/// The result of a breadth-first traversal from an object's anchor.
struct Traversal {
  std::vector<int> order;       ///< Components in the order they were reached.
  std::vector<int> parent;      ///< Parent of order[k]; -1 for the anchor.
  std::vector<int> parentEdge;  ///< Edge (index into SceneObject::edges) that reached it.
  std::vector<int> cycleEdges;  ///< Edges that led to an already reached component.
};

/// Traverses `object`'s appearance graph from its anchor, edges in script order.
/// Components not reached are absent from `order`.
Traversal traverseFromAnchor(const SceneObject& object);

/// The world matrix of a component reached from `parentWorld` through `edge`.
/// A joint reached from a link: M = M_R * T(+t) * M_parent. A link reached from a joint:
/// M = T(-t) * M_R * M_parent, so that the link's local point t (where the script says the
/// joint's origin is) lands on the joint's origin whatever the link's rotation; with
/// M_R = I, the case of every script in the thesis, both equal M_R * M_Tpc * M_wp.
Mat4 childWorld(const Mat4& rotation, bool childIsJoint, const Vec3& t, const Mat4& parentWorld);

/// Recomputes every component's world matrix from the anchors, rotations and edges
/// (objects' `order` must be filled), then the world primitives.
void positionScene(Scene& scene);

}  // namespace clay
