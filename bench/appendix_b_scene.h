// SPDX-License-Identifier: Apache-2.0
// The bench's own Appendix B scene written out for Clay to render (thesis Figs B.3 and B.5):
// the very primitives and moves that the animation experiment times, not a look-alike drawn
// by another generator. Blob mode: all primitives are one component, as in the thesis.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "anim/motion_cache_writer.h"
#include "bench/appendix_b_support.h"
#include "io/atomic_file.h"

namespace {

/// `x` as the shortest "%.*g" text that reads back to the same double, so the model's
/// primitives are the cache's frame 0 bit for bit.
std::string exactNumber(double x) {
  char buf[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

/// The modelling script of `scene` (point primitives of one component, POV, as makeScene
/// makes in blob mode). Precondition: every primitive is a POV point.
std::string blobModelScript(const Scene& scene) {
  std::string out =
      "# Thesis Appendix B's test scene, written by clay_appendix_b_bench --write-scene\n";
  out += "iso " + exactNumber(scene.iso) + "\nobject Blob colour (0.55,0.6,0.8)\n  component c\n";
  for (const Primitive& p : scene.primitives) {
    const Vec3& c = p.center;
    out += "    point (" + exactNumber(c.x()) + "," + exactNumber(c.y()) + "," +
           exactNumber(c.z()) + ") POV " + exactNumber(p.radius()) + " " +
           exactNumber(p.strength()) + "\n";
  }
  return out + "end\n";
}

/// Writes DIR/scene.model and DIR/scene.motion.jsonl (frames 0..frames, world units): the
/// animation experiment's scenes for `count`, `radius`, `moved` in blob mode, each file
/// whole or not at all. Throws IoError when DIR cannot take them.
void writeScene(const std::string& dir, int count, double radius, int moved, int frames) {
  const std::vector<Scene> scenes = animationScenes(count, radius, moved, frames, Mode::Blob);
  clay::io::writeFileAtomically(dir + "/scene.model", blobModelScript(scenes[0]));
  std::string cache = clay::anim::motionCacheHeader("scene.model", kIso, {}) + "\n";
  for (size_t f = 0; f < scenes.size(); ++f) {
    std::vector<std::pair<int, int>> changed;
    if (f > 0) {
      for (size_t i = 0; i < scenes[f].primitives.size(); ++i) {
        if (scenes[f].primitives[i].center != scenes[f - 1].primitives[i].center)
          changed.emplace_back(0, static_cast<int>(i));
      }
    }
    cache += clay::anim::motionCacheFrame(static_cast<int>(f), scenes[f], changed) + "\n";
  }
  clay::io::writeFileAtomically(dir + "/scene.motion.jsonl", cache);
}

}  // namespace
