#include "cli/frame_inputs.h"

#include <fmt/format.h>

#include <climits>

#include "cli/cli_support.h"
#include "core/field.h"
#include "core/motion_cache.h"
#include "core/scene_builder.h"
#include "vdb/frame_reader.h"
#include "vdb/mesh.h"
#include "vdb/voxel_budget.h"

namespace clay::cli {

bool isVdbInput(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".vdb") == 0;
}

void addFrameInputOptions(CLI::App* cmd, FrameInputOptions& o) {
  cmd->add_option("INPUT", o.input,
                  "A modelling script (.model), sampled at --voxel as `clay bake` does, or "
                  "existing frames: a .vdb file or a pattern such as out/dancer.####.vdb")
      ->required();
  auto* anim = cmd->add_option("--anim", o.anim, "Animation script to run (model input)");
  cmd->add_option("--motion", o.motion, "Motion cache to read (model input)")->excludes(anim);
  addAnimInputOptions(cmd, o.animInputs);
  cmd->add_option("--frames", o.frames,
                  "Frames, A-B or N (default: all the input has: the animation's or cache's "
                  "frames, the .vdb files that exist, or frame 1 for a model alone)");
  cmd->add_option("--voxel", o.voxel, "Voxel size in world units (model input)");
  cmd->add_option("--max-voxels", o.maxVoxels,
                  "Refuse a model frame needing more voxels than this (default: half the "
                  "memory at 48 bytes a voxel)");
}

FrameInputs::FrameInputs(const FrameInputOptions& options) : options_(options) {
  const bool vdbInput = isVdbInput(options.input);
  const bool animated = !options.anim.empty() || !options.motion.empty();
  if (vdbInput) {
    if (animated) throw UsageError("--anim and --motion go with a model, not with .vdb frames");
    if (options.voxel > 0.0) throw UsageError("--voxel goes with a model: .vdb frames have theirs");
    pattern_ = std::make_unique<vdb::FramePattern>(
        asUsage([&] { return vdb::FramePattern(options.input, true); }));
    if (!pattern_->hasFrameToken()) {
      const FrameRange one{1, 1};
      range_ = options.frames.empty() ? one : asUsage([&] {
        return parseFrames(options.frames, FrameRange{INT_MIN / 2, INT_MAX / 2});
      });
      return;
    }
    const std::vector<int> found = pattern_->existingFrames();
    if (options.frames.empty()) {
      if (found.empty()) throw UsageError(fmt::format("{}: no frame files found", options.input));
      range_ = {found.front(), found.back()};
    } else {
      range_ = asUsage([&] {
        return parseFrames(options.frames, FrameRange{INT_MIN / 2, INT_MAX / 2});
      });
    }
    return;
  }
  if (!(options.voxel > 0.0) && options.sampleGrids) {
    throw UsageError("--voxel: a model input is sampled at a voxel size; give one (world units)");
  }
  const Scene model = loadScene(options.input);
  source_ = openFrameSource(model, options.motion, options.anim, options.animInputs, options.frames,
                            &warnings_);
  range_ = asUsage([&] { return parseFrames(options.frames, source_->frames()); });
  if (!options.sampleGrids) return;
  vdb::SamplerOptions so;
  so.voxelSize = options.voxel;
  sampler_ = std::make_unique<vdb::FrameSampler>(so);
}

FrameInputs::~FrameInputs() = default;

std::unique_ptr<FrameSource> openFrameSource(const Scene& model, const std::string& motion,
                                             const std::string& anim, const AnimInputs& animInputs,
                                             const std::string& frames,
                                             std::vector<std::string>* warnings) {
  if (!motion.empty()) return std::make_unique<MotionCache>(model, motion);
  if (!anim.empty()) {
    std::optional<FrameRange> range;
    if (!frames.empty()) {
      range = asUsage([&] { return parseFrames(frames, FrameRange{0, INT_MAX / 2}); });
    }
    auto animation = openAnimation(model, anim, animInputs, range);
    if (warnings) *warnings = animation->warnings();
    return animation;
  }
  // A model alone is one static frame, or the same scene at every frame asked for.
  const FrameRange range = frames.empty() ? FrameRange{1, 1} : asUsage([&] {
    return parseFrames(frames, FrameRange{INT_MIN / 2, INT_MAX / 2});
  });
  return std::make_unique<StaticFrameSource>(model, range);
}

TriangleMesh frameMesh(const InputFrame& frame, double adaptivity, MeshSource from,
                       bool attributes) {
  const bool useSurface = from == MeshSource::Surface ||
                          (from == MeshSource::Auto && !(frame.density && frame.iso > 0.0));
  TriangleMesh m;
  if (useSurface) {
    if (!frame.surface) {
      throw IoError(
          fmt::format("{}: frame {} has no level set 'surface'", frame.source, frame.frame));
    }
    m = vdb::meshFromLevelSet(*frame.surface, adaptivity);
  } else {
    if (!frame.density) {
      throw IoError(fmt::format("{}: frame {} has no 'density' grid", frame.source, frame.frame));
    }
    m = vdb::meshFromDensity(*frame.density, frame.iso, adaptivity);
  }
  if (!attributes) return m;
  if (frame.scene) {
    vdb::addFieldAttributes(m, SceneField(*frame.scene), *frame.scene);
  } else {
    vdb::AttributeGrids grids;
    grids.density = frame.density.get();
    grids.surface = useSurface ? frame.surface.get() : nullptr;
    grids.colour = frame.colour.get();
    grids.component = frame.component.get();
    vdb::addGridAttributes(m, grids);
  }
  return m;
}

InputFrame FrameInputs::frame(int f) {
  InputFrame out;
  out.frame = f;
  if (pattern_) {
    const std::string path = pattern_->path(f);
    vdb::FrameFile file = vdb::readFrameFile(path);
    out.iso = file.iso;
    out.density = file.density;
    out.surface = file.surface;
    out.component = file.component;
    out.colour = file.colour;
    out.componentNames = std::move(file.components);
    out.blendable = std::move(file.blendable);
    out.source = path;
    return out;
  }
  auto scene = std::make_shared<Scene>(source_->sceneAt(f));
  out.iso = scene->iso;
  out.componentNames = scene->componentNames();
  out.source = options_.input;
  if (!sampler_) {
    out.scene = std::move(scene);
    return out;
  }
  const std::uint64_t limit = options_.maxVoxels ? options_.maxVoxels : vdb::defaultMaxVoxels();
  const vdb::VoxelEstimate estimate = vdb::estimateVoxels(*scene, options_.voxel);
  if (estimate.total() > limit) {
    throw LimitError(fmt::format(
        "frame {} would need up to {} voxels at voxel size {:g}, over --max-voxels {}; a "
        "voxel size of {:g} would fit (or raise --max-voxels)",
        f, estimate.total(), options_.voxel, limit,
        vdb::voxelSizeToFit(*scene, options_.voxel, limit)));
  }
  sampler_->update(*scene);
  const vdb::FrameGrids& g = sampler_->grids();
  out.density = g.density;
  out.component = g.component;
  out.colour = g.colour;
  out.scene = std::move(scene);
  return out;
}

}  // namespace clay::cli
