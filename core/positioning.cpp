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
  std::vector<bool> seen(static_cast<size_t>(maxIndex) + 1, false);
  std::vector<bool> edgeUsed(object.edges.size(), false);
  std::deque<int> queue{object.anchor};
  seen[static_cast<size_t>(object.anchor)] = true;
  tr.order.push_back(object.anchor);
  tr.parent.push_back(-1);
  tr.parentEdge.push_back(-1);
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    for (size_t e = 0; e < object.edges.size(); ++e) {
      if (edgeUsed[e]) continue;
      const AppearanceEdge& edge = object.edges[e];
      int other;
      if (edge.joint == c) {
        other = edge.link;
      } else if (edge.link == c) {
        other = edge.joint;
      } else {
        continue;
      }
      edgeUsed[e] = true;
      if (seen[static_cast<size_t>(other)]) {
        tr.cycleEdges.push_back(static_cast<int>(e));
        continue;
      }
      seen[static_cast<size_t>(other)] = true;
      tr.order.push_back(other);
      tr.parent.push_back(c);
      tr.parentEdge.push_back(static_cast<int>(e));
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
