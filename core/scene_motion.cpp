// SPDX-License-Identifier: Apache-2.0
#include "core/scene_motion.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <map>
#include <string>

#include "core/check.h"

namespace clay {
namespace {

// The points that carry a component's orientation: reference points and segment ends.
std::vector<Vec3> frameOf(const Scene& s, const SceneComponent& c) {
  std::vector<Vec3> points;
  for (std::uint32_t k = c.firstPrimitive; k < c.firstPrimitive + c.primitiveCount; ++k) {
    const Primitive& p = s.primitives[k];
    points.push_back(p.referencePoint());
    if (p.generator == GeneratorKind::Segment) {
      points.push_back(p.center);
      points.push_back(p.end);
    }
  }
  return points;
}

Vec3 centroid(const std::vector<Vec3>& points) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : points) c += p;
  return c / double(points.size());
}

// The rotation R minimising sum |R (p - p0) - (q - q0)|² (Kabsch), degenerate cases as
// estimateMotion says. Precondition: p.size() == q.size() > 0.
Mat3 bestRotation(const std::vector<Vec3>& p, const std::vector<Vec3>& q) {
  const Vec3 p0 = centroid(p), q0 = centroid(q);
  Mat3 h = Mat3::Zero();
  for (size_t k = 0; k < p.size(); ++k) h += (p[k] - p0) * (q[k] - q0).transpose();
  const Eigen::JacobiSVD<Mat3> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 sv = svd.singularValues();
  if (!(sv[0] > 0.0)) return Mat3::Identity();  // one point: no orientation
  if (sv[1] <= 1e-12 * sv[0]) {
    // Collinear: the smallest rotation taking the line's direction onto its new one.
    const Vec3 a = svd.matrixU().col(0), b = svd.matrixV().col(0);
    return Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
  }
  Mat3 d = Mat3::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixV() * d * svd.matrixU().transpose();
}

// Whether `q` is `p` moved rigidly by the rotation r (and a translation), to a millionth of
// the largest displacement.
bool rigid(const std::vector<Vec3>& p, const std::vector<Vec3>& q, const Mat3& r) {
  const Vec3 p0 = centroid(p), q0 = centroid(q);
  double residual = 0.0, displacement = 0.0;
  for (size_t k = 0; k < p.size(); ++k) {
    residual = std::max(residual, (r * (p[k] - p0) + q0 - q[k]).norm());
    displacement = std::max(displacement, (q[k] - p[k]).norm());
  }
  return residual <= 1e-6 * displacement + 1e-12 * (1.0 + p0.norm());
}

// The matching component of `other`, or null when it has no component of that name and
// primitive count (its motion then cannot be differenced).
const SceneComponent* match(const Scene* other, const std::map<std::string, int>& names,
                            const SceneComponent& c) {
  if (!other) return nullptr;
  const auto it = names.find(c.name);
  if (it == names.end()) return nullptr;
  const SceneComponent& o = other->components[it->second];
  return o.primitiveCount == c.primitiveCount ? &o : nullptr;
}

std::map<std::string, int> nameIndex(const Scene* s) {
  std::map<std::string, int> names;
  if (s) {
    for (size_t c = 0; c < s->components.size(); ++c) names.emplace(s->components[c].name, int(c));
  }
  return names;
}

}  // namespace

bool SceneMotion::moving() const {
  for (const Mat3& a : linear) {
    if (!a.isZero(0.0)) return true;
  }
  for (const Vec3& w : offset) {
    if (!w.isZero(0.0)) return true;
  }
  return false;
}

SceneMotion stillMotion(const Scene& scene) {
  SceneMotion m;
  m.linear.assign(scene.components.size(), Mat3::Zero());
  m.centre.assign(scene.components.size(), Vec3::Zero());
  m.offset.assign(scene.primitives.size(), Vec3::Zero());
  return m;
}

SceneMotion estimateMotion(const Scene* before, const Scene& now, const Scene* after,
                           double framesPerSecond) {
  CLAY_CHECK(framesPerSecond > 0.0);
  SceneMotion m = stillMotion(now);
  m.framesPerSecond = framesPerSecond;
  const auto beforeNames = nameIndex(before), afterNames = nameIndex(after);
  for (size_t ci = 0; ci < now.components.size(); ++ci) {
    const SceneComponent& c = now.components[ci];
    if (c.primitiveCount == 0) continue;
    const SceneComponent* b = match(before, beforeNames, c);
    const SceneComponent* a = match(after, afterNames, c);
    if (!a && !b) continue;
    // Frames between the two positions differenced: 2 for central differences, else 1.
    const double span = (a && b) ? 2.0 : 1.0;
    const Scene& sa = a ? *after : now;
    const Scene& sb = b ? *before : now;
    const SceneComponent& ca = a ? *a : c;
    const SceneComponent& cb = b ? *b : c;
    const std::vector<Vec3> here = frameOf(now, c);
    const std::vector<Vec3> there = a ? frameOf(sa, ca) : here, back = b ? frameOf(sb, cb) : here;
    const Mat3 ra = a ? bestRotation(here, there) : Mat3::Identity();
    const Mat3 rb = b ? bestRotation(here, back) : Mat3::Identity();
    // Only a component that moves as one piece has a rigid part: for one whose primitives
    // move each their own way (a blob's, a coat of flesh) the fit explains nothing, and its
    // changes from frame to frame would make every voxel of it change.
    if (rigid(here, there, ra) && rigid(here, back, rb)) {
      m.linear[ci] = (ra - rb) * (framesPerSecond / span);
    }
    m.centre[ci] = centroid(here);
    for (std::uint32_t k = 0; k < c.primitiveCount; ++k) {
      const Vec3 x = now.primitives[c.firstPrimitive + k].referencePoint();
      const Vec3 xa = sa.primitives[ca.firstPrimitive + k].referencePoint();
      const Vec3 xb = sb.primitives[cb.firstPrimitive + k].referencePoint();
      const Vec3 v = (xa - xb) * (framesPerSecond / span);
      m.offset[c.firstPrimitive + k] = v - m.linear[ci] * (x - m.centre[ci]);
    }
  }
  return m;
}

}  // namespace clay
