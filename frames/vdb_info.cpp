// SPDX-License-Identifier: Apache-2.0
#include "frames/vdb_info.h"

#include <fmt/format.h>
#include <openvdb/openvdb.h>

#include <algorithm>

#include "core/error.h"
#include "core/memory_budget.h"
#include "frames/file_check.h"
#include "frames/frame_check.h"

namespace clay::frames {
namespace {

std::vector<std::pair<std::string, std::string>> metadataOf(const openvdb::MetaMap& m) {
  std::vector<std::pair<std::string, std::string>> out;
  for (auto it = m.beginMeta(); it != m.endMeta(); ++it) {
    // The file_* statistics are OpenVDB's own bookkeeping; listed as members instead.
    if (it->first.rfind("file_", 0) == 0) continue;
    // Shown as members of the summary already.
    if (it->first == "class" || it->first == "name" || it->first == "is_saved_as_half_float") {
      continue;
    }
    out.emplace_back(it->first, it->second->str());
  }
  std::sort(out.begin(), out.end());
  return out;
}

GridSummary summaryOf(const GridCheck& c, const openvdb::GridBase& g) {
  GridSummary s;
  s.name = g.getName();
  s.type = c.treeChecked ? c.valueType : g.valueType();
  s.gridClass = openvdb::GridBase::gridClassToString(g.getGridClass());
  const openvdb::Vec3d vs = g.voxelSize();
  for (int a = 0; a < 3; ++a) s.voxelSize[a] = vs[a];
  s.counted = c.treeChecked;
  s.activeVoxels = c.activeVoxels;
  for (int a = 0; a < 3; ++a) {
    s.indexMin[a] = c.activeVoxels ? static_cast<int>(c.activeMin[a]) : 0;
    s.indexMax[a] = c.activeVoxels ? static_cast<int>(c.activeMax[a]) : 0;
  }
  s.background = c.background;
  s.savedAsHalf = c.half;
  s.metadata = metadataOf(g);
  return s;
}

}  // namespace

VdbFileSummary readVdbSummary(const std::string& path) {
  openvdb::initialize();
  // The counts come from the check's walk of the trees; OpenVDB reads only the metadata and
  // transforms (every grid's tree too for a file without grid offsets, so those are held to
  // the memory budget first).
  const FileCheck check = checkVdbFile(path);
  checkDescriptorsReadable(check);
  VdbFileSummary out;
  out.path = path;
  try {
    openvdb::io::File file(path);
    file.open(/*delayLoad=*/false);
    out.version =
        fmt::format("file format {}, library {}", file.fileVersion(), file.libraryVersion().first);
    if (auto meta = file.getMetadata()) out.metadata = metadataOf(*meta);
    for (const GridCheck& c : check.grids) {
      out.grids.push_back(summaryOf(c, *file.readGridMetadata(c.uniqueName)));
    }
    file.close();
  } catch (const openvdb::Exception& e) {
    throw DataError(fmt::format("cannot read {} as a VDB file: {}", path, e.what()));
  }
  // In name order, as OpenVDB's File lists them.
  std::stable_sort(out.grids.begin(), out.grids.end(),
                   [](const GridSummary& a, const GridSummary& b) { return a.name < b.name; });
  return out;
}

}  // namespace clay::frames
