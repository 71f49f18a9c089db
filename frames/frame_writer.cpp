// SPDX-License-Identifier: Apache-2.0
#include "frames/frame_writer.h"

#include <fmt/format.h>
#include <openvdb/io/Archive.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <type_traits>

#include "core/error.h"
#include "io/atomic_file.h"

namespace clay::frames {
namespace {

// Metadata is never a reason to fail: bytes that are not UTF-8 (a Latin-1 file name)
// become U+FFFD.
std::string jsonText(const nlohmann::json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// What every grid and the file carry; the component table goes on the file and on the grid
// whose values index it.
void describe(openvdb::MetaMap& m, const FrameMetadata& meta, bool withComponents) {
  m.insertMeta(kMetaFrame, openvdb::Int32Metadata(meta.fileNumber));
  if (meta.animationFrame) {
    m.insertMeta(kMetaAnimationFrame, openvdb::Int32Metadata(*meta.animationFrame));
  }
  m.insertMeta(kMetaFps, openvdb::DoubleMetadata(meta.fps));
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

// `iso`: the grid's own isovalue where it has one (its surface is where it crosses it);
// grids other than the field also say the field's isovalue under their own name.
template <class GridT>
void add(openvdb::GridCPtrVec& out, const typename GridT::Ptr& grid, GridKind kind,
         std::optional<double> iso, const FrameMetadata& meta, const WriteOptions& options) {
  if (!grid) return;
  const GridSpec& spec = gridSpec(kind);
  // A shallow copy shares the voxels but has its own name and metadata.
  auto copy = openvdb::GridBase::grid<GridT>(grid->copyGrid());
  copy->setName(spec.name);
  copy->setGridClass(spec.gridClass);
  copy->setCreator(std::string("clay ") + CLAY_VERSION);
  copy->setSaveFloatAsHalf(options.half && !std::is_same_v<GridT, openvdb::Int32Grid>);
  describe(*copy, meta, std::is_same_v<GridT, openvdb::Int32Grid>);
  // Velocities are displacements per second: renderers blur them, transforms rotate them.
  if constexpr (std::is_same_v<GridT, openvdb::Vec3SGrid>) {
    if (kind == GridKind::Velocity) copy->setVectorType(openvdb::VEC_CONTRAVARIANT_RELATIVE);
  }
  if (iso) copy->insertMeta(kMetaIso, openvdb::DoubleMetadata(*iso));
  if (!iso || *iso != meta.iso) copy->insertMeta(kMetaFieldIso, openvdb::DoubleMetadata(meta.iso));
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
  using openvdb::FloatGrid, openvdb::Int32Grid, openvdb::Vec3SGrid;
  add<FloatGrid>(out, frame.density, GridKind::Density, kFogIso, meta, options);
  add<Vec3SGrid>(out, frame.velocity, GridKind::Velocity, std::nullopt, meta, options);
  add<FloatGrid>(out, frame.surface, GridKind::Surface, 0.0, meta, options);
  add<Vec3SGrid>(out, frame.colour, GridKind::Colour, std::nullopt, meta, options);
  add<Int32Grid>(out, frame.component, GridKind::Component, std::nullopt, meta, options);
  add<FloatGrid>(out, frame.field, GridKind::Field, meta.iso, meta, options);

  openvdb::MetaMap fileMeta;
  describe(fileMeta, meta, true);
  fileMeta.insertMeta(kMetaIso, openvdb::DoubleMetadata(meta.iso));
  fileMeta.insertMeta(kMetaCreator, openvdb::StringMetadata(std::string("clay ") + CLAY_VERSION));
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

}  // namespace clay::frames
