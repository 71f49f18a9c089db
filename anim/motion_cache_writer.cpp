// SPDX-License-Identifier: Apache-2.0
#include "anim/motion_cache_writer.h"

#include <nlohmann/json.hpp>

namespace clay::anim {
namespace {

using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) {
  return Json::array({v.x(), v.y(), v.z()});
}

}  // namespace

std::string motionCacheHeader(const std::string& model, double iso,
                              const std::vector<MotionConnection>& connections) {
  Json header;
  header["model"] = model;
  header["iso"] = iso;
  Json list = Json::array();
  for (const MotionConnection& c : connections) {
    Json j;
    j["a"] = Json::array({c.a, c.aIndex});
    j["b"] = Json::array({c.b, c.bIndex});
    j["r_min"] = c.rMin;
    j["r_max"] = c.rMax;
    list.push_back(std::move(j));
  }
  header["connections"] = std::move(list);
  return header.dump();
}

std::string motionCacheFrame(int frame, const Scene& scene,
                             const std::vector<std::pair<int, int>>& changed) {
  Json line;
  line["frame"] = frame;
  Json prims = Json::array();
  for (const SceneComponent& comp : scene.components) {
    for (std::uint32_t k = 0; k < comp.primitiveCount; ++k) {
      const Primitive& p = scene.primitives[comp.firstPrimitive + k];
      Json j;
      j["component"] = comp.name;
      j["index"] = k;
      j["center"] = vec(p.center);
      if (p.generator == GeneratorKind::Segment) j["end"] = vec(p.end);
      j["radius"] = p.radius();
      j["strength"] = p.strength();
      // Always named: a reader would otherwise take the kind from the model's primitive at
      // the same index, which need not be this one's.
      j["potential"] = std::string(potentialName(p.potential.kind()));
      if (p.potential.kind() == PotentialKind::Blinn) j["blobbiness"] = p.potential.blobbiness();
      prims.push_back(std::move(j));
    }
  }
  line["primitives"] = std::move(prims);
  Json ch = Json::array();
  for (const auto& [component, index] : changed) {
    ch.push_back(Json::array({scene.components[component].name, index}));
  }
  line["changed"] = std::move(ch);
  return line.dump();
}

}  // namespace clay::anim
