// SPDX-License-Identifier: Apache-2.0
// The field on a plane, pixel by pixel: what `clay slice` and `clay view` draw (regions of
// the winning components, the isocontour, contact surfaces, primitives' areas of
// influence). From a scene (the ABC field itself, so contact lines can be located where
// F_A = F_B to sub-pixel accuracy) or from baked .vdb grids (density and component).
#pragma once

#include <openvdb/openvdb.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/field.h"
#include "core/plane_section.h"
#include "core/scene.h"
#include "frames/frame.h"
#include "frames/frame_check.h"

namespace clay::vdb {

/// The pixels' place on the plane: pixel (i, j), row j counted from the top, has its
/// centre at plane coordinates (aMin + (i + 0.5) pixel, bMax - (j + 0.5) pixel).
struct SliceWindow {
  double aMin = 0, bMax = 0;
  double pixel = 1;  ///< Pixel size, world units.
  int width = 0, height = 0;

  Eigen::Vector2d centre(int i, int j) const {
    return {aMin + (i + 0.5) * pixel, bMax - (j + 0.5) * pixel};
  }
};

/// A window of width x height pixels centred on the projection of `box` onto `plane`,
/// with square pixels large enough that the whole projection fits, plus `margin` (a
/// fraction of the size) on each side. Precondition: box not empty, width, height > 0.
SliceWindow fitWindow(const Aabb& box, const SlicePlane& plane, int width, int height,
                      double margin = 0.04);

/// Where a primitive's area of influence is cut, for drawing (Fig 3.3a).
struct PrimitiveSection {
  std::vector<Eigen::Vector2d> outline;  ///< Plane coordinates, closed.
  bool positive = true;                  ///< Strength > 0.
  int component = -1;
};

struct SliceRaster {
  SlicePlane plane;
  SliceWindow window;
  double iso = 0.5;
  std::vector<float> value;          ///< F (ABC field, or density), row-major from the top.
  std::vector<std::int32_t> winner;  ///< The winning component where F >= iso, else -1.
  std::vector<std::string> names;    ///< Component names, by index.
  std::vector<Vec3> colours;         ///< Component colours (linear RGB in [0, 1]).
  /// Pairs (a, b), a < b, of unblendable components whose inside regions meet in the
  /// slice, each with a field that is zero on their contact line: F_a - F_b from a scene,
  /// +1 / -1 on a's / b's pixels from grids (so the line is then within a pixel).
  std::vector<std::pair<int, int>> contactPairs;
  std::vector<std::vector<float>> contactFields;
  std::vector<PrimitiveSection> sections;  ///< Scenes only.

  std::size_t index(int i, int j) const {
    return std::size_t(j) * std::size_t(window.width) + std::size_t(i);
  }
};

/// Samples the ABC field of `scene` (with `options`) on the window's pixel centres, in
/// parallel over rows. Contact pairs are the unblendable pairs that are the top two
/// undeformed component fields at some inside pixel. Throws RefusedError when the window has
/// more than 2^26 pixels.
SliceRaster sliceScene(const Scene& scene, const FieldOptions& options, const SlicePlane& plane,
                       const SliceWindow& window);

/// Samples a baked frame: its `field` (trilinear) against the isovalue (else its fog `density`
/// against one half), the `component`
/// labels (nearest voxel; may be null: one region) and `Cd` (may be null) for each
/// component's fill, the mean over its pixels. The component names label the regions
/// (missing names become "component k"). Touching labels are contacts unless the frame's
/// blendable pairs (when it records them) list them. Same limit as sliceScene.
/// Preconditions: frame.field or frame.density is not null; component labels are below
/// kMaxUnnamedComponents (as readFrame checks them).
SliceRaster sliceGrids(const frames::Frame& frame, const SlicePlane& plane, const SliceWindow& window);

/// The box where a grid's active voxels lie (world), for fitWindow.
Aabb activeBounds(const openvdb::FloatGrid& grid);

}  // namespace clay::vdb
