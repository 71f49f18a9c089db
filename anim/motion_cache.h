// SPDX-License-Identifier: Apache-2.0
// A motion cache: the world-space primitives of every frame of an animation, written by an
// animation tool as JSON Lines, read back as a FrameSource for baking (docs/motion-cache.md).
//
// Line 1 is a header, {"model": NAME, "iso": VALUE, "connections": [...]} ("iso" and
// "connections" optional); then one line per frame, {"frame": N, "primitives": [{"component":
// "Obj/comp", "index": I, "center": [x,y,z], "radius": R, "strength": s}, ...], "changed":
// [["Obj/comp", I], ...]}. Decisions:
// - A frame line is the complete state of its frame: a component with no primitive listed
//   has none in that frame. So any frame can be baked alone (render farms).
// - A primitive may add "end" (a segment), "potential" and "blobbiness"; when they are absent
//   the kind and blobbiness come from the model's primitive at the same (component, index),
//   else POV. Without "end", a primitive that is a segment in the model is an error.
// - Indices are 0-based order keys, unique per component in a frame; gaps are allowed.
// - A name `<model component>/<suffix>` that the model lacks is a derived flesh component:
//   the parent's colour and object, blendable with the parent, with all the parent blends
//   with in the model, and with the parent's other derived components. They are collected
//   over the whole cache, so every frame's scene has the same components: the model's, then
//   the derived ones in order of first appearance.
// - Frame numbers increase strictly, one line per frame, none missing. Blank lines are
//   skipped; every key is known (a misspelt optional key would otherwise be ignored).
// - Opening reads the whole file once and checks every line, so a cache that opens bakes;
//   it keeps only each frame's byte range, and sceneAt re-reads that one line.
#pragma once

#include <cstdint>
#include <fstream>
#include <functional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "anim/frame_source.h"
#include "core/scene.h"

namespace clay::anim {

/// A header "connections" entry, {"a": ["Obj/comp", 0], "b": [...], "r_min": 1, "r_max": 2}:
/// informative for baking; Clay checks it but does not enforce it.
struct MotionConnection {
  std::string a;   ///< Component name (a model or derived component).
  int aIndex = 0;  ///< Primitive index within `a`, as the frames' "index".
  std::string b;
  int bIndex = 0;
  double rMin = 0.0;  ///< World units; 0 <= rMin <= rMax.
  double rMax = 0.0;
};

/// Called while a cache is checked on opening: bytes read so far and the file's size, every
/// few megabytes (a 200 MB cache takes seconds).
using ScanProgress = std::function<void(std::uint64_t done, std::uint64_t total)>;

/// Reads a motion cache for a model. Not thread-safe: every sceneAt shares one file
/// handle; open one MotionCache per thread.
class MotionCache : public FrameSource {
 public:
  /// Opens `path` for the model scene `model` (as built by loadScene): reads the header,
  /// checks and indexes every frame line. Throws IoError if the file cannot be read, and
  /// ScriptError (`path:line:column: message`) for any malformed line.
  MotionCache(const Scene& model, const std::string& path, ScanProgress progress = nullptr);
  ~MotionCache() override;

  /// [first frame, last frame] of the file; every frame in between exists.
  FrameRange frames() const override;
  /// The scene at `frame`: the model's objects, components and blending plus the derived
  /// components, with the frame's world primitives (localPrimitives == primitives, every
  /// `world` the identity) and the cache's iso. Throws ModelError if frames() does not
  /// contain `frame`, IoError or ScriptError if the file changed since it was opened.
  Scene sceneAt(int frame) override;

  const std::string& path() const { return path_; }
  /// The header's "model" (informative: the cache does not load it).
  const std::string& modelName() const { return modelName_; }
  /// The header's "iso" if given, else the model's.
  double iso() const { return iso_; }
  const std::vector<MotionConnection>& connections() const { return connections_; }
  /// How many components every frame's scene has beyond the model's.
  int derivedComponentCount() const {
    return static_cast<int>(base_.components.size()) - modelComponentCount_;
  }

 private:
  struct ParsedFrame;  // one frame line, checked and resolved (motion_cache.cpp)
  struct FrameLine {
    std::uint64_t offset = 0;  // byte offset of the line in the file
    std::uint64_t length = 0;  // bytes, without the '\n' (with a '\r' before it)
    int line = 0;              // 1-based line number
  };

  void scan(const ScanProgress& progress);
  void parseHeader(const std::string& text, int line);
  ParsedFrame parseFrame(const std::string& text, int line, bool mayDerive);
  ParsedFrame readFrame(int frame);
  /// The component named `name`, registering a derived one when `mayDerive`; -1 if none.
  int resolveComponent(const std::string& name, bool mayDerive);
  std::string unknownComponentMessage(const std::string& name) const;
  void blendDerivedComponents();

  std::string path_;
  Scene base_;  // the model's components and the derived ones, without primitives
  int modelComponentCount_ = 0;
  std::vector<std::vector<Primitive>> modelPrimitives_;  // world, per model component
  BlendingGraph modelBlending_;
  std::vector<int> derivedParent_;  // per derived component, its model component
  std::unordered_map<std::string, int> componentIndex_;
  std::string modelName_;
  double iso_ = 0.5;
  std::vector<MotionConnection> connections_;
  int firstFrame_ = 0;
  std::vector<FrameLine> frameLines_;  // frameLines_[f - firstFrame_]
  std::ifstream file_;
};

}  // namespace clay::anim
