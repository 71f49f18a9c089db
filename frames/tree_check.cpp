// SPDX-License-Identifier: Apache-2.0
#include "frames/tree_check.h"

#include <fmt/format.h>
#include <openvdb/io/Compression.h>
#include <openvdb/openvdb.h>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <vector>

#include "core/saturating.h"

namespace clay::frames {
namespace {

namespace vio = openvdb::io;

using Coord64 = std::array<std::int64_t, 3>;

// The three node levels below the root: log2 of their size in voxels along an axis (TOTAL)
// and of their table (LOG2DIM).
struct Level {
  int log2Dim;   // entries along an axis: 32, 16, 8
  int total;     // voxels along an axis: 2^12, 2^7, 2^3
  int childTotal;
  std::uint64_t entries() const { return std::uint64_t{1} << (3 * log2Dim); }
  std::uint64_t maskBytes() const { return entries() / 8; }
};
constexpr Level kUpper{5, 12, 7}, kLower{4, 7, 3}, kLeaf{3, 3, 0};

template <class V>
std::string formatValue(const V& v) {
  if constexpr (openvdb::VecTraits<V>::IsVec) {
    return fmt::format("({}, {}, {})", v[0], v[1], v[2]);
  } else {
    return fmt::format("{}", v);
  }
}

template <class GridT>
TreeCodec makeCodec(unsigned halfBytes) {
  using TreeT = typename GridT::TreeType;
  using RootT = typename TreeT::RootNodeType;
  using UpperT = typename RootT::ChildNodeType;
  using LowerT = typename UpperT::ChildNodeType;
  using LeafT = typename TreeT::LeafNodeType;
  using V = typename TreeT::ValueType;
  static_assert(UpperT::LOG2DIM == 5 && LowerT::LOG2DIM == 4 && LeafT::LOG2DIM == 3);
  // What the allocator adds to each node, and a std::map entry beyond its value.
  constexpr std::uint64_t kAllocation = 16, kMapEntry = 48;
  TreeCodec c;
  c.valueType = openvdb::typeNameAsString<V>();
  c.valueBytes = sizeof(V);
  c.halfBytes = halfBytes;
  c.treeBytes = sizeof(TreeT) + kAllocation;
  c.leafBytes = sizeof(LeafT) + LeafT::SIZE * sizeof(V) + 2 * kAllocation;
  c.lowerBytes = sizeof(LowerT) + kAllocation;
  c.upperBytes = sizeof(UpperT) + kAllocation;
  c.rootEntryBytes = kMapEntry + sizeof(openvdb::Coord) + sizeof(void*) + sizeof(V) + 8;
  c.format = [](const char* bytes) {
    V v;
    std::memcpy(static_cast<void*>(&v), bytes, sizeof(V));
    return formatValue(v);
  };
  return c;
}

int popcount(const std::vector<std::uint64_t>& mask) {
  int n = 0;
  for (const std::uint64_t w : mask) n += __builtin_popcountll(w);
  return n;
}

template <class F>
void forEachOn(const std::vector<std::uint64_t>& mask, F&& f) {
  for (std::size_t w = 0; w < mask.size(); ++w) {
    for (std::uint64_t bits = mask[w]; bits; bits &= bits - 1) {
      f(static_cast<std::uint64_t>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))));
    }
  }
}

class TreeWalk {
 public:
  TreeWalk(ByteReader& in, const TreeCodec& codec, std::uint32_t compression, bool halves,
           GridCheck& out)
      : in_(in), codec_(codec), compression_(compression), half_(halves), out_(out) {}

  void topology();
  void buffers();

 private:
  void upper(const Coord64& origin);
  void lower(const Coord64& origin);
  void leafTopology(const Coord64& origin);
  void values(std::uint64_t entries, std::uint64_t active, std::uint64_t maskBytes);
  void block(std::uint64_t bytes);
  std::vector<std::uint64_t> mask(const Level& level, const char* what);
  void activeTile(const Coord64& origin, int total);
  void extend(const Coord64& lo, const Coord64& hi);
  Coord64 rootKey(const char* what);
  static Coord64 childOrigin(const Coord64& origin, const Level& level, std::uint64_t n);

  ByteReader& in_;
  const TreeCodec& codec_;
  std::uint32_t compression_;
  bool half_;
  GridCheck& out_;
  bool boxEmpty_ = true;
  std::vector<std::uint16_t> leafActive_;  // active voxels of each leaf, in file order
};

Coord64 TreeWalk::childOrigin(const Coord64& origin, const Level& level, std::uint64_t n) {
  const std::uint64_t dim = std::uint64_t{1} << level.log2Dim;
  const std::uint64_t x = n >> (2 * level.log2Dim), y = (n >> level.log2Dim) & (dim - 1),
                      z = n & (dim - 1);
  return {origin[0] + (std::int64_t(x) << level.childTotal),
          origin[1] + (std::int64_t(y) << level.childTotal),
          origin[2] + (std::int64_t(z) << level.childTotal)};
}

void TreeWalk::extend(const Coord64& lo, const Coord64& hi) {
  for (int a = 0; a < 3; ++a) {
    out_.activeMin[a] = boxEmpty_ ? lo[a] : std::min(out_.activeMin[a], lo[a]);
    out_.activeMax[a] = boxEmpty_ ? hi[a] : std::max(out_.activeMax[a], hi[a]);
  }
  boxEmpty_ = false;
}

void TreeWalk::activeTile(const Coord64& origin, int total) {
  const std::int64_t last = (std::int64_t{1} << total) - 1;
  extend(origin, {origin[0] + last, origin[1] + last, origin[2] + last});
  out_.activeVoxels = saturatingAdd(out_.activeVoxels, std::uint64_t{1} << (3 * total));
}

std::vector<std::uint64_t> TreeWalk::mask(const Level& level, const char* what) {
  std::vector<std::uint64_t> words(level.maskBytes() / 8);
  in_.read(words.data(), level.maskBytes(), what);
  return words;
}

Coord64 TreeWalk::rootKey(const char* what) {
  std::int32_t c[3];
  in_.read(c, sizeof c, what);
  const std::int64_t dim = std::int64_t{1} << kUpper.total;
  Coord64 key{c[0], c[1], c[2]};
  for (int a = 0; a < 3; ++a) {
    if (key[a] % dim != 0) {
      in_.fail(fmt::format("{} at ({}, {}, {}) is not aligned to {} voxels", what, c[0], c[1],
                           c[2], dim));
    }
    if (key[a] < -kMaxIndex || key[a] + dim > kMaxIndex) {
      in_.fail(fmt::format("{} at ({}, {}, {}) lies beyond the index range +-2^30", what,
                           c[0], c[1], c[2]));
    }
  }
  return key;
}

void TreeWalk::block(std::uint64_t bytes) {
  const auto n = in_.get<std::int64_t>("the size of a compressed block");
  if (n <= 0) {
    if (n == std::numeric_limits<std::int64_t>::min() || std::uint64_t(-n) != bytes) {
      in_.fail(fmt::format("an uncompressed block of {} bytes where {} are expected",
                           n == std::numeric_limits<std::int64_t>::min() ? 0 : -n, bytes));
    }
    in_.skip(bytes, "an uncompressed block");
    return;
  }
  if (std::uint64_t(n) > in_.remaining()) in_.truncated("a compressed block", std::uint64_t(n));
  if (!(compression_ & vio::COMPRESS_BLOSC)) {
    in_.skip(std::uint64_t(n), "a zip block");
    return;
  }
  // Blosc trusts its own header for both sizes: they must be the block's and the values'.
  constexpr std::uint64_t kHeader = 16;
  if (std::uint64_t(n) < kHeader) in_.fail("a blosc block shorter than its header");
  unsigned char header[kHeader];
  in_.read(header, kHeader, "a blosc header");
  std::uint32_t nbytes = 0, cbytes = 0;
  std::memcpy(&nbytes, header + 4, 4);
  std::memcpy(&cbytes, header + 12, 4);
  if (nbytes != bytes || cbytes != std::uint64_t(n)) {
    in_.fail(fmt::format("a blosc block of {} bytes declaring {} bytes holding {}, where {} "
                         "bytes of values are expected",
                         n, cbytes, nbytes, bytes));
  }
  in_.skip(std::uint64_t(n) - kHeader, "a blosc block");
}

// io::readCompressedValues, with the same cases.
void TreeWalk::values(std::uint64_t entries, std::uint64_t active, std::uint64_t maskBytes) {
  const auto flag = in_.get<std::int8_t>("a node's compression flag");
  if (flag < vio::NO_MASK_OR_INACTIVE_VALS || flag > vio::NO_MASK_AND_ALL_VALS) {
    in_.fail(fmt::format("unknown node compression flag {}", int(flag)));
  }
  if (flag == vio::NO_MASK_AND_ONE_INACTIVE_VAL || flag == vio::MASK_AND_ONE_INACTIVE_VAL ||
      flag == vio::MASK_AND_TWO_INACTIVE_VALS) {
    in_.skip(codec_.valueBytes, "an inactive value");
    if (flag == vio::MASK_AND_TWO_INACTIVE_VALS) in_.skip(codec_.valueBytes, "an inactive value");
  }
  if (flag == vio::MASK_AND_NO_INACTIVE_VALS || flag == vio::MASK_AND_ONE_INACTIVE_VAL ||
      flag == vio::MASK_AND_TWO_INACTIVE_VALS) {
    in_.skip(maskBytes, "a selection mask");
  }
  const bool maskCompressed = compression_ & vio::COMPRESS_ACTIVE_MASK;
  const std::uint64_t count =
      maskCompressed && flag != vio::NO_MASK_AND_ALL_VALS ? active : entries;
  const bool halves = half_ && codec_.halfBytes > 0;
  if (halves && count == 0) return;  // io::HalfReader reads nothing then
  const std::uint64_t bytes = count * (halves ? codec_.halfBytes : codec_.valueBytes);
  if (compression_ & (vio::COMPRESS_BLOSC | vio::COMPRESS_ZIP)) {
    block(bytes);
  } else {
    in_.skip(bytes, "node values");
  }
}

void TreeWalk::topology() {
  if (in_.get<std::int32_t>("the tree's buffer count") != 1) in_.fail("a multi-buffer tree");
  std::vector<char> background(codec_.valueBytes);
  in_.read(background.data(), codec_.valueBytes, "the background value");
  out_.background = codec_.format(background.data());
  const auto tiles = in_.get<std::uint32_t>("the root's tile count");
  const auto children = in_.get<std::uint32_t>("the root's child count");
  const std::uint64_t tileBytes = 12 + codec_.valueBytes + 1;
  const std::uint64_t childBytes = 12 + 2 * kUpper.maskBytes() + 1;
  if (tiles > in_.remaining() / tileBytes) in_.truncated("the root's tiles", tiles * tileBytes);
  if (children > in_.remaining() / childBytes) {
    in_.truncated("the root's children", children * childBytes);
  }
  std::vector<Coord64> keys;
  keys.reserve(std::uint64_t(tiles) + children);
  for (std::uint32_t t = 0; t < tiles; ++t) {
    const Coord64 key = rootKey("a root tile");
    in_.skip(codec_.valueBytes, "a root tile's value");
    const auto active = in_.get<std::uint8_t>("a root tile's state");
    if (active > 1) in_.fail(fmt::format("a root tile's active flag is {}", int(active)));
    if (active) activeTile(key, kUpper.total);
    keys.push_back(key);
  }
  for (std::uint32_t c = 0; c < children; ++c) {
    const Coord64 key = rootKey("a root child");
    // OpenVDB reads the buffers in the root table's order: children must come in it.
    if (c > 0 && !(keys.back() < key)) in_.fail("the root's children are out of order");
    keys.push_back(key);
    upper(key);
  }
  std::sort(keys.begin(), keys.end());
  if (std::adjacent_find(keys.begin(), keys.end()) != keys.end()) {
    in_.fail("the root holds two entries at the same origin");
  }
  out_.rootTiles = tiles;
  out_.treeBytes = saturatingAdd(out_.treeBytes, codec_.treeBytes);
  out_.treeBytes = saturatingAdd(out_.treeBytes, saturatingMul(keys.size(), codec_.rootEntryBytes));
}

void TreeWalk::upper(const Coord64& origin) {
  const auto childMask = mask(kUpper, "an upper node's child mask");
  const auto valueMask = mask(kUpper, "an upper node's value mask");
  for (std::size_t w = 0; w < childMask.size(); ++w) {
    if (childMask[w] & valueMask[w]) in_.fail("an upper node's child and value masks overlap");
  }
  values(kUpper.entries(), std::uint64_t(popcount(valueMask)), kUpper.maskBytes());
  forEachOn(valueMask, [&](std::uint64_t n) {
    activeTile(childOrigin(origin, kUpper, n), kUpper.childTotal);
  });
  ++out_.internalNodes;
  out_.treeBytes = saturatingAdd(out_.treeBytes, codec_.upperBytes);
  forEachOn(childMask, [&](std::uint64_t n) { lower(childOrigin(origin, kUpper, n)); });
}

void TreeWalk::lower(const Coord64& origin) {
  const auto childMask = mask(kLower, "a lower node's child mask");
  const auto valueMask = mask(kLower, "a lower node's value mask");
  for (std::size_t w = 0; w < childMask.size(); ++w) {
    if (childMask[w] & valueMask[w]) in_.fail("a lower node's child and value masks overlap");
  }
  values(kLower.entries(), std::uint64_t(popcount(valueMask)), kLower.maskBytes());
  forEachOn(valueMask, [&](std::uint64_t n) {
    activeTile(childOrigin(origin, kLower, n), kLower.childTotal);
  });
  ++out_.internalNodes;
  out_.treeBytes = saturatingAdd(out_.treeBytes, codec_.lowerBytes);
  forEachOn(childMask, [&](std::uint64_t n) { leafTopology(childOrigin(origin, kLower, n)); });
}

void TreeWalk::leafTopology(const Coord64& origin) {
  unsigned char bytes[64];
  in_.read(bytes, sizeof bytes, "a leaf's value mask");
  int active = 0;
  // Bit n = 64x + 8y + z: byte 8x + y holds the row of z.
  for (int b = 0; b < 64; ++b) {
    if (!bytes[b]) continue;
    active += __builtin_popcount(bytes[b]);
    const std::int64_t x = b >> 3, y = b & 7;
    const std::int64_t z0 = __builtin_ctz(bytes[b]), z1 = 31 - __builtin_clz(bytes[b]);
    extend({origin[0] + x, origin[1] + y, origin[2] + z0},
           {origin[0] + x, origin[1] + y, origin[2] + z1});
  }
  out_.activeVoxels = saturatingAdd(out_.activeVoxels, std::uint64_t(active));
  leafActive_.push_back(static_cast<std::uint16_t>(active));
  ++out_.leaves;
  out_.treeBytes = saturatingAdd(out_.treeBytes, codec_.leafBytes);
}

void TreeWalk::buffers() {
  for (const std::uint16_t active : leafActive_) {
    in_.skip(kLeaf.maskBytes(), "a leaf's value mask");
    values(kLeaf.entries(), active, kLeaf.maskBytes());
  }
}

}  // namespace

const TreeCodec* treeCodec(const std::string& gridType) {
  static const std::map<std::string, TreeCodec> codecs = {
      {openvdb::FloatGrid::gridType(), makeCodec<openvdb::FloatGrid>(2)},
      {openvdb::DoubleGrid::gridType(), makeCodec<openvdb::DoubleGrid>(2)},
      {openvdb::Int32Grid::gridType(), makeCodec<openvdb::Int32Grid>(0)},
      {openvdb::Int64Grid::gridType(), makeCodec<openvdb::Int64Grid>(0)},
      {openvdb::Vec3IGrid::gridType(), makeCodec<openvdb::Vec3IGrid>(0)},
      {openvdb::Vec3SGrid::gridType(), makeCodec<openvdb::Vec3SGrid>(6)},
      {openvdb::Vec3DGrid::gridType(), makeCodec<openvdb::Vec3DGrid>(6)},
  };
  const auto it = codecs.find(gridType);
  return it == codecs.end() ? nullptr : &it->second;
}

void checkTree(ByteReader& in, const TreeCodec& codec, std::uint32_t compression, bool halves,
               std::uint64_t blockPos, std::uint64_t endPos, GridCheck& out) {
  TreeWalk walk(in, codec, compression, halves, out);
  walk.topology();
  if (blockPos && in.position() != blockPos) {
    in.fail(fmt::format("the tree's topology ends at byte {}, not where the grid's blocks "
                        "start (byte {})",
                        in.position(), blockPos));
  }
  walk.buffers();
  if (endPos && in.position() != endPos) {
    in.fail(fmt::format("the grid's blocks end at byte {}, not where the grid ends (byte {})",
                        in.position(), endPos));
  }
  out.valueType = codec.valueType;
  out.treeChecked = true;
}

}  // namespace clay::frames
