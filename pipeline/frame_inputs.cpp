// SPDX-License-Identifier: Apache-2.0
#include "pipeline/frame_inputs.h"

#include <fmt/format.h>

#include <cmath>

#include "anim/motion_cache.h"
#include "core/error.h"
#include "core/field.h"
#include "core/memory_budget.h"
#include "core/model_parser.h"
#include "core/scene_builder.h"
#include "core/surface_bounds.h"
#include "frames/frame_reader.h"
#include "pipeline/anim_inputs.h"
#include "pipeline/frame_numbering.h"
#include "vdb/mesh.h"
#include "vdb/voxel_budget.h"

namespace clay::pipeline {

bool isVdbInput(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".vdb") == 0;
}

void checkVoxelSize(double voxel) {
  if (voxel == 0.0) {
    throw UsageError("--voxel: a model input is sampled at a voxel size; give one (world units)");
  }
  if (!(voxel > 0.0) || !std::isfinite(voxel)) {
    throw UsageError(
        fmt::format("--voxel {}: expected a positive voxel size in world units", voxel));
  }
}

FrameInputs::FrameInputs(const FrameInputOptions& options, const FrameInputs* previous)
    : options_(options), selection_(options.frames) {
  const bool vdbInput = isVdbInput(options.input);
  const bool animated = !options.anim.empty() || !options.motion.empty();
  if (vdbInput) {
    if (animated) throw UsageError("--anim and --motion go with a model, not with .vdb frames");
    if (options.voxel > 0.0) throw UsageError("--voxel goes with a model: .vdb frames have theirs");
    pattern_ = std::make_unique<io::FramePattern>(
        asUsage([&] { return io::FramePattern(options.input, true); }));
    if (options.frameOffset != 0) {
      throw UsageError("--frame-offset goes with a model: .vdb frames keep their numbers");
    }
    if (!pattern_->hasFrameToken()) {
      range_ = selection_.given() ? selection_.within(anim::kAnyFrames) : FrameRange{1, 1};
      return;
    }
    const std::vector<int> found = pattern_->existingFrames();
    if (!selection_.given() && found.empty()) {
      throw UsageError(fmt::format("{}: no frame files found", options.input));
    }
    range_ = selection_.given() ? selection_.within(anim::kAnyFrames)
                                : FrameRange{found.front(), found.back()};
    return;
  }
  if (options.sampleGrids) checkVoxelSize(options.voxel);
  const SourceText modelText = SourceText::fromFile(options.input);
  const Scene model = buildScene(parseModel(modelText), &modelText);
  modelText_ = modelText.text();
  const anim::AnimationSource* before = previous ? previous->animation() : nullptr;
  if (before && previous->modelText_ != modelText_) {
    before = nullptr;
    animationEdit_ = "the model changed";
  }
  source_ = openFrameSource(model, options.motion, options.anim, options.animInputs, selection_,
                            &warnings_, before);
  if (before) animationEdit_ = animation()->takeover().edit.what;
  range_ = selection_.within(source_->frames());
  // Every file number must exist before any frame is made (no files before the overflow).
  fileNumber(range_.first, options.frameOffset);
  fileNumber(range_.last, options.frameOffset);
  if (!options.sampleGrids) return;
  vdb::SamplerOptions so = options.sampler;
  so.voxelSize = options.voxel;
  sampler_ = std::make_unique<vdb::FrameSampler>(so);
}

FrameInputs::~FrameInputs() = default;

std::unique_ptr<anim::FrameSource> openFrameSource(const Scene& model, const std::string& motion,
                                                   const std::string& anim,
                                                   const AnimInputs& animInputs,
                                                   const FrameSelection& frames,
                                                   std::vector<std::string>* warnings,
                                                   const anim::AnimationSource* previous) {
  if (!motion.empty()) return openMotionCache(model, motion);
  if (!anim.empty()) {
    // The script's own frames: --frames past them is an error (FrameSelection::within).
    if (frames.given()) frames.within(anim::kAnimationFrames);
    auto animation = openAnimation(model, anim, animInputs, std::nullopt, previous);
    if (warnings) *warnings = animation->warnings();
    return animation;
  }
  // A model alone is one static frame, or the same scene at every frame asked for.
  const FrameRange range = frames.given() ? frames.within(anim::kAnyFrames) : FrameRange{1, 1};
  return std::make_unique<anim::StaticFrameSource>(model, range);
}

std::optional<vdb::MeshSource> parseMeshSource(const std::string& text) {
  if (text == "surface") return vdb::MeshSource::Surface;
  if (text == "density") return vdb::MeshSource::Density;
  if (text == "field") return vdb::MeshSource::Field;
  return std::nullopt;
}

vdb::MeshSource meshSourceOf(const InputFrame& frame, std::optional<vdb::MeshSource> from) {
  const frames::Frame& g = frame.grids;
  const bool field = g.field && g.meta.iso > 0.0;
  if (!from) {
    if (g.surface) return vdb::MeshSource::Surface;
    if (g.density) return vdb::MeshSource::Density;
    if (field) return vdb::MeshSource::Field;
    throw IoError(fmt::format("{}: frame {} has no 'surface', 'density' or 'field' to mesh",
                              frame.source, frame.fileNumber));
  }
  const bool has = *from == vdb::MeshSource::Surface   ? bool(g.surface)
                   : *from == vdb::MeshSource::Density ? bool(g.density)
                                                       : field;
  if (!has) {
    const char* name = *from == vdb::MeshSource::Surface   ? "level set 'surface'"
                       : *from == vdb::MeshSource::Density ? "fog 'density'"
                                                           : "'field' with an isovalue";
    throw IoError(fmt::format("{}: frame {} has no {}", frame.source, frame.fileNumber, name));
  }
  return *from;
}

TriangleMesh frameMesh(const InputFrame& frame, double adaptivity,
                       std::optional<vdb::MeshSource> from, bool attributes) {
  const vdb::MeshSource source = meshSourceOf(frame, from);
  TriangleMesh m = vdb::meshFromFrame(frame.grids, source, adaptivity);
  if (!attributes) return m;
  if (frame.scene) {
    vdb::addFieldAttributes(m, SceneField(*frame.scene), *frame.scene);
    if (frame.grids.velocity) vdb::addVelocities(m, *frame.grids.velocity);
  } else {
    vdb::addGridAttributes(m, frame.grids, source);
  }
  return m;
}

std::shared_ptr<const Scene> FrameInputs::sceneAt(int f) {
  auto it = scenes_.find(f);
  if (it == scenes_.end())
    it = scenes_.emplace(f, std::make_shared<Scene>(source_->sceneAt(f))).first;
  // Keep the neighbours of the frames asked next (frames go up): nothing before f - 1.
  scenes_.erase(scenes_.begin(), scenes_.lower_bound(f - 1));
  return it->second;
}

SceneMotion FrameInputs::motionAt(int f, const Scene& scene) {
  const bool still = dynamic_cast<const anim::StaticFrameSource*>(source_.get()) != nullptr;
  if (!sampler_ || !options_.sampler.grids.velocity || still) return stillMotion(scene);
  // The whole input's neighbours, whatever range was asked: a chunk's first and last frames
  // then have the velocities they have in the whole sequence.
  const FrameRange all = source_->frames();
  const std::shared_ptr<const Scene> before = all.contains(f - 1) ? sceneAt(f - 1) : nullptr;
  const std::shared_ptr<const Scene> after = all.contains(f + 1) ? sceneAt(f + 1) : nullptr;
  return estimateMotion(before.get(), scene, after.get(), options_.fps);
}

Aabb FrameInputs::subjectBounds(int f) {
  if (pattern_) return frames::readFrameBounds(pattern_->path(f));
  return source_->sceneAt(f).influenceBounds();
}

Aabb FrameInputs::surfaceBounds(int f) {
  if (pattern_) return subjectBounds(f);
  return clay::surfaceBounds(source_->sceneAt(f));
}

void FrameInputs::adoptSampler(FrameInputs& older) {
  if (!sampler_ || !older.sampler_) return;
  if (older.sampler_->options().voxelSize != sampler_->options().voxelSize) return;
  sampler_ = std::move(older.sampler_);
}

const anim::AnimationSource* FrameInputs::animation() const {
  return dynamic_cast<const anim::AnimationSource*>(source_.get());
}

int FrameInputs::fileNumberOf(int f) const {
  return pattern_ ? f : fileNumber(f, options_.frameOffset);
}

InputFrame FrameInputs::frame(int f) {
  InputFrame out;
  out.fileNumber = fileNumberOf(f);
  if (pattern_) {
    out.source = pattern_->path(f);
    out.grids = frames::readFrame(out.source, {options_.maxVoxels, 0});
    // A lone file is numbered by what it says it is.
    if (!pattern_->hasFrameToken()) out.fileNumber = out.grids.meta.fileNumber;
    return out;
  }
  // Animations simulate forwards: the previous frame, if velocities need it, is asked first.
  if (sampler_ && options_.sampler.grids.velocity && source_->frames().contains(f - 1)) {
    sceneAt(f - 1);
  }
  const std::shared_ptr<const Scene> scene = sceneAt(f);
  out.source = options_.input;
  if (sampler_) {
    const std::uint64_t limit = options_.maxVoxels ? options_.maxVoxels : defaultMaxVoxels();
    vdb::checkVoxelBudget(*scene, options_.voxel, limit, f);
    const SceneMotion motion = motionAt(f, *scene);
    stats_ = sampler_->update(*scene, &motion);
    out.grids = sampler_->frame();  // its metadata describes the scene
  } else {
    out.grids.meta = frames::sceneMetadata(*scene);
  }
  // The sequence's part of the metadata: where the frame is in it.
  frames::FrameMetadata& meta = out.grids.meta;
  meta.fileNumber = out.fileNumber;
  meta.animationFrame.reset();
  if (out.fileNumber != f) meta.animationFrame = f;
  meta.fps = options_.fps;
  meta.model = options_.input;
  out.scene = scene;
  return out;
}

}  // namespace clay::pipeline
