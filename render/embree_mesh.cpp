// SPDX-License-Identifier: Apache-2.0
#include "render/embree_mesh.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"

namespace clay::render {

namespace {

const char* errorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "unrecognised error";
}

[[noreturn]] void throwEmbree(RTCError code, const std::string& what) {
  const std::string message = std::string("Embree: ") + what + ": " + errorName(code);
  if (code == RTC_ERROR_OUT_OF_MEMORY) throw RefusedError(message);
  throw ModelError(message);
}

// Throws if `device` (or device creation, for null) has recorded an error since the last
// check; rtcGetDeviceError also clears it.
void check(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE) throwEmbree(code, what);
}

void fillRay(RTCRay& r, const Ray& ray, double tMax) {
  r.org_x = float(ray.origin.x());
  r.org_y = float(ray.origin.y());
  r.org_z = float(ray.origin.z());
  r.dir_x = float(ray.direction.x());
  r.dir_y = float(ray.direction.y());
  r.dir_z = float(ray.direction.z());
  r.tnear = float(ray.tMin);
  r.tfar = std::isinf(tMax) ? std::numeric_limits<float>::infinity() : float(tMax);
  r.time = 0;
  r.mask = 0xffffffffu;
  r.id = 0;
  r.flags = 0;
}

}  // namespace

EmbreeMesh::EmbreeMesh(const TriangleMesh& mesh) {
  const std::size_t nPoints = mesh.points.size();
  for (const Vec3& p : mesh.points) {
    if (!isFinite(p)) throw ModelError("ray tracing: the mesh has a non-finite point");
  }
  for (const auto& tri : mesh.triangles) {
    for (std::uint32_t i : tri) {
      if (i >= nPoints) {
        throw ModelError("ray tracing: a triangle refers to point " + std::to_string(i) + " of " +
                         std::to_string(nPoints));
      }
    }
  }
  if (nPoints > 0xffffffffu || mesh.triangles.size() > 0xffffffffu) {
    throw RefusedError("ray tracing: the mesh has more than 2^32 points or triangles");
  }

  device_ = rtcNewDevice(nullptr);
  if (!device_) throwEmbree(rtcGetDeviceError(nullptr), "cannot create a device");
  try {
    scene_ = rtcNewScene(device_);
    check(device_, "cannot create a scene");
    if (!mesh.triangles.empty()) {
      RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      check(device_, "cannot create a triangle geometry");
      // Embree-allocated buffers get the padding its SIMD loads need past the last vertex.
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
          geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nPoints));
      auto* idx = static_cast<std::uint32_t*>(
          rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                  3 * sizeof(std::uint32_t), mesh.triangles.size()));
      if (!v || !idx) {
        rtcReleaseGeometry(geometry);
        check(device_, "cannot allocate the mesh buffers");
        throw RefusedError("Embree: cannot allocate the mesh buffers");
      }
      for (std::size_t i = 0; i < nPoints; ++i) {
        for (int a = 0; a < 3; ++a) v[3 * i + a] = float(mesh.points[i][a]);
      }
      for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        for (int a = 0; a < 3; ++a) idx[3 * i + a] = mesh.triangles[i][a];
      }
      rtcCommitGeometry(geometry);
      rtcAttachGeometry(scene_, geometry);
      rtcReleaseGeometry(geometry);  // the scene keeps it (and its buffers) alive
      check(device_, "cannot attach the mesh");
      vertices_ = v;
      indices_ = idx;
      triangleCount_ = mesh.triangles.size();
    }
    rtcCommitScene(scene_);
    check(device_, "cannot build the ray tracing acceleration structure");
  } catch (...) {
    release();
    throw;
  }
}

EmbreeMesh::~EmbreeMesh() {
  release();
}

EmbreeMesh::EmbreeMesh(EmbreeMesh&& other) noexcept
    : device_(std::exchange(other.device_, nullptr)),
      scene_(std::exchange(other.scene_, nullptr)),
      vertices_(std::exchange(other.vertices_, nullptr)),
      indices_(std::exchange(other.indices_, nullptr)),
      triangleCount_(std::exchange(other.triangleCount_, 0)) {}

EmbreeMesh& EmbreeMesh::operator=(EmbreeMesh&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, nullptr);
    scene_ = std::exchange(other.scene_, nullptr);
    vertices_ = std::exchange(other.vertices_, nullptr);
    indices_ = std::exchange(other.indices_, nullptr);
    triangleCount_ = std::exchange(other.triangleCount_, 0);
  }
  return *this;
}

void EmbreeMesh::release() noexcept {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
  scene_ = nullptr;
  device_ = nullptr;
  vertices_ = nullptr;
  indices_ = nullptr;
  triangleCount_ = 0;
}

Hit EmbreeMesh::intersect(const Ray& ray, double tMax) const {
  Hit hit;
  if (triangleCount_ == 0) return hit;
  RTCIntersectContext context;  // per call: queries share nothing mutable
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  fillRay(rh.ray, ray, tMax);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  hit.t = double(rh.ray.tfar);
  hit.primId = rh.hit.primID;
  hit.u = double(rh.hit.u);
  hit.v = double(rh.hit.v);
  // From the stored vertices rather than Embree's Ng, so the orientation follows the
  // mesh's counter-clockwise convention by construction.
  const std::uint32_t* t = indices_ + 3 * std::size_t(hit.primId);
  auto point = [&](std::uint32_t i) {
    const float* p = vertices_ + 3 * std::size_t(i);
    return Vec3(double(p[0]), double(p[1]), double(p[2]));
  };
  const Vec3 p0 = point(t[0]);
  const Vec3 n = (point(t[1]) - p0).cross(point(t[2]) - p0);
  const double len = n.norm();
  hit.geometricNormal = len > 0 ? Vec3(n / len) : Vec3(-ray.direction.normalized());
  return hit;
}

bool EmbreeMesh::occluded(const Ray& ray, double tMax) const {
  if (triangleCount_ == 0) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r;
  fillRay(r, ray, tMax);
  rtcOccluded1(scene_, &context, &r);
  // Embree sets tfar to -inf when something blocks the ray.
  return r.tfar < 0 && std::isinf(r.tfar);
}

}  // namespace clay::render
