// SPDX-License-Identifier: Apache-2.0
// clay._core.read_vdb_header(path): what a .vdb file's grids are (names, value types,
// classes, transforms, active bounds and metadata) from the file's grid descriptors alone,
// without reading voxels, for the USD stage writer (clay/stage.py). Through OpenVDB itself:
// Debian's pyopenvdb cannot open the int32 `component` grid every bake writes. The file's
// structure is checked first (frames/file_check.h), as for every .vdb clay reads: OpenVDB
// believes the sizes a file declares.
#include <nanobind/stl/string.h>
#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include <array>
#include <mutex>

#include "core/error.h"
#include "python/bindings.h"
#include "frames/file_check.h"

using namespace nanobind::literals;

namespace clay::python {
namespace {

nb::object metadataValue(const openvdb::Metadata& m) {
  const std::string type = m.typeName();
  if (type == openvdb::Int32Metadata::staticTypeName()) {
    return nb::int_(static_cast<const openvdb::Int32Metadata&>(m).value());
  }
  if (type == openvdb::Int64Metadata::staticTypeName()) {
    return nb::int_(static_cast<const openvdb::Int64Metadata&>(m).value());
  }
  if (type == openvdb::FloatMetadata::staticTypeName()) {
    return nb::float_(static_cast<const openvdb::FloatMetadata&>(m).value());
  }
  if (type == openvdb::DoubleMetadata::staticTypeName()) {
    return nb::float_(static_cast<const openvdb::DoubleMetadata&>(m).value());
  }
  if (type == openvdb::BoolMetadata::staticTypeName()) {
    return nb::bool_(static_cast<const openvdb::BoolMetadata&>(m).value());
  }
  if (type == openvdb::Vec3IMetadata::staticTypeName()) {
    const auto v = static_cast<const openvdb::Vec3IMetadata&>(m).value();
    return nb::make_tuple(v[0], v[1], v[2]);
  }
  if (type == openvdb::Vec3DMetadata::staticTypeName()) {
    const auto v = static_cast<const openvdb::Vec3DMetadata&>(m).value();
    return nb::make_tuple(v[0], v[1], v[2]);
  }
  return nb::str(m.str().c_str());
}

nb::dict metadataOf(const openvdb::MetaMap& map) {
  nb::dict d;
  for (auto it = map.beginMeta(); it != map.endMeta(); ++it) {
    if (it->second) d[it->first.c_str()] = metadataValue(*it->second);
  }
  return d;
}

nb::tuple matrixOf(const openvdb::math::Transform& t) {
  const openvdb::Mat4d m = t.baseMap()->getAffineMap()->getMat4();
  nb::list rows;
  for (int r = 0; r < 4; ++r) rows.append(nb::make_tuple(m(r, 0), m(r, 1), m(r, 2), m(r, 3)));
  return nb::tuple(rows);
}

nb::dict readHeader(const std::string& path) {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
  openvdb::GridPtrVecPtr grids;
  openvdb::MetaMap::Ptr fileMeta;
  {
    nb::gil_scoped_release nogil;
    // A malformed file is invalid input (clay.InputError, exit 1), as for the command line.
    frames::checkDescriptorsReadable(frames::checkVdbFile(path));
    try {
      openvdb::io::File file(path);
      file.open(false);  // no delayed loading: only descriptors are read
      fileMeta = file.getMetadata();
      grids = file.readAllGridMetadata();
      file.close();
    } catch (const std::exception& e) {
      throw IoError(path + ": cannot read as a VDB file: " + e.what());
    }
  }
  nb::list out;
  for (const openvdb::GridBase::Ptr& g : *grids) {
    nb::dict d;
    d["name"] = g->getName();
    d["type"] = g->valueType();
    d["class"] = openvdb::GridBase::gridClassToString(g->getGridClass());
    d["vector_type"] = openvdb::GridBase::vecTypeToString(g->getVectorType());
    d["linear"] = g->transform().isLinear();
    d["index_to_world"] = matrixOf(g->transform());
    d["metadata"] = metadataOf(*g);
    out.append(d);
  }
  nb::dict header;
  header["path"] = path;
  header["metadata"] = metadataOf(*fileMeta);
  header["grids"] = out;
  return header;
}

}  // namespace

void bindVdb(nb::module_& m) {
  m.def("read_vdb_header", &readHeader, "path"_a,
        nb::sig("def read_vdb_header(path: str) -> dict[str, typing.Any]"),
        "The grids of a .vdb file from its descriptors, no voxels read: {'path', 'metadata' "
        "(the file's), 'grids': [{'name', 'type' (OpenVDB's value type: 'float', 'int32', "
        "'vec3s', ...), 'class' ('fog volume', 'level set', 'unknown', ...), 'vector_type', "
        "'linear', 'index_to_world' (4x4, row vectors: world = [i, j, k, 1] M), 'metadata' "
        "(with OpenVDB's file_bbox_min/max, the active index bounds)}]}. Raises clay.IoError when the file cannot be read, "
        "clay.InputError when it is malformed (the command line's exit statuses 3 and 1).");
}

}  // namespace clay::python
