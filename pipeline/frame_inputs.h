// SPDX-License-Identifier: Apache-2.0
// How a frame is made: the frames `clay bake`, `clay mesh`, `clay tet`, `clay volume`,
// `clay render` and `clay slice` work on — a model (static, with a motion cache or an
// animation script) sampled at a voxel size, or existing .vdb frames (a file, or a
// pattern such as out/dancer.####.vdb) — with their scenes, velocities and metadata.
#pragma once

#include <openvdb/openvdb.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "anim/frame_source.h"
#include "core/scene.h"
#include "core/scene_motion.h"
#include "core/triangle_mesh.h"
#include "io/frame_pattern.h"
#include "pipeline/anim_inputs.h"
#include "pipeline/frame_selection.h"
#include "vdb/frame_sampler.h"
#include "vdb/mesh.h"

namespace clay::pipeline {

struct FrameInputOptions {
  std::string input;  ///< MODEL (.model) or frames (.vdb file or pattern).
  std::string anim;
  std::string motion;
  AnimInputs animInputs;
  std::string frames;
  double voxel = 0.0;
  std::uint64_t maxVoxels = 0;  ///< 0: clay::defaultMaxVoxels().
  /// False when the command only needs a model frame's scene (the exact renderer): --voxel
  /// is then not required, and frames carry no grids.
  bool sampleGrids = true;
  /// How a model's frames are sampled (the voxel size comes from `voxel`); its grids say
  /// which grids a command needs.
  vdb::SamplerOptions sampler;
  /// Frames per second: the unit of velocities (world units per second).
  double fps = 24.0;
  /// Model inputs: animation frame t is file number t + frameOffset in outputs and
  /// metadata (pipeline/frame_numbering.h).
  int frameOffset = 0;
};

/// One frame of the input: its grids and metadata, and its scene when the input is a model
/// (so analytic normals and colours are at hand).
struct InputFrame {
  /// The frame's file number: names outputs and labels progress lines. A lone .vdb file's
  /// own `frame` metadata, else its number in the pattern; for a model, fileNumber() of
  /// the animation frame.
  int fileNumber = 0;
  /// The grids (none for a model when sampleGrids is false) and metadata: from the file for
  /// .vdb frames, else the sampler's with `frame` = fileNumber and `model` = the script's
  /// path.
  frames::Frame grids;
  std::shared_ptr<const Scene> scene;  ///< Null for .vdb inputs.
  std::string source;                  ///< The .vdb path, or the model's.
};

class FrameInputs {
 public:
  /// Checks the options (UsageError for bad combinations: no positive finite --voxel for
  /// a model, --anim with .vdb frames, no frames found) and opens the input. With
  /// `previous` (the inputs of an earlier version of the same scripts, with the same options:
  /// the live authoring loop's reload), an animation script's engine takes over what the
  /// edit cannot change from previous's (anim::AnimationSource's second constructor) if the
  /// modelling script reads the same, byte for byte; `previous` is left as it was.
  explicit FrameInputs(const FrameInputOptions& options, const FrameInputs* previous = nullptr);
  ~FrameInputs();

  FrameRange frames() const { return range_; }
  bool fromModel() const { return static_cast<bool>(source_); }
  /// Warnings of setting up (an animation's), for the caller to print.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// The frame's grids (none for a model when sampleGrids is false). `frame` is one of
  /// frames(): an animation frame for a model, a pattern's number for .vdb. Frames asked in
  /// increasing order are sampled incrementally, their velocities from the neighbouring frames of
  /// the whole input (so a chunk of frames gets the same as the whole sequence). Throws
  /// RefusedError when a model frame would exceed
  /// --max-voxels.
  InputFrame frame(int frame);
  /// The file number of frame() `frame`: fileNumber(frame, frameOffset) for a model, the
  /// pattern's number for .vdb frames.
  int fileNumberOf(int frame) const;
  /// The box the subject of `frame` lies in (world), without sampling or reading voxels: a
  /// model's areas of influence (where its field is positive, so the surface is inside),
  /// else the active-voxel box of the .vdb frame's surface, density or field grid
  /// (frames::readFrameBounds). Empty when the frame has nothing. For framing a sequence;
  /// frame() may be called afterwards from any frame.
  Aabb subjectBounds(int frame);
  /// A tighter box: a model frame's isosurface (core/surface_bounds.h, a lattice of 64
  /// cells a side over the areas of influence); for .vdb frames subjectBounds, which
  /// their active voxels already make tight.
  Aabb surfaceBounds(int frame);
  /// What sampling the last model frame did (zero for .vdb inputs).
  const vdb::SampleStats& lastStats() const { return stats_; }
  /// Takes the sampler of `older` (the inputs of an earlier version of the same scripts,
  /// with the same options), so that the next frame() updates the grids of the last frame
  /// `older` made instead of sampling anew: the live authoring loop's edit. No-op unless
  /// both are models sampled at the same voxel size.
  void adoptSampler(FrameInputs& older);
  /// The animation script's engine (null for a static model, a motion cache or .vdb frames).
  const anim::AnimationSource* animation() const;
  /// For inputs made with a `previous` that had an animation: why frames of it had to be
  /// simulated again ("the model changed", else the animation's takeover().edit.what).
  /// Empty otherwise.
  const std::string& animationEdit() const { return animationEdit_; }

 private:
  FrameInputOptions options_;
  FrameSelection selection_;
  vdb::SampleStats stats_;
  FrameRange range_;
  std::unique_ptr<anim::FrameSource> source_;  // model inputs
  std::unique_ptr<vdb::FrameSampler> sampler_;
  std::unique_ptr<io::FramePattern> pattern_;  // .vdb inputs
  std::vector<std::string> warnings_;
  std::string modelText_;  // the modelling script as read (model inputs)
  std::string animationEdit_;
  std::map<int, std::shared_ptr<const Scene>> scenes_;  // frames t - 1 to t + 1 at most
  std::shared_ptr<const Scene> sceneAt(int frame);
  /// The motion at `frame` (still when the sampler makes no velocities).
  SceneMotion motionAt(int frame, const Scene& scene);
};

/// The frames of `model`: those of the motion cache if `motion` is given, of the animation
/// script `anim` (with its overrides; `frames` then sets its range, from 0 up), else the
/// model alone at every frame of `frames` (frame 1 by default). Setting-up warnings go to
/// `warnings`. An animation takes over from `previous` if given (openAnimation). Throws
/// UsageError for a bad --frames, and what the readers throw.
std::unique_ptr<anim::FrameSource> openFrameSource(const Scene& model, const std::string& motion,
                                                   const std::string& anim,
                                                   const AnimInputs& animInputs,
                                                   const FrameSelection& frames,
                                                   std::vector<std::string>* warnings,
                                                   const anim::AnimationSource* previous = nullptr);

/// `--from` of the commands that mesh frames: a grid, or "auto": the union's surface, else
/// the fog, else the field (the first the frame has).
std::optional<vdb::MeshSource> parseMeshSource(const std::string& text);
/// The grid a frame is meshed from: `from`, or for nullopt (auto) the first of surface,
/// density, field the frame has. Throws IoError naming the frame when it has none of them,
/// or not the one asked for.
vdb::MeshSource meshSourceOf(const InputFrame& frame, std::optional<vdb::MeshSource> from);

/// The frame's isosurface mesh (vdb::meshFromFrame), with normals, colours, components and
/// velocities when `attributes`: normals, colours and components from the ABC field for
/// model inputs, from the grids for .vdb frames; velocities from the `vel` grid.
TriangleMesh frameMesh(const InputFrame& frame, double adaptivity,
                       std::optional<vdb::MeshSource> from, bool attributes);

/// Throws UsageError unless `voxel` (world units) is positive and finite: "give one" when it
/// is 0, the option's default.
void checkVoxelSize(double voxel);

/// True if `path` names .vdb frames rather than a modelling script.
bool isVdbInput(const std::string& path);

}  // namespace clay::pipeline
