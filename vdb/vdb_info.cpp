#include "vdb/vdb_info.h"

#include <fmt/format.h>
#include <openvdb/openvdb.h>

#include <algorithm>

#include "core/error.h"

namespace clay::vdb {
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

}  // namespace

VdbFileSummary readVdbSummary(const std::string& path) {
  openvdb::initialize();
  VdbFileSummary out;
  out.path = path;
  try {
    openvdb::io::File file(path);
    file.open(/*delayLoad=*/false);
    out.version =
        fmt::format("file format {}, library {}", file.fileVersion(), file.libraryVersion().first);
    if (auto meta = file.getMetadata()) out.metadata = metadataOf(*meta);
    auto grids = file.getGrids();
    file.close();
    for (const auto& g : *grids) {
      GridSummary s;
      s.name = g->getName();
      s.type = g->valueType();
      s.gridClass = openvdb::GridBase::gridClassToString(g->getGridClass());
      const openvdb::Vec3d vs = g->voxelSize();
      for (int a = 0; a < 3; ++a) s.voxelSize[a] = vs[a];
      s.activeVoxels = g->activeVoxelCount();
      const openvdb::CoordBBox box = g->evalActiveVoxelBoundingBox();
      for (int a = 0; a < 3; ++a) {
        s.indexMin[a] = s.activeVoxels ? box.min()[a] : 0;
        s.indexMax[a] = s.activeVoxels ? box.max()[a] : 0;
      }
      if (auto f = openvdb::GridBase::grid<openvdb::FloatGrid>(g)) {
        s.background = fmt::format("{}", f->background());
      } else if (auto i = openvdb::GridBase::grid<openvdb::Int32Grid>(g)) {
        s.background = fmt::format("{}", i->background());
      } else if (auto v = openvdb::GridBase::grid<openvdb::Vec3SGrid>(g)) {
        const auto b = v->background();
        s.background = fmt::format("({}, {}, {})", b[0], b[1], b[2]);
      }
      s.savedAsHalf = g->saveFloatAsHalf();
      s.metadata = metadataOf(*g);
      out.grids.push_back(std::move(s));
    }
  } catch (const openvdb::Exception& e) {
    throw IoError(fmt::format("cannot read {} as a VDB file: {}", path, e.what()));
  }
  return out;
}

}  // namespace clay::vdb
