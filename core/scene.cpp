// SPDX-License-Identifier: Apache-2.0
#include "core/scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace clay {

int Scene::findComponent(std::string_view name) const {
  for (size_t i = 0; i < components.size(); ++i) {
    if (components[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Scene::componentOfPrimitive(std::uint32_t i) const {
  // Components own contiguous, increasing ranges: binary search on firstPrimitive.
  auto it = std::upper_bound(
      components.begin(), components.end(), i,
      [](std::uint32_t v, const SceneComponent& c) { return v < c.firstPrimitive; });
  return static_cast<int>(it - components.begin()) - 1;
}

Aabb Scene::influenceBounds() const {
  Aabb box;
  for (const auto& p : primitives) box.extend(p.bounds());
  return box;
}

std::vector<Vec3> Scene::componentColours() const {
  std::vector<Vec3> out;
  out.reserve(components.size());
  for (const auto& c : components) out.emplace_back(c.colour.r, c.colour.g, c.colour.b);
  return out;
}

std::vector<std::string> Scene::componentNames() const {
  std::vector<std::string> names;
  names.reserve(components.size());
  for (const auto& c : components) names.push_back(c.name);
  return names;
}

void Scene::validate() const {
  if (!std::isfinite(iso) || iso <= 0.0) {
    throw ModelError(fmt::format("isovalue must be a positive number, got {}", iso));
  }
  if (!std::isfinite(contact.smooth) || contact.smooth < 0.0) {
    throw ModelError(
        fmt::format("the contact blend's range must be >= 0 and finite, got {}", contact.smooth));
  }
  if (contact.rule == ContactRule::Overlap && contact.smooth > 0.0) {
    throw ModelError("`contact overlap` has no contact surface whose rims `smooth` could blend");
  }
  if (blending.size() != components.size()) {
    throw ModelError(fmt::format("blending graph has {} components, scene has {}", blending.size(),
                                 components.size()));
  }
  if (primitives.size() != localPrimitives.size()) {
    throw ModelError("world and local primitive lists differ in length");
  }
  std::uint32_t next = 0;
  for (const auto& c : components) {
    if (c.firstPrimitive != next) {
      throw ModelError(
          fmt::format("component '{}': primitives are not grouped by component", c.name));
    }
    next += c.primitiveCount;
    for (std::uint32_t k = 0; k < c.primitiveCount; ++k) {
      if (auto problem = primitives[c.firstPrimitive + k].problem()) {
        throw ModelError(fmt::format("{} primitive {}: {}", c.name, k + 1, *problem));
      }
    }
  }
  if (next != primitives.size()) {
    throw ModelError("some primitives belong to no component");
  }
}

int Scene::addComponent(SceneComponent component, const std::vector<Primitive>& localPrims) {
  component.firstPrimitive = static_cast<std::uint32_t>(localPrimitives.size());
  component.primitiveCount = static_cast<std::uint32_t>(localPrims.size());
  for (const auto& p : localPrims) {
    localPrimitives.push_back(p);
    primitives.push_back(p.transformed(component.world));
  }
  components.push_back(std::move(component));
  blending.resize(components.size());
  return static_cast<int>(components.size()) - 1;
}

void Scene::updateWorldPrimitives() {
  primitives.resize(localPrimitives.size());
  for (const auto& c : components) {
    for (std::uint32_t k = c.firstPrimitive; k < c.firstPrimitive + c.primitiveCount; ++k) {
      primitives[k] = localPrimitives[k].transformed(c.world);
    }
  }
}

}  // namespace clay
