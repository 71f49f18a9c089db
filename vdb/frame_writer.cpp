#include "vdb/frame_writer.h"

#include <fmt/format.h>
#include <openvdb/io/Archive.h>

#include <nlohmann/json.hpp>
#include <type_traits>

#include "core/error.h"
#include "io/atomic_file.h"

namespace clay::vdb {
namespace {

// Metadata is never a reason to fail: bytes that are not UTF-8 (a Latin-1 file name)
// become U+FFFD.
std::string jsonText(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// The component table goes on the file and on the grid whose values index it.
void describe(openvdb::MetaMap& m, const FrameMetadata& meta, bool withComponents) {
  m.insertMeta(kMetaFrame, openvdb::Int32Metadata(meta.frame));
  m.insertMeta(kMetaIso, openvdb::DoubleMetadata(meta.iso));
  m.insertMeta(kMetaModel, openvdb::StringMetadata(meta.model));
  if (withComponents) {
    m.insertMeta(kMetaComponents, openvdb::StringMetadata(jsonText(meta.components)));
    if (meta.blendable) {
      nlohmann::json pairs = nlohmann::json::array();
      for (const auto& [a, b] : *meta.blendable) pairs.push_back({a, b});
      m.insertMeta(kMetaBlendable, openvdb::StringMetadata(jsonText(pairs)));
    }
  }
}

template <class GridT>
void add(openvdb::GridCPtrVec& out, const typename GridT::Ptr& grid, const char* name,
         openvdb::GridClass cls, const FrameMetadata& meta, const WriteOptions& options) {
  if (!grid) return;
  // A shallow copy shares the voxels but has its own name and metadata.
  auto copy = openvdb::GridBase::grid<GridT>(grid->copyGrid());
  copy->setName(name);
  copy->setGridClass(cls);
  copy->setCreator(std::string("clay ") + CLAY_VERSION);
  copy->setSaveFloatAsHalf(options.half && !std::is_same_v<GridT, openvdb::Int32Grid>);
  describe(*copy, meta, std::is_same_v<GridT, openvdb::Int32Grid>);
  out.push_back(copy);
}

// openvdb::io::File writes only to a path it opens itself; its archive writes to any
// seekable stream, here the atomic file's.
class StreamArchive : public openvdb::io::Archive {
 public:
  void writeTo(std::ostream& os, const openvdb::GridCPtrVec& grids,
               const openvdb::MetaMap& meta) const {
    Archive::write(os, grids, /*seekable=*/true, meta);
  }
};

}  // namespace

std::uintmax_t writeFrame(const std::string& path, const Frame& frame, const WriteOptions& options) {
  openvdb::initialize();
  const FrameMetadata& meta = frame.meta;
  openvdb::GridCPtrVec out;
  add<openvdb::FloatGrid>(out, frame.density, "density", openvdb::GRID_FOG_VOLUME, meta, options);
  add<openvdb::FloatGrid>(out, frame.surface, "surface", openvdb::GRID_LEVEL_SET, meta, options);
  add<openvdb::Int32Grid>(out, frame.component, "component", openvdb::GRID_UNKNOWN, meta, options);
  add<openvdb::Vec3SGrid>(out, frame.colour, "Cd", openvdb::GRID_UNKNOWN, meta, options);

  openvdb::MetaMap fileMeta;
  describe(fileMeta, meta, true);
  fileMeta.insertMeta("creator", openvdb::StringMetadata(std::string("clay ") + CLAY_VERSION));
  io::AtomicFile file(path);
  try {
    StreamArchive archive;
    std::uint32_t compression = openvdb::io::COMPRESS_ACTIVE_MASK;
    if (options.compress) {
      compression |= openvdb::io::Archive::hasBloscCompression() ? openvdb::io::COMPRESS_BLOSC
                                                                 : openvdb::io::COMPRESS_ZIP;
    }
    archive.setCompression(compression);
    archive.writeTo(file.stream(), out, fileMeta);
  } catch (const openvdb::Exception& e) {
    throw IoError(fmt::format("cannot write {}: {}", path, e.what()));
  }
  return file.commit();
}

}  // namespace clay::vdb
