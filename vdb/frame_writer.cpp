#include "vdb/frame_writer.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <type_traits>

#include "core/error.h"

namespace clay::vdb {
namespace {

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string componentTable(const std::vector<std::string>& names) {
  std::string out = "[";
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + jsonString(names[i]);
  return out + "]";
}

// The component table goes on the file and on the grid whose values index it.
void describe(openvdb::MetaMap& m, const FrameMetadata& meta, bool withComponents) {
  m.insertMeta(kMetaFrame, openvdb::Int32Metadata(meta.frame));
  m.insertMeta(kMetaIso, openvdb::DoubleMetadata(meta.iso));
  m.insertMeta(kMetaModel, openvdb::StringMetadata(meta.model));
  if (withComponents) {
    m.insertMeta(kMetaComponents, openvdb::StringMetadata(componentTable(meta.components)));
    std::string pairs = "[";
    for (size_t i = 0; i < meta.blendable.size(); ++i) {
      pairs += fmt::format("{}[{}, {}]", i ? ", " : "", meta.blendable[i].first,
                           meta.blendable[i].second);
    }
    m.insertMeta(kMetaBlendable, openvdb::StringMetadata(pairs + "]"));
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

}  // namespace

std::string temporaryPathFor(const std::string& path) {
  const std::filesystem::path target(path);
  return (target.parent_path() / fmt::format(".{}.tmp-{}", target.filename().string(), ::getpid()))
      .string();
}

std::uintmax_t writeFrame(const std::string& path, const OutputGrids& grids,
                          const FrameMetadata& meta, const WriteOptions& options) {
  openvdb::initialize();
  openvdb::GridCPtrVec out;
  add<openvdb::FloatGrid>(out, grids.density, "density", openvdb::GRID_FOG_VOLUME, meta, options);
  add<openvdb::FloatGrid>(out, grids.surface, "surface", openvdb::GRID_LEVEL_SET, meta, options);
  add<openvdb::Int32Grid>(out, grids.component, "component", openvdb::GRID_UNKNOWN, meta, options);
  add<openvdb::Vec3SGrid>(out, grids.colour, "Cd", openvdb::GRID_UNKNOWN, meta, options);

  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temp(temporaryPathFor(path));
  openvdb::MetaMap fileMeta;
  describe(fileMeta, meta, true);
  fileMeta.insertMeta("creator", openvdb::StringMetadata(std::string("clay ") + CLAY_VERSION));
  try {
    openvdb::io::File file(temp.string());
    std::uint32_t compression = openvdb::io::COMPRESS_ACTIVE_MASK;
    if (options.compress) {
      compression |= openvdb::io::Archive::hasBloscCompression() ? openvdb::io::COMPRESS_BLOSC
                                                                 : openvdb::io::COMPRESS_ZIP;
    }
    file.setCompression(compression);
    file.write(out, fileMeta);
    file.close();
  } catch (const openvdb::Exception& e) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw IoError(fmt::format("cannot write {}: {}", path, e.what()));
  }
  std::error_code ec;
  const auto size = fs::file_size(temp, ec);
  fs::rename(temp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw IoError(fmt::format("cannot write {}: {}", path, ec.message()));
  }
  return size;
}

}  // namespace clay::vdb
