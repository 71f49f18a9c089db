// SPDX-License-Identifier: Apache-2.0
#include "pipeline/live_session.h"

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "core/field.h"
#include "core/stopwatch.h"
#include "vdb/mesh.h"

namespace clay::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

LiveSession::LiveSession(FrameInputOptions options) : options_(std::move(options)) {
  scriptPaths(options_);  // a model, not .vdb frames
  options_.sampler.grids = {false, true, false, false, false, false};
  inputs_ = std::make_unique<FrameInputs>(options_);
}

LiveSession::~LiveSession() = default;

std::vector<std::string> scriptPaths(const FrameInputOptions& input) {
  if (isVdbInput(input.input)) {
    throw UsageError("--watch goes with a model: it re-reads the scripts when they are saved");
  }
  std::vector<std::string> out{input.input};
  if (!input.anim.empty()) out.push_back(input.anim);
  if (!input.motion.empty()) out.push_back(input.motion);
  return out;
}

LiveFrame LiveSession::frame(int f) {
  const FrameRange range = inputs_->frames();
  LiveFrame out;
  out.frame = std::clamp(f, range.first, range.last);
  const auto t0 = Clock::now();
  InputFrame in = inputs_->frame(out.frame);
  out.sampleSeconds = secondsSince(t0);
  const auto t1 = Clock::now();
  out.stats = inputs_->lastStats();
  out.scene = in.scene;
  out.meta = in.grids.meta;
  const SceneField field(*in.scene);
  const auto finish = [&](TriangleMesh& m) { vdb::addFieldAttributes(m, field, *in.scene); };
  const openvdb::FloatGrid& surface = *in.grids.surface;
  if (out.stats.full || pieces_.pieces().empty()) {
    out.meshedPieces = pieces_.rebuild(surface, finish);
  } else {
    out.meshedPieces = pieces_.update(surface, out.stats.updatedLeaves, finish);
  }
  out.pieces = pieces_.pieces();
  out.meshSeconds = secondsSince(t1);
  return out;
}

LiveFrame LiveSession::reload(int f) {
  const auto t0 = Clock::now();
  // Takes over the animation's states before the edit; throws: *this unchanged.
  auto fresh = std::make_unique<FrameInputs>(options_, inputs_.get());
  const double read = secondsSince(t0);
  fresh->adoptSampler(*inputs_);
  std::swap(inputs_, fresh);
  try {
    LiveFrame out = frame(f);
    out.readSeconds = read;
    if (const anim::AnimationSource* a = inputs_->animation()) {
      out.animation = LiveFrame::AnimationUpdate{a->takeover().framesKept, a->framesSimulated(),
                                                 inputs_->animationEdit()};
    }
    return out;
  } catch (...) {
    // A frame refused before sampling (the voxel budget, a simulation's error): the old
    // scripts' inputs take their sampler back, which still holds the last frame made.
    std::swap(inputs_, fresh);
    inputs_->adoptSampler(*fresh);
    throw;
  }
}

}  // namespace clay::pipeline
