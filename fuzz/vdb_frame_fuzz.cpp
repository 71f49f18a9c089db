// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: .vdb frames through the checks `clay info` and the frame commands use
// (frames/file_check.h, frames/frame_check.h): the summary, then the frame read under limits
// small enough for the fuzzer's memory (-rss_limit_mb), then, for a frame that passes, its
// mesh and its attributes; and the descriptors-only read that render's default camera and
// the USD stage's header reader (clay._core.read_vdb_header) make: the check, then
// OpenVDB's readAllGridMetadata (frames::readFrameBounds). Any input must be refused with a
// clay::Error or read whole.
#include <cstdint>
#include <optional>

#include "core/error.h"
#include "fuzz/fuzz_support.h"
#include "frames/frame_reader.h"
#include "vdb/mesh.h"
#include "frames/vdb_info.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = clay::fuzz::scratchFile(data, size, ".vdb");
  try {
    (void)clay::frames::readVdbSummary(path);
  } catch (const clay::Error&) {
  }
  try {
    (void)clay::frames::readFrameBounds(path);
  } catch (const clay::Error&) {
  }
  try {
    // 2^20 active voxels and 256 MB of trees: what a fuzzing process can afford.
    const clay::frames::Frame f = clay::frames::readFrame(path, {1u << 20, 256u << 20});
    // Then a mesh with its attributes, from the grid the frame has (as clay mesh chooses).
    using clay::vdb::MeshSource;
    const auto small = [](const auto& g) { return g && g->activeVoxelCount() < (1u << 16); };
    std::optional<MeshSource> from;
    if (small(f.surface)) {
      from = MeshSource::Surface;
    } else if (small(f.density)) {
      from = MeshSource::Density;
    } else if (small(f.field) && f.meta.iso > 0.0) {
      from = MeshSource::Field;
    }
    if (from) {
      clay::TriangleMesh mesh = clay::vdb::meshFromFrame(f, *from, 0.0);
      clay::vdb::addGridAttributes(mesh, f, *from);
    }
  } catch (const clay::Error&) {
  }
  return 0;
}
