// SPDX-License-Identifier: Apache-2.0
// A tight box around a scene's isosurface, for framing pictures on the surface itself
// rather than on the areas of influence around it (`clay render --fit surface`).
#pragma once

#include "core/math.h"
#include "core/scene.h"

namespace clay {

/// A box (world) around the isovolume F >= iso of `scene`: the bounding box of the points
/// of a lattice of `cells` cells per axis over scene.influenceBounds() where F >= iso,
/// grown by one cell on every side and clipped to that box. Parts of the isovolume
/// thinner than a cell that lie between lattice points may fall outside it, which is why
/// pictures keep the areas of influence as their default. Empty when no lattice point is
/// inside (or the scene is empty). Cost: (cells + 1)^3 field evaluations. Preconditions:
/// cells >= 1, scene.validate() passes.
Aabb surfaceBounds(const Scene& scene, int cells = 64);

}  // namespace clay
