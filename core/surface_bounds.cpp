// SPDX-License-Identifier: Apache-2.0
#include "core/surface_bounds.h"

#include <algorithm>

#include "core/check.h"
#include "core/field.h"

namespace clay {

Aabb surfaceBounds(const Scene& scene, int cells) {
  CLAY_CHECK_MSG(cells >= 1, "surfaceBounds needs at least one cell per axis");
  const Aabb box = scene.influenceBounds();
  Aabb inside;
  if (box.empty()) return inside;
  const SceneField field(scene);
  const Vec3 cell = (box.max - box.min) / double(cells);
  for (int i = 0; i <= cells; ++i) {
    for (int j = 0; j <= cells; ++j) {
      for (int k = 0; k <= cells; ++k) {
        const Vec3 p = box.min + cell.cwiseProduct(Vec3(i, j, k));
        if (field.value(p) >= scene.iso) inside.extend(p);
      }
    }
  }
  if (inside.empty()) return inside;
  // The surface lies within a cell of the inside lattice points around it.
  inside.min = (inside.min - cell).cwiseMax(box.min);
  inside.max = (inside.max + cell).cwiseMin(box.max);
  return inside;
}

}  // namespace clay
