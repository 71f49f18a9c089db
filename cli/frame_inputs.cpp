#include "cli/frame_inputs.h"

#include <fmt/format.h>


#include "cli/cli_support.h"
#include "core/field.h"
#include "anim/motion_cache.h"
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
                  "Refuse a model frame needing more voxels than this, or a .vdb grid holding "
                  "more active voxels (default: half the memory at 48 bytes a voxel)")
      ->check(CLI::Range(std::uint64_t{512}, ~std::uint64_t{0}).description("at least 512"));
}

FrameInputs::FrameInputs(const FrameInputOptions& options)
    : options_(options), selection_(options.frames) {
  const bool vdbInput = isVdbInput(options.input);
  const bool animated = !options.anim.empty() || !options.motion.empty();
  if (vdbInput) {
    if (animated) throw UsageError("--anim and --motion go with a model, not with .vdb frames");
    if (options.voxel > 0.0) throw UsageError("--voxel goes with a model: .vdb frames have theirs");
    pattern_ = std::make_unique<io::FramePattern>(
        asUsage([&] { return io::FramePattern(options.input, true); }));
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
  if (!(options.voxel > 0.0) && options.sampleGrids) {
    throw UsageError("--voxel: a model input is sampled at a voxel size; give one (world units)");
  }
  const Scene model = loadScene(options.input);
  source_ = openFrameSource(model, options.motion, options.anim, options.animInputs, selection_,
                            &warnings_);
  range_ = selection_.within(source_->frames());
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
                                                   std::vector<std::string>* warnings) {
  if (!motion.empty()) return openMotionCache(model, motion);
  if (!anim.empty()) {
    std::optional<FrameRange> range;
    if (frames.given()) range = frames.within(anim::kAnimationFrames);
    auto animation = openAnimation(model, anim, animInputs, range);
    if (warnings) *warnings = animation->warnings();
    return animation;
  }
  // A model alone is one static frame, or the same scene at every frame asked for.
  const FrameRange range = frames.given() ? frames.within(anim::kAnyFrames) : FrameRange{1, 1};
  return std::make_unique<anim::StaticFrameSource>(model, range);
}

TriangleMesh frameMesh(const InputFrame& frame, double adaptivity, MeshSource from,
                       bool attributes) {
  const vdb::Frame& g = frame.grids;
  const bool useSurface =
      from == MeshSource::Surface || (from == MeshSource::Auto && !(g.density && g.meta.iso > 0.0));
  TriangleMesh m;
  if (useSurface) {
    if (!g.surface) {
      throw IoError(
          fmt::format("{}: frame {} has no level set 'surface'", frame.source, frame.number));
    }
    m = vdb::meshFromLevelSet(*g.surface, adaptivity);
  } else {
    if (!g.density) {
      throw IoError(fmt::format("{}: frame {} has no 'density' grid", frame.source, frame.number));
    }
    m = vdb::meshFromDensity(*g.density, g.meta.iso, adaptivity);
  }
  if (!attributes) return m;
  if (frame.scene) {
    vdb::addFieldAttributes(m, SceneField(*frame.scene), *frame.scene);
  } else {
    vdb::addGridAttributes(m, g, useSurface);
  }
  return m;
}

InputFrame FrameInputs::frame(int f) {
  InputFrame out;
  out.number = f;
  if (pattern_) {
    out.source = pattern_->path(f);
    out.grids = vdb::readFrame(out.source, {options_.maxVoxels, 0});
    return out;
  }
  auto scene = std::make_shared<Scene>(source_->sceneAt(f));
  out.source = options_.input;
  out.grids.meta.frame = f;
  out.grids.meta.iso = scene->iso;
  out.grids.meta.model = options_.input;
  out.grids.meta.components = scene->componentNames();
  out.grids.meta.blendable = scene->blending.pairs();
  if (sampler_) {
    const std::uint64_t limit = options_.maxVoxels ? options_.maxVoxels : vdb::defaultMaxVoxels();
    vdb::checkVoxelBudget(*scene, options_.voxel, limit, f);
    stats_ = options_.full ? sampler_->sampleFull(*scene) : sampler_->update(*scene);
    const vdb::FrameMetadata meta = out.grids.meta;
    out.grids = sampler_->frame();
    out.grids.meta = meta;
  }
  out.scene = std::move(scene);
  return out;
}

}  // namespace clay::cli
