// SPDX-License-Identifier: Apache-2.0
// A TriangleMesh as an Embree 3 scene for ray queries: the renderer's (and any other
// ray caster's) only contact with Embree. The scene is immutable after construction, so
// queries may run concurrently from any number of threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "core/math.h"
#include "core/triangle_mesh.h"
#include "render/camera.h"

// Embree's handles, without including its headers here.
struct RTCDeviceTy;
struct RTCSceneTy;

namespace clay::render {

/// The nearest intersection of a ray with the mesh.
struct Hit {
  static constexpr std::uint32_t kNone = 0xffffffffu;
  double t = std::numeric_limits<double>::infinity();  ///< Ray parameter (world distance
                                                       ///< for a unit direction).
  std::uint32_t primId = kNone;  ///< Index into TriangleMesh::triangles; kNone on a miss.
  /// Barycentrics: the hit point is (1 - u - v) * p0 + u * p1 + v * p2 of the triangle.
  double u = 0, v = 0;
  /// Unit normal of the triangle's plane, oriented by its counter-clockwise winding (so
  /// outward for a mesh following TriangleMesh's convention), whichever side was hit.
  Vec3 geometricNormal = Vec3::Zero();

  bool hit() const { return primId != kNone; }
};

class EmbreeMesh {
 public:
  /// Builds the scene (BVH) of `mesh`'s points and triangles, copied as floats; attributes
  /// are not used. An empty mesh gives a scene every ray misses. Throws ModelError for
  /// indices out of range or non-finite points, RefusedError when Embree runs out of memory
  /// or the mesh exceeds Embree's 32-bit counts, ModelError for other Embree errors (the
  /// message has Embree's error code and text).
  explicit EmbreeMesh(const TriangleMesh& mesh);
  ~EmbreeMesh();
  EmbreeMesh(const EmbreeMesh&) = delete;
  EmbreeMesh& operator=(const EmbreeMesh&) = delete;
  EmbreeMesh(EmbreeMesh&& other) noexcept;
  EmbreeMesh& operator=(EmbreeMesh&& other) noexcept;

  /// The nearest hit of `ray` with t in [ray.tMin, tMax] (world units along the direction,
  /// which need not be unit length). Thread-safe.
  Hit intersect(const Ray& ray, double tMax = std::numeric_limits<double>::infinity()) const;

  /// True if any triangle is hit with t in [ray.tMin, tMax]: shadow and visibility rays,
  /// cheaper than intersect. Thread-safe.
  bool occluded(const Ray& ray, double tMax) const;

  std::size_t triangleCount() const { return triangleCount_; }

 private:
  void release() noexcept;

  RTCDeviceTy* device_ = nullptr;
  RTCSceneTy* scene_ = nullptr;
  const float* vertices_ = nullptr;         // Embree-owned, 3 floats per point
  const std::uint32_t* indices_ = nullptr;  // Embree-owned, 3 per triangle
  std::size_t triangleCount_ = 0;
};

}  // namespace clay::render
