// SPDX-License-Identifier: Apache-2.0
#include "pipeline/scene_json.h"

namespace clay::pipeline {

using json = nlohmann::ordered_json;

json vecJson(const Vec3& v) {
  return json::array({v.x(), v.y(), v.z()});
}

namespace {

json primitiveJson(const Primitive& p) {
  json j = {{"center", vecJson(p.center)},
            {"radius", p.radius()},
            {"strength", p.strength()},
            {"potential", std::string(potentialName(p.potential.kind()))}};
  if (p.generator == GeneratorKind::Segment) j["segment_end"] = vecJson(p.end);
  if (p.potential.kind() == PotentialKind::Blinn) j["blobbiness"] = p.potential.blobbiness();
  return j;
}

}  // namespace

json sceneJson(const Scene& scene) {
  json objects = json::array();
  for (const auto& obj : scene.objects) {
    json comps = json::array();
    for (int ci : obj.components) {
      const SceneComponent& c = scene.components[ci];
      json prims = json::array();
      for (std::uint32_t k = 0; k < c.primitiveCount; ++k) {
        prims.push_back(primitiveJson(scene.primitives[c.firstPrimitive + k]));
      }
      comps.push_back({{"name", c.name},
                       {"joint", c.joint},
                       {"colour", json::array({c.colour.r, c.colour.g, c.colour.b})},
                       {"primitives", prims}});
    }
    objects.push_back({{"name", obj.name}, {"components", comps}});
  }
  json pairs = json::array();
  for (auto [a, b] : scene.blending.pairs()) {
    pairs.push_back({scene.components[a].name,
                     scene.components[b].name});
  }
  const Aabb box = scene.influenceBounds();
  json out = {{"iso", scene.iso},
              {"objects", objects},
              {"blendable", pairs},
              {"bounds", {{"min", vecJson(box.min)}, {"max", vecJson(box.max)}}}};
  // Only where the script chose a contact rule, so the thesis's scripts print as before.
  if (scene.contact != ContactOptions{}) {
    out["contact"] = {{"rule", contactRuleName(scene.contact.rule)},
                      {"smooth", scene.contact.smooth}};
  }
  return out;
}

json sampleJson(const Scene& scene, const Vec3& p, const FieldSample& s) {
  json comp = nullptr;
  if (s.component >= 0) comp = scene.components[s.component].name;
  return {{"p", vecJson(p)},
          {"value", s.value},
          {"component", comp},
          {"gradient", vecJson(s.gradient)}};
}

}  // namespace clay::pipeline
