// SPDX-License-Identifier: Apache-2.0
#include "frames/file_check.h"

#include <fmt/format.h>
#include <openvdb/io/Compression.h>
#include <openvdb/io/DelayedLoadMetadata.h>
#include <openvdb/openvdb.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

#include "core/error.h"
#include "core/saturating.h"
#include "core/memory_budget.h"
#include "frames/byte_reader.h"
#include "frames/tree_check.h"

namespace clay::frames {
namespace {

constexpr std::uint64_t kMaxNameBytes = 1u << 16;  // grid, type, map and metadata names
constexpr std::uint32_t kOldestFormat = openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION;
constexpr std::uint32_t kNewestFormat = openvdb::OPENVDB_FILE_VERSION;

// Metadata OpenVDB reads as exactly sizeof(T) bytes, whatever size the file declares.
const std::map<std::string, std::uint32_t>& fixedMetadata() {
  static const std::map<std::string, std::uint32_t> sizes = {
      {"bool", 1},   {"float", 4},  {"double", 8}, {"int32", 4},  {"int64", 8},
      {"vec2i", 8},  {"vec2s", 8},  {"vec2d", 16}, {"vec3i", 12}, {"vec3s", 12},
      {"vec3d", 24}, {"vec4i", 16}, {"vec4s", 16}, {"vec4d", 32}, {"mat4s", 64},
      {"mat4d", 128}, {"ptidx32", 4}, {"ptidx64", 8}};
  return sizes;
}

// What a grid's metadata says that the check needs later.
struct GridMeta {
  bool delayedLoad = false;
  std::uint32_t delayedLoadCount = 0;
};

void checkBloscHeader(ByteReader& in, std::uint32_t bytes, std::uint64_t expected) {
  if (bytes < 16) in.fail("delayed-load metadata with a blosc block shorter than its header");
  unsigned char header[16];
  in.read(header, sizeof header, "a blosc header");
  std::uint32_t nbytes = 0, cbytes = 0;
  std::memcpy(&nbytes, header + 4, 4);
  std::memcpy(&cbytes, header + 12, 4);
  // Blocks of fewer than 128 bytes are padded to 128 before compression (points::bloscCompress).
  constexpr std::uint64_t kPadBytes = 128;
  const bool padded = expected < kPadBytes && nbytes == kPadBytes;
  if (!(nbytes == expected || padded) || cbytes != bytes) {
    in.fail("delayed-load metadata whose blosc block does not hold its entries");
  }
  in.skip(bytes - 16, "a blosc block");
}

// io::DelayedLoadMetadata::readValue: a leaf count, the leaves' mask flags and their
// compressed sizes, each raw or as one blosc block.
void checkDelayedLoad(ByteReader& in, std::uint32_t size, GridMeta& meta) {
  if (size == 0) return;
  const std::uint64_t end = in.position() + size;
  const std::uint64_t outer = in.limit();
  in.setLimit(end);
  const auto count = in.get<std::uint32_t>("delayed-load metadata");
  auto bytes = in.get<std::uint32_t>("delayed-load metadata");
  if (bytes > 0) {
    checkBloscHeader(in, bytes, count);
  } else {
    in.skip(count, "delayed-load masks");
  }
  bytes = in.get<std::uint32_t>("delayed-load metadata");
  if (bytes != std::numeric_limits<std::uint32_t>::max()) {
    if (bytes > 0) {
      checkBloscHeader(in, bytes, std::uint64_t(count) * 8);
    } else {
      in.skip(std::uint64_t(count) * 8, "delayed-load sizes");
    }
  }
  in.seek(end, "the end of delayed-load metadata");
  in.setLimit(outer);
  meta.delayedLoad = true;
  meta.delayedLoadCount = count;
}

// MetaMap::readMeta, every entry's size checked against its type.
GridMeta checkMetadata(ByteReader& in, const char* whose) {
  GridMeta meta;
  const auto count = in.get<std::uint32_t>("a metadata count");
  if (count > in.remaining() / 12) in.truncated("metadata entries", std::uint64_t(count) * 12);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::string name = in.string("a metadata name", kMaxNameBytes);
    const std::string type = in.string("a metadata type", kMaxNameBytes);
    const auto size = in.get<std::uint32_t>("a metadata size");
    if (size > in.remaining()) in.truncated("a metadata value", size);
    const auto fixed = fixedMetadata().find(type);
    if (fixed != fixedMetadata().end()) {
      if (size != fixed->second) {
        in.fail(fmt::format("{} metadata '{}' of type {} declares {} bytes, not {}", whose, name,
                            type, size, fixed->second));
      }
      if (type == "bool") {
        if (in.get<std::uint8_t>("a bool") > 1) in.fail("a bool metadata value that is not 0 or 1");
      } else {
        in.skip(size, "a metadata value");
      }
    } else if (type == openvdb::io::DelayedLoadMetadata::staticTypeName()) {
      checkDelayedLoad(in, size, meta);
    } else if (type == "string" || !openvdb::Metadata::isRegisteredType(type)) {
      in.skip(size, "a metadata value");  // read as so many bytes
    } else {
      in.fail(fmt::format("{} metadata '{}' has type {}, which clay does not check", whose, name,
                          type));
    }
  }
  return meta;
}

void checkHeader(ByteReader& in, FileCheck& out) {
  if (in.size() < 8 || in.get<std::int64_t>("the magic number") != openvdb::OPENVDB_MAGIC) {
    in.fail("not a VDB file (no VDB magic number at its start)");
  }
  out.fileVersion = in.get<std::uint32_t>("the file format version");
  if (out.fileVersion < kOldestFormat || out.fileVersion > kNewestFormat) {
    in.fail(fmt::format("VDB file format {} is not one clay reads ({} to {}: OpenVDB 3 and later)",
                        out.fileVersion, kOldestFormat, kNewestFormat));
  }
  out.libraryMajor = in.get<std::uint32_t>("the library version");
  out.libraryMinor = in.get<std::uint32_t>("the library version");
}

std::string checkUuid(ByteReader& in) {
  char uuid[36];
  in.read(uuid, sizeof uuid, "the file's UUID");
  for (int i = 0; i < 36; ++i) {
    const bool hyphen = i == 8 || i == 13 || i == 18 || i == 23;
    if (hyphen ? uuid[i] != '-' : !std::isxdigit(static_cast<unsigned char>(uuid[i]))) {
      in.fail("the file's UUID is malformed");
    }
  }
  return std::string(uuid, sizeof uuid);
}

std::array<double, 3> finiteVec3(ByteReader& in, const char* what) {
  std::array<double, 3> v;
  in.read(v.data(), sizeof v, what);
  for (const double x : v) {
    if (!std::isfinite(x)) in.fail(fmt::format("{} holds a value that is not finite", what));
  }
  return v;
}

// A translation clay reads: one rule for world coordinates, so that every voxel's world
// position (at most kMaxIndex voxels of kMaxVoxelSize away) is finite in float, as meshes,
// pictures and stages store it.
void checkTranslation(ByteReader& in, const std::array<double, 3>& t) {
  for (const double x : t) {
    if (!(std::abs(x) <= kMaxTranslation)) {
      in.fail(fmt::format("a transform translates by {:g}, beyond the {:g} world units clay reads",
                          x, kMaxTranslation));
    }
  }
}

bool close(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
}

void checkVoxelSize(ByteReader& in, const GridCheck& grid, const std::array<double, 3>& voxel) {
  for (const double h : voxel) {
    if (!(h >= kMinVoxelSize && h <= kMaxVoxelSize)) {
      in.fail(fmt::format("grid '{}' has a voxel size of {:g}, outside the {:g} to {:g} world "
                          "units clay reads",
                          grid.name, h, kMinVoxelSize, kMaxVoxelSize));
    }
  }
}

// The five vectors of math::ScaleMap, which OpenVDB uses as stored: they must agree.
std::array<double, 3> checkScale(ByteReader& in, const GridCheck& grid) {
  const auto scale = finiteVec3(in, "a scale transform");
  const auto voxel = finiteVec3(in, "a scale transform");
  const auto inverse = finiteVec3(in, "a scale transform");
  const auto inverseSquare = finiteVec3(in, "a scale transform");
  const auto inverseTwice = finiteVec3(in, "a scale transform");
  checkVoxelSize(in, grid, voxel);
  for (int a = 0; a < 3; ++a) {
    const double s = scale[a];
    if (!(s != 0.0 && close(voxel[a], std::abs(s)) && close(inverse[a] * s, 1.0) &&
          close(inverseSquare[a] * s * s, 1.0) && close(inverseTwice[a] * 2.0 * s, 1.0))) {
      in.fail("a scale transform whose stored inverse and voxel size do not match its scale");
    }
  }
  return voxel;
}

// math::AffineMap (and UnitaryMap): a 4x4 matrix applied to row vectors.
std::array<double, 3> checkAffine(ByteReader& in) {
  double m[4][4];
  in.read(m, sizeof m, "an affine transform");
  for (const auto& row : m) {
    for (const double x : row) {
      if (!std::isfinite(x)) in.fail("an affine transform holds a value that is not finite");
    }
  }
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0) {
    in.fail("an affine transform that is not affine (its last column is not (0, 0, 0, 1))");
  }
  checkTranslation(in, {m[3][0], m[3][1], m[3][2]});
  std::array<double, 3> voxel;
  for (int r = 0; r < 3; ++r) voxel[r] = std::hypot(m[r][0], m[r][1], m[r][2]);
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (!(std::abs(det) > 1e-12 * voxel[0] * voxel[1] * voxel[2])) {
    in.fail("an affine transform that cannot be inverted");
  }
  return voxel;
}

// math::Transform::read: a map type and the map. Frustums are checked as OpenVDB reads them
// (a box, taper, depth and a linear map) but are not linear.
void checkTransform(ByteReader& in, GridCheck& grid, int depth) {
  const std::string type = in.string("a transform's type", 256);
  std::array<double, 3> voxel{1, 1, 1};
  if (type == "AffineMap" || type == "UnitaryMap") {
    voxel = checkAffine(in);
  } else if (type == "ScaleMap" || type == "UniformScaleMap") {
    voxel = checkScale(in, grid);
  } else if (type == "TranslationMap") {
    checkTranslation(in, finiteVec3(in, "a translation"));
  } else if (type == "ScaleTranslateMap" || type == "UniformScaleTranslateMap") {
    checkTranslation(in, finiteVec3(in, "a translation"));
    voxel = checkScale(in, grid);
  } else if (type == "NonlinearFrustumMap" && depth == 0) {
    finiteVec3(in, "a frustum's box");
    finiteVec3(in, "a frustum's box");
    const auto taper = in.get<double>("a frustum's taper");
    const auto frustumDepth = in.get<double>("a frustum's depth");
    if (!(std::isfinite(taper) && taper > 0.0 && std::isfinite(frustumDepth) && frustumDepth > 0.0)) {
      in.fail("a frustum transform whose taper or depth is not a positive number");
    }
    checkTransform(in, grid, depth + 1);
    grid.linear = false;
    grid.voxelSize = {0, 0, 0};
    return;
  } else {
    in.fail(fmt::format("grid '{}' has a transform of type '{}', which clay does not read",
                        grid.name, type));
  }
  checkVoxelSize(in, grid, voxel);
  grid.voxelSize = voxel;
}

struct GridDescriptor {
  std::string uniqueName, type, parent;
  bool half = false;
  std::int64_t gridPos = 0, blockPos = 0, endPos = 0;
};

GridDescriptor readDescriptor(ByteReader& in) {
  GridDescriptor d;
  d.uniqueName = in.string("a grid name", kMaxNameBytes);
  d.type = in.string("a grid type", kMaxNameBytes);
  const std::string halfSuffix = "_HalfFloat";
  if (d.type.size() > halfSuffix.size() &&
      d.type.compare(d.type.size() - halfSuffix.size(), halfSuffix.size(), halfSuffix) == 0) {
    d.half = true;
    d.type.resize(d.type.size() - halfSuffix.size());
  }
  d.parent = in.string("an instance parent's name", kMaxNameBytes);
  if (!openvdb::GridBase::isRegistered(d.type)) {
    in.fail(fmt::format("grid type '{}' is not one OpenVDB knows", d.type));
  }
  d.gridPos = in.get<std::int64_t>("a grid's offset");
  d.blockPos = in.get<std::int64_t>("a grid's offset");
  d.endPos = in.get<std::int64_t>("a grid's offset");
  return d;
}

// A grid from its compression flags to its end, with the reader at its start.
void checkGrid(ByteReader& in, const GridDescriptor& d, bool offsets, GridCheck& grid) {
  const auto compression = in.get<std::uint32_t>("a grid's compression flags");
  constexpr std::uint32_t kKnown =
      openvdb::io::COMPRESS_ZIP | openvdb::io::COMPRESS_ACTIVE_MASK | openvdb::io::COMPRESS_BLOSC;
  if (compression & ~kKnown) in.fail(fmt::format("unknown compression flags {:#x}", compression));
  const GridMeta meta = checkMetadata(in, "grid");
  checkTransform(in, grid, 0);
  if (!d.parent.empty()) return;
  if (const TreeCodec* codec = treeCodec(d.type)) {
    checkTree(in, *codec, compression, d.half, offsets ? std::uint64_t(d.blockPos) : 0,
              offsets ? std::uint64_t(d.endPos) : 0, grid);
    if (meta.delayedLoad && meta.delayedLoadCount != grid.leaves) {
      in.fail(fmt::format("delayed-load metadata for {} leaves in a grid of {}",
                          meta.delayedLoadCount, grid.leaves));
    }
  } else if (!offsets) {
    in.fail(fmt::format("grid '{}' of type {} in a file without grid offsets: clay cannot check it",
                        grid.name, d.type));
  }
}

std::string stripSuffix(const std::string& unique) {
  const auto at = unique.find('\x1e');  // GridDescriptor's separator before "[N]"
  return at == std::string::npos ? unique : unique.substr(0, at);
}

void connectInstances(ByteReader& in, FileCheck& out) {
  for (GridCheck& g : out.grids) {
    if (g.instanceOf.empty()) continue;
    const GridCheck* parent = nullptr;
    for (const GridCheck& p : out.grids) {
      if (p.uniqueName == g.instanceOf) parent = &p;
    }
    if (!parent || !parent->instanceOf.empty() || parent->gridType != g.gridType) {
      in.fail(fmt::format("grid '{}' is an instance of '{}', which is not a grid of its type",
                          g.name, g.instanceOf));
    }
    const GridCheck copy = g;
    g = *parent;
    g.name = copy.name;
    g.uniqueName = copy.uniqueName;
    g.instanceOf = copy.instanceOf;
    g.linear = copy.linear;
    g.voxelSize = copy.voxelSize;
    g.offset = copy.offset;
    g.treeBytes = 0;  // shares the parent's tree
  }
}

}  // namespace

const GridCheck* FileCheck::find(const std::string& name) const {
  for (const GridCheck& g : grids) {
    if (g.name == name || g.uniqueName == name) return &g;
  }
  return nullptr;
}

FileCheck checkVdbFile(const std::string& path) {
  openvdb::initialize();
  ByteReader in(path);
  FileCheck out;
  out.path = path;
  checkHeader(in, out);
  const bool offsets = in.get<std::uint8_t>("the grid-offsets flag") != 0;
  out.gridOffsets = offsets;
  checkUuid(in);
  checkMetadata(in, "file");
  const auto count = in.get<std::int32_t>("the grid count");
  if (count < 0 || std::uint64_t(count) > in.remaining() / 36) {
    in.fail(fmt::format("a grid count of {} that the file's {} bytes cannot hold", count,
                        in.size()));
  }
  for (std::int32_t i = 0; i < count; ++i) {
    const GridDescriptor d = readDescriptor(in);
    GridCheck grid;
    grid.uniqueName = d.uniqueName;
    grid.name = stripSuffix(d.uniqueName);
    grid.gridType = d.type;
    grid.half = d.half;
    grid.instanceOf = d.parent;
    if (offsets) {
      const std::int64_t here = std::int64_t(in.position());
      if (d.endPos > 0 && std::uint64_t(d.endPos) > in.size()) {
        in.fail(fmt::format("truncated: grid '{}' ends at byte {}, but the file at byte {}",
                            grid.name, d.endPos, in.size()));
      }
      // An instance has no blocks of its own (blockPos 0).
      const bool blocks = d.parent.empty() ? d.gridPos <= d.blockPos && d.blockPos <= d.endPos
                                           : d.gridPos <= d.endPos;
      if (!(d.gridPos == here && blocks)) {
        in.fail(fmt::format("grid '{}' declares its data at bytes {} to {} (blocks at {}) in a "
                            "file of {} bytes",
                            grid.name, d.gridPos, d.endPos, d.blockPos, in.size()));
      }
      in.setLimit(std::uint64_t(d.endPos));
    }
    grid.offset = in.position();
    checkGrid(in, d, offsets, grid);
    if (offsets) {
      in.setLimit(in.size());
      in.seek(std::uint64_t(d.endPos), "the grid's end");
    }
    out.grids.push_back(std::move(grid));
  }
  connectInstances(in, out);
  return out;
}

void checkDescriptorsReadable(const FileCheck& file) {
  if (file.gridOffsets) return;
  std::uint64_t bytes = 0;
  for (const GridCheck& g : file.grids) bytes = saturatingAdd(bytes, g.treeBytes);
  if (bytes > defaultMemoryBudget()) {
    throw RefusedError(fmt::format("{}: a file without grid offsets whose grids would take {:.1f} "
                                   "GB of memory to list",
                                   file.path, double(bytes) / 1e9));
  }
}

}  // namespace clay::frames
