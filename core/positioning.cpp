// SPDX-License-Identifier: Apache-2.0
#include "core/positioning.h"

#include <algorithm>
#include <deque>

namespace clay {

Traversal traverseFromAnchor(const SceneObject& object) {
  Traversal tr;
  if (object.anchor < 0) return tr;
  int maxIndex = object.anchor;
  for (int c : object.components) maxIndex = std::max(maxIndex, c);
  for (const auto& e : object.edges) maxIndex = std::max({maxIndex, e.joint, e.link});
  const auto n = static_cast<size_t>(maxIndex) + 1;
  // Edges incident to each component, in script order, so the traversal is O(edges).
  std::vector<std::vector<int>> incident(n);
  for (size_t e = 0; e < object.edges.size(); ++e) {
    incident[static_cast<size_t>(object.edges[e].joint)].push_back(static_cast<int>(e));
    incident[static_cast<size_t>(object.edges[e].link)].push_back(static_cast<int>(e));
  }
  std::vector<bool> seen(n, false), edgeUsed(object.edges.size(), false);
  std::deque<int> queue{object.anchor};
  seen[object.anchor] = true;
  tr.order.push_back(object.anchor);
  tr.parent.push_back(-1);
  tr.parentEdge.push_back(-1);
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    for (int e : incident[c]) {
      if (edgeUsed[e]) continue;
      edgeUsed[e] = true;
      const AppearanceEdge& edge = object.edges[e];
      const int other = edge.joint == c ? edge.link : edge.joint;
      if (seen[other]) {
        tr.cycleEdges.push_back(e);
        continue;
      }
      seen[other] = true;
      tr.order.push_back(other);
      tr.parent.push_back(c);
      tr.parentEdge.push_back(e);
      queue.push_back(other);
    }
  }
  return tr;
}

Mat4 childWorld(const Mat4& rotation, bool childIsJoint, const Vec3& t, const Mat4& parentWorld) {
  if (childIsJoint) return rotation * translationMatrix(t) * parentWorld;
  return translationMatrix(-t) * rotation * parentWorld;
}

void positionScene(Scene& scene) {
  for (const SceneObject& obj : scene.objects) {
    for (size_t k = 0; k < obj.order.size(); ++k) {
      SceneComponent& c = scene.components[static_cast<size_t>(obj.order[k])];
      const Mat4 rotation = rotationMatrix(c.rotation);
      if (obj.parent[k] < 0) {
        c.world = rotation * translationMatrix(obj.anchorTranslation);
        continue;
      }
      const AppearanceEdge& edge = obj.edges[static_cast<size_t>(obj.parentEdge[k])];
      const Mat4& parentWorld = scene.components[static_cast<size_t>(obj.parent[k])].world;
      c.world = childWorld(rotation, c.joint, edge.displacement, parentWorld);
    }
  }
  scene.updateWorldPrimitives();
}

}  // namespace clay
