// SPDX-License-Identifier: Apache-2.0
// One frame of a sequence as grids: what the sampler produces, the writer writes, the
// reader returns and the frame commands work on.
#pragma once

#include <openvdb/openvdb.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/scene.h"
#include "frames/vocabulary.h"

namespace clay::frames {

/// What a frame's grids describe; written as metadata on the file and on every grid.
struct FrameMetadata {
  /// The file's number in its sequence (the animation frame plus any frame offset:
  /// pipeline/frame_numbering.h); written as `frame` metadata.
  int fileNumber = 1;
  /// The animation's own frame number when a --frame-offset renumbered the files (fileNumber =
  /// animationFrame + offset); nullopt when they agree.
  std::optional<int> animationFrame;
  double fps = 24.0;                    ///< Frames per second: `vel` is in world units per second.
  double iso = 0.0;                     ///< The ABC field's isovalue; 0 when unknown.
  std::string model;                    ///< The model script's path as given.
  std::vector<std::string> components;  ///< Component names by index ("Obj/comp").
  /// The blendable pairs (a < b, component indices), so that readers know which touching
  /// components have a contact surface between them; nullopt when unknown (files from
  /// other tools, or from Clay before it wrote them).
  std::optional<std::vector<std::pair<int, int>>> blendable;
};

/// The part of a frame's metadata its scene decides: the isovalue, the component names and
/// the blendable pairs (the rest, where the frame is in its sequence, left at defaults).
FrameMetadata sceneMetadata(const Scene& scene);

/// The grids of one frame (docs/baking.md); any may be null. Grids a sampler makes share
/// one transform: voxel (i,j,k) centred at (i,j,k)·h, world units, +Y up.
struct Frame {
  /// "field": the ABC scene field F_Wdef at voxel centres, active over every area of
  /// influence; background 0. Inside where >= meta.iso.
  openvdb::FloatGrid::Ptr field;
  /// "density": a fog volume of the objects' union in [0, 1]: 1 inside, 0 outside, a ramp
  /// of two voxels with 0.5 on the surface; background 0.
  openvdb::FloatGrid::Ptr density;
  /// "surface": a narrow-band level set of the union, negative inside, world units.
  openvdb::FloatGrid::Ptr surface;
  /// "vel": velocity, world units per second, active over density's and surface's voxels.
  openvdb::Vec3SGrid::Ptr velocity;
  openvdb::Int32Grid::Ptr component;  ///< "component": winning component; background -1.
  openvdb::Vec3SGrid::Ptr colour;     ///< "Cd": field-weighted linear RGB; background 0.
  FrameMetadata meta;
  /// True when `density` is an old file's raw field (no "field" grid, density carrying the
  /// field's isovalue): readers then take it as the field.
  bool legacyDensity = false;
};

}  // namespace clay::frames
