// SPDX-License-Identifier: Apache-2.0
#include "anim/dance.h"

#include <algorithm>
#include <string>

#include "core/check.h"
#include "core/error.h"
#include "core/positioning.h"

namespace clay::anim {

Mat4 rotatoryMatrix(double alpha) {
  return rotationY(alpha);
}

Mat4 planeMatrix(double alpha, double beta) {
  // Ry(-beta) * Ry(beta) is the identity only to rounding; a movement that has not
  // started must leave the limb exactly where it is.
  if (alpha == 0.0) return Mat4::Identity();
  return rotationY(-beta) * rotationZ(alpha) * rotationY(beta);
}

Mat4 conicalMatrix(double alpha, double beta, double gamma, double delta) {
  if (alpha == 0.0 && beta == 0.0 && gamma == 0.0) return Mat4::Identity();
  return rotationZ(beta) * rotationY(alpha) * planeMatrix(gamma, delta);
}

double elementFraction(int frame, int first, int last) {
  if (first > last) {
    throw ModelError("motion element times " + std::to_string(first) + " " + std::to_string(last) +
                     ": the first frame is after the last");
  }
  const double f =
      (static_cast<double>(frame) - first + 1.0) / (static_cast<double>(last) - first + 1.0);
  return std::clamp(f, 0.0, 1.0);
}

Mat4 movementMatrix(const Movement& m, double fraction) {
  const auto& a = m.angles;
  switch (m.kind) {
    case MovementKind::Rotatory:
      return rotatoryMatrix(a[0] * fraction);
    case MovementKind::Plane:
      return planeMatrix(a[0] * fraction, a[1]);
    case MovementKind::Conical:
      return conicalMatrix(a[0] * fraction, a[1] * fraction, a[2] * fraction, a[3]);
    case MovementKind::Translate:
      return translationMatrix(m.translation * fraction);
  }
  return Mat4::Identity();
}

Pose neutralPose(size_t componentCount) {
  Pose p;
  p.movement.assign(componentCount, Mat4::Identity());
  p.translation.assign(componentCount, Vec3::Zero());
  return p;
}

Pose poseAt(const Scene& scene, const std::vector<MotionElement>& elements, int frame) {
  const size_t n = scene.components.size();
  Pose pose = neutralPose(n);
  for (const MotionElement& e : elements) {
    const double f = elementFraction(frame, e.first, e.last);
    for (const Movement& m : e.movements) {
      CLAY_CHECK(m.component >= 0 && static_cast<size_t>(m.component) < n);
      // An element that has not started contributes exactly nothing.
      if (f == 0.0) continue;
      const auto c = static_cast<size_t>(m.component);
      if (m.kind == MovementKind::Translate) {
        pose.translation[c] += m.translation * f;
      } else {
        pose.movement[c] = pose.movement[c] * movementMatrix(m, f);
      }
    }
  }
  return pose;
}

void positionPosed(Scene& scene, const Pose& pose) {
  const size_t n = scene.components.size();
  CLAY_CHECK(pose.movement.size() == n && pose.translation.size() == n);
  for (const SceneObject& obj : scene.objects) {
    for (size_t k = 0; k < obj.order.size(); ++k) {
      const auto ci = static_cast<size_t>(obj.order[k]);
      SceneComponent& c = scene.components[ci];
      // Skipping exact identities keeps the neutral pose bit-identical to positionScene.
      Mat4 rotation = rotationMatrix(c.rotation);
      if (pose.movement[ci] != Mat4::Identity()) rotation = pose.movement[ci] * rotation;
      if (obj.parent[k] < 0) {
        c.world = rotation * translationMatrix(obj.anchorTranslation);
      } else {
        const AppearanceEdge& edge = obj.edges[static_cast<size_t>(obj.parentEdge[k])];
        const Mat4& parentWorld = scene.components[static_cast<size_t>(obj.parent[k])].world;
        c.world = childWorld(rotation, c.joint, edge.displacement, parentWorld);
      }
      if (pose.translation[ci] != Vec3::Zero()) {
        c.world = c.world * translationMatrix(pose.translation[ci]);
      }
    }
  }
  scene.updateWorldPrimitives();
}

}  // namespace clay::anim
