// SPDX-License-Identifier: Apache-2.0
#include "frames/frame_reader.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace clay::frames {
namespace {

template <class GridT>
typename GridT::Ptr gridOf(openvdb::io::File& file, const std::string& name,
                           const std::string& path) {
  if (!file.hasGrid(name)) return nullptr;
  openvdb::GridBase::Ptr base = file.readGrid(name);
  auto grid = openvdb::gridPtrCast<GridT>(base);
  if (!grid) {
    throw DataError(fmt::format("{}: grid '{}' is a {} grid, expected {}", path, name,
                              base->valueType(),
                              openvdb::typeNameAsString<typename GridT::ValueType>()));
  }
  return grid;
}

}  // namespace

Frame readFrame(const std::string& path, const FrameLimits& limits) {
  openvdb::initialize();
  // OpenVDB believes what a file declares: only a file that checks out is handed to it.
  checkFrameFile(checkVdbFile(path), limits);
  Frame out;
  FrameMetadata& meta = out.meta;
  meta.fileNumber = 0;
  try {
    openvdb::io::File file(path);
    file.open(/*delayLoad=*/false);
    out.field = gridOf<openvdb::FloatGrid>(file, gridName(GridKind::Field), path);
    out.density = gridOf<openvdb::FloatGrid>(file, gridName(GridKind::Density), path);
    out.surface = gridOf<openvdb::FloatGrid>(file, gridName(GridKind::Surface), path);
    out.velocity = gridOf<openvdb::Vec3SGrid>(file, gridName(GridKind::Velocity), path);
    out.component = gridOf<openvdb::Int32Grid>(file, gridName(GridKind::Component), path);
    out.colour = gridOf<openvdb::Vec3SGrid>(file, gridName(GridKind::Colour), path);
    const openvdb::MetaMap::Ptr fileMeta = file.getMetadata();
    if (auto iso = fileMeta->getMetadata<openvdb::DoubleMetadata>(kMetaIso)) meta.iso = iso->value();
    if (auto frame = fileMeta->getMetadata<openvdb::Int32Metadata>(kMetaFrame)) {
      meta.fileNumber = frame->value();
    }
    if (auto f = fileMeta->getMetadata<openvdb::Int32Metadata>(kMetaAnimationFrame)) {
      meta.animationFrame = f->value();
    }
    if (auto fps = fileMeta->getMetadata<openvdb::DoubleMetadata>(kMetaFps)) meta.fps = fps->value();
    if (auto model = fileMeta->getMetadata<openvdb::StringMetadata>(kMetaModel)) {
      meta.model = model->value();
    }
    if (auto pairs = fileMeta->getMetadata<openvdb::StringMetadata>(kMetaBlendable)) {
      const auto json = nlohmann::json::parse(pairs->value(), nullptr, false);
      if (json.is_array()) {
        meta.blendable.emplace();
        for (const auto& p : json) {
          if (p.is_array() && p.size() == 2 && p[0].is_number_integer() &&
              p[1].is_number_integer()) {
            meta.blendable->emplace_back(std::min(p[0].get<int>(), p[1].get<int>()),
                                        std::max(p[0].get<int>(), p[1].get<int>()));
          }
        }
      }
    }
    if (auto names = fileMeta->getMetadata<openvdb::StringMetadata>(kMetaComponents)) {
      const auto json = nlohmann::json::parse(names->value(), nullptr, false);
      if (json.is_array()) {
        for (const auto& n : json) {
          if (n.is_string()) meta.components.push_back(n.get<std::string>());
        }
      }
    }
    file.close();
  } catch (const openvdb::Exception& e) {
    // The structure checked out, so what OpenVDB finds wrong is in the data (a corrupt block).
    throw DataError(fmt::format("{}: cannot read as an OpenVDB file ({})", path, e.what()));
  }
  // Frames from before Clay wrote a fog: their `density` is the raw field, with the field's
  // isovalue and without `fps`.
  if (!out.field && out.density && !out.density->getMetadata<openvdb::DoubleMetadata>(kMetaFps)) {
    if (auto iso = out.density->getMetadata<openvdb::DoubleMetadata>(kMetaIso)) {
      if (meta.iso <= 0.0) meta.iso = iso->value();
      out.field = std::move(out.density);
      out.density = nullptr;
      out.legacyDensity = true;
    }
  }
  if (out.field && meta.iso <= 0.0) {
    if (auto iso = out.field->getMetadata<openvdb::DoubleMetadata>(kMetaIso)) meta.iso = iso->value();
  }
  if (!(out.field && meta.iso > 0.0) && !out.density && !out.surface) {
    throw DataError(fmt::format(
        "{}: no float grid 'field' with an 'isovalue', fog 'density' or level set 'surface' "
        "(write frames with clay bake)",
        path));
  }
  checkFrameValues(out, path);
  return out;
}

Aabb readFrameBounds(const std::string& path) {
  // As readFrame: OpenVDB reads only what checks out, or a bit-flipped size in a 1 KB file
  // makes it allocate gigabytes.
  const FileCheck check = checkVdbFile(path);
  checkFrameFile(check, {});
  checkDescriptorsReadable(check);  // the other grids' descriptors are read too
  openvdb::initialize();
  openvdb::GridPtrVecPtr grids;
  try {
    openvdb::io::File file(path);
    file.open(false);  // descriptors only
    grids = file.readAllGridMetadata();
    file.close();
  } catch (const openvdb::Exception& e) {
    throw IoError(fmt::format("{}: cannot read as an OpenVDB file ({})", path, e.what()));
  }
  Aabb box;
  for (const GridKind kind : {GridKind::Surface, GridKind::Density, GridKind::Field}) {
    const char* name = gridName(kind);
    for (const openvdb::GridBase::Ptr& g : *grids) {
      if (g->getName() != name) continue;
      const auto lo = g->getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MIN);
      const auto hi = g->getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MAX);
      if (!lo || !hi) continue;
      const openvdb::CoordBBox b(openvdb::Coord(lo->value()), openvdb::Coord(hi->value()));
      if (b.empty()) continue;
      for (int k = 0; k < 8; ++k) {
        const openvdb::Vec3d ijk((k & 1) ? b.max().x() : b.min().x(),
                                 (k & 2) ? b.max().y() : b.min().y(),
                                 (k & 4) ? b.max().z() : b.min().z());
        const openvdb::Vec3d w = g->indexToWorld(ijk);
        box.extend(Vec3(w.x(), w.y(), w.z()));
      }
      return box;
    }
  }
  return box;
}

}  // namespace clay::frames
