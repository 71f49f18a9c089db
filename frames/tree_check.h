// SPDX-License-Identifier: Apache-2.0
// The tree part of the .vdb file check (frames/file_check.h): the topology and buffers of a
// standard 5-4-3 tree walked as OpenVDB 10 reads them, every count and block size checked
// against the bytes there, and what the tree holds counted.
#pragma once

#include <cstdint>
#include <string>

#include "frames/byte_reader.h"
#include "frames/file_check.h"

namespace clay::frames {

/// How the values of one tree type are stored, and what its nodes cost in memory.
struct TreeCodec {
  const char* valueType = "";
  unsigned valueBytes = 0;  ///< sizeof(ValueType).
  unsigned halfBytes = 0;   ///< Bytes of a value saved as halves; 0 if never (integers).
  std::uint64_t treeBytes = 0, leafBytes = 0, lowerBytes = 0, upperBytes = 0, rootEntryBytes = 0;
  std::string (*format)(const char* bytes) = nullptr;  ///< A value as text.
};

/// The codec of OpenVDB grid type `gridType` ("Tree_float_5_4_3"), or null for the types
/// whose trees are not walked (bool, mask, points).
const TreeCodec* treeCodec(const std::string& gridType);

/// Walks the tree starting at the reader's position (topology, then buffers), with the
/// grid's `compression` flags and `half` storage, filling the tree members of `out`.
/// `blockPos`/`endPos` (0 when the file has no grid offsets) are where the buffers must
/// start and the grid end. Throws DataError as the reader does, or for a malformed tree:
/// unaligned, repeated or unordered root entries, nodes beyond kMaxIndex, a node whose
/// child and value masks overlap, unknown compression flags, a block of the wrong size.
void checkTree(ByteReader& in, const TreeCodec& codec, std::uint32_t compression, bool halves,
               std::uint64_t blockPos, std::uint64_t endPos, GridCheck& out);

}  // namespace clay::frames
