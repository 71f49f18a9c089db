// SPDX-License-Identifier: Apache-2.0
// Writing motion caches (docs/motion-cache.md), the format MotionCache reads: a header line
// then one line per frame with every world primitive. Numbers are written with the shortest
// text that reads back to the same double, so a cache reproduces its frames bit for bit.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "anim/motion_cache.h"
#include "core/scene.h"

namespace clay::anim {

/// The header line (without newline): {"model": ..., "iso": ..., "connections": [...]}.
std::string motionCacheHeader(const std::string& model, double iso,
                              const std::vector<MotionConnection>& connections);

/// A frame line (without newline): every primitive of `scene` in component order, with
/// "index" its rank within its component, and "end" for segments, "potential" always and
/// "blobbiness" for Blinn. `changed` holds (component index, rank)
/// pairs of `scene`. Precondition: scene.primitives are world primitives.
std::string motionCacheFrame(int frame, const Scene& scene,
                             const std::vector<std::pair<int, int>>& changed);

}  // namespace clay::anim
