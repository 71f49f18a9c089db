// SPDX-License-Identifier: Apache-2.0
// JSON descriptions of scenes and field samples, as `clay info --json` and
// `clay field --json` print them (world space, full double precision).
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

#include "core/field.h"
#include "core/scene.h"

namespace clay::pipeline {

/// {"iso", "objects": [{"name", "components": [{"name", "joint", "colour",
/// "primitives": [{"center", "radius", "strength", "potential", "segment_end"?}]}]}],
/// "blendable": [["Obj/a", "Obj/b"], ...], "bounds": {"min", "max"}}.
nlohmann::ordered_json sceneJson(const Scene& scene);

/// {"p", "value", "component" (name or null), "gradient"}.
nlohmann::ordered_json sampleJson(const Scene& scene, const Vec3& p, const FieldSample& s);

/// [x, y, z].
nlohmann::ordered_json vecJson(const Vec3& v);

}  // namespace clay::pipeline
