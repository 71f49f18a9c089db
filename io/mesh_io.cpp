// SPDX-License-Identifier: Apache-2.0
#include "io/mesh_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include "core/check.h"
#include "core/colour.h"
#include "core/error.h"
#include "io/atomic_file.h"

namespace clay::io {
namespace {

// Output built in memory and handed to the atomic file in large blocks.
class Sink {
 public:
  explicit Sink(io::AtomicFile& file) : file_(file) {}
  fmt::memory_buffer& buffer() { return buffer_; }
  void maybeFlush() {
    if (buffer_.size() >= (1u << 20)) flush();
  }
  void flush() {
    file_.write(std::string_view(buffer_.data(), buffer_.size()));
    buffer_.clear();
  }
  // Little-endian whatever the host, as the PLY header promises.
  void putU32(std::uint32_t v) {
    const char bytes[4] = {static_cast<char>(v & 0xff), static_cast<char>((v >> 8) & 0xff),
                           static_cast<char>((v >> 16) & 0xff), static_cast<char>(v >> 24)};
    buffer_.append(bytes, bytes + 4);
  }
  void putFloat(double v) {
    const float f = static_cast<float>(v);
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    putU32(bits);
  }
  void putByte(std::uint8_t v) {
    const char c = static_cast<char>(v);
    buffer_.append(&c, &c + 1);
  }

 private:
  io::AtomicFile& file_;
  fmt::memory_buffer buffer_;
};

// Runs `body` on a sink writing `path` whole or not at all.
template <class Body>
void writeAtomically(const std::string& path, Body&& body) {
  io::AtomicFile file(path);
  Sink sink(file);
  body(sink);
  sink.flush();
  file.commit();
}

void checkMesh(const TriangleMesh& mesh) {
  const size_t n = mesh.points.size();
  auto check = [n](size_t size, const char* what) {
    CLAY_CHECK_MSG(size == 0 || size == n, fmt::format("mesh has {} {} for {} points", size, what, n));
  };
  check(mesh.normals.size(), "normals");
  check(mesh.colours.size(), "colours");
  check(mesh.components.size(), "components");
  check(mesh.velocities.size(), "velocities");
  if (n > 0xffffffffu) throw ModelError(fmt::format("mesh has too many points ({})", n));
  for (const auto& t : mesh.triangles) {
    for (std::uint32_t v : t) {
      CLAY_CHECK_MSG(v < n, fmt::format("triangle index {} of a mesh of {} points", v, n));
    }
  }
}

// A linear colour channel as the 8-bit sRGB code mesh readers (Blender, MeshLab, Houdini)
// take vertex colours to be.
std::uint8_t toSrgbByte(double c) {
  return static_cast<std::uint8_t>(std::lround(linearToSrgb(std::clamp(c, 0.0, 1.0)) * 255.0));
}

// A little-endian cursor over a whole file's bytes; running off the end is an IoError.
class Reader {
 public:
  Reader(const std::string& data, size_t pos, const std::string& path)
      : data_(data), pos_(pos), path_(path) {}
  const unsigned char* take(size_t n) {
    if (data_.size() - pos_ < n) throw IoError(fmt::format("{}: truncated PLY file", path_));
    const auto* p = reinterpret_cast<const unsigned char*>(data_.data() + pos_);
    pos_ += n;
    return p;
  }
  std::uint64_t unsignedOf(size_t n) {
    const unsigned char* p = take(n);
    std::uint64_t v = 0;
    for (size_t i = n; i-- > 0;) v = v << 8 | p[i];
    return v;
  }

 private:
  const std::string& data_;
  size_t pos_;
  const std::string& path_;
};

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;
  bool list = false;
  PlyType countType = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

PlyType plyType(const std::string& name, const std::string& path) {
  if (name == "char" || name == "int8") return PlyType::Int8;
  if (name == "uchar" || name == "uint8") return PlyType::UInt8;
  if (name == "short" || name == "int16") return PlyType::Int16;
  if (name == "ushort" || name == "uint16") return PlyType::UInt16;
  if (name == "int" || name == "int32") return PlyType::Int32;
  if (name == "uint" || name == "uint32") return PlyType::UInt32;
  if (name == "float" || name == "float32") return PlyType::Float32;
  if (name == "double" || name == "float64") return PlyType::Float64;
  throw IoError(fmt::format("{}: unknown PLY property type '{}'", path, name));
}

double readValue(Reader& in, PlyType type) {
  switch (type) {
    case PlyType::Int8:
      return double(static_cast<std::int8_t>(in.unsignedOf(1)));
    case PlyType::UInt8:
      return double(in.unsignedOf(1));
    case PlyType::Int16:
      return double(static_cast<std::int16_t>(in.unsignedOf(2)));
    case PlyType::UInt16:
      return double(in.unsignedOf(2));
    case PlyType::Int32:
      return double(static_cast<std::int32_t>(in.unsignedOf(4)));
    case PlyType::UInt32:
      return double(in.unsignedOf(4));
    case PlyType::Float32: {
      const auto bits = static_cast<std::uint32_t>(in.unsignedOf(4));
      float f;
      std::memcpy(&f, &bits, 4);
      return double(f);
    }
    case PlyType::Float64: {
      const std::uint64_t bits = in.unsignedOf(8);
      double d;
      std::memcpy(&d, &bits, 8);
      return d;
    }
  }
  return 0.0;
}

// Parses the header up to "end_header\n"; returns the elements and sets `bodyStart`.
std::vector<PlyElement> parseHeader(const std::string& data, const std::string& path,
                                    size_t& bodyStart) {
  const std::string end = "end_header\n";
  const size_t at = data.find(end);
  if (data.compare(0, 4, "ply\n") != 0 || at == std::string::npos) {
    throw IoError(fmt::format("{}: not a PLY file", path));
  }
  bodyStart = at + end.size();
  std::istringstream header(data.substr(4, at - 4));
  std::vector<PlyElement> elements;
  bool formatSeen = false;
  for (std::string line; std::getline(header, line);) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string format, version;
      words >> format >> version;
      if (format != "binary_little_endian") {
        throw IoError(fmt::format("{}: PLY format {} is not supported (only binary_little_endian)",
                                  path, format));
      }
      formatSeen = true;
    } else if (keyword == "element") {
      PlyElement e;
      if (!(words >> e.name >> e.count)) throw IoError(fmt::format("{}: bad PLY element", path));
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) throw IoError(fmt::format("{}: PLY property before element", path));
      PlyProperty p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string countType, itemType;
        words >> countType >> itemType;
        p.list = true;
        p.countType = plyType(countType, path);
        type = itemType;
      }
      p.type = plyType(type, path);
      if (!(words >> p.name)) throw IoError(fmt::format("{}: bad PLY property", path));
      elements.back().properties.push_back(p);
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      throw IoError(fmt::format("{}: unexpected PLY header line '{}'", path, line));
    }
  }
  if (!formatSeen) throw IoError(fmt::format("{}: PLY header has no format line", path));
  return elements;
}

}  // namespace

void writeObj(const std::string& path, const TriangleMesh& mesh) {
  checkMesh(mesh);
  const bool normals = !mesh.normals.empty(), colours = !mesh.colours.empty();
  writeAtomically(path, [&](Sink& sink) {
    auto out = std::back_inserter(sink.buffer());
    fmt::format_to(out, "# clay mesh: {} vertices, {} triangles{}\n", mesh.points.size(),
                   mesh.triangles.size(), colours ? "; v x y z r g b, sRGB-encoded in [0, 1]" : "");
    for (size_t i = 0; i < mesh.points.size(); ++i) {
      const Vec3& p = mesh.points[i];
      fmt::format_to(out, "v {} {} {}", float(p.x()), float(p.y()), float(p.z()));
      if (colours) {
        const Vec3& c = mesh.colours[i];
        fmt::format_to(out, " {} {} {}", float(linearToSrgb(std::clamp(c.x(), 0.0, 1.0))),
                       float(linearToSrgb(std::clamp(c.y(), 0.0, 1.0))),
                       float(linearToSrgb(std::clamp(c.z(), 0.0, 1.0))));
      }
      fmt::format_to(out, "\n");
      sink.maybeFlush();
    }
    for (size_t i = 0; normals && i < mesh.normals.size(); ++i) {
      const Vec3& n = mesh.normals[i];
      fmt::format_to(out, "vn {} {} {}\n", float(n.x()), float(n.y()), float(n.z()));
      sink.maybeFlush();
    }
    for (const auto& t : mesh.triangles) {
      const std::uint64_t a = t[0] + 1ull, b = t[1] + 1ull, c = t[2] + 1ull;
      if (normals) {
        fmt::format_to(out, "f {0}//{0} {1}//{1} {2}//{2}\n", a, b, c);
      } else {
        fmt::format_to(out, "f {} {} {}\n", a, b, c);
      }
      sink.maybeFlush();
    }
  });
}

void writePly(const std::string& path, const TriangleMesh& mesh) {
  checkMesh(mesh);
  const bool normals = !mesh.normals.empty(), colours = !mesh.colours.empty(),
             components = !mesh.components.empty(), velocities = !mesh.velocities.empty();
  writeAtomically(path, [&](Sink& sink) {
    auto out = std::back_inserter(sink.buffer());
    fmt::format_to(out, "ply\nformat binary_little_endian 1.0\ncomment written by clay\n");
    fmt::format_to(out, "element vertex {}\n", mesh.points.size());
    fmt::format_to(out, "property float x\nproperty float y\nproperty float z\n");
    if (normals) fmt::format_to(out, "property float nx\nproperty float ny\nproperty float nz\n");
    if (colours) {
      fmt::format_to(out, "property uchar red\nproperty uchar green\nproperty uchar blue\n");
    }
    if (components) fmt::format_to(out, "property int component\n");
    if (velocities) fmt::format_to(out, "property float vx\nproperty float vy\nproperty float vz\n");
    fmt::format_to(out, "element face {}\n", mesh.triangles.size());
    fmt::format_to(out, "property list uchar int vertex_indices\nend_header\n");
    for (size_t i = 0; i < mesh.points.size(); ++i) {
      for (int a = 0; a < 3; ++a) sink.putFloat(mesh.points[i][a]);
      if (normals) {
        for (int a = 0; a < 3; ++a) sink.putFloat(mesh.normals[i][a]);
      }
      if (colours) {
        for (int a = 0; a < 3; ++a) sink.putByte(toSrgbByte(mesh.colours[i][a]));
      }
      if (components) sink.putU32(static_cast<std::uint32_t>(mesh.components[i]));
      if (velocities) {
        for (int a = 0; a < 3; ++a) sink.putFloat(mesh.velocities[i][a]);
      }
      sink.maybeFlush();
    }
    for (const auto& t : mesh.triangles) {
      sink.putByte(3);
      for (std::uint32_t v : t) sink.putU32(v);
      sink.maybeFlush();
    }
  });
}

TriangleMesh readPly(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw IoError(fmt::format("cannot read {}: {}", path, std::strerror(errno)));
  const std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw IoError(fmt::format("cannot read {}", path));
  size_t bodyStart = 0;
  const std::vector<PlyElement> elements = parseHeader(data, path, bodyStart);
  Reader in(data, bodyStart, path);
  TriangleMesh mesh;
  bool sawVertices = false;
  for (const PlyElement& e : elements) {
    const bool vertices = e.name == "vertex", faces = e.name == "face";
    // Every instance takes at least a byte: a count beyond the file is a corrupt header.
    if (!e.properties.empty() && e.count > data.size() - bodyStart) {
      throw IoError(fmt::format("{}: truncated PLY file ({} {} announced)", path, e.count, e.name));
    }
    // Where each vertex property goes: 0-2 point, 3-5 normal, 6-8 colour, 9 component,
    // 12-14 velocity.
    std::vector<int> slot(e.properties.size(), -1);
    bool has[5] = {false, false, false, false, false};
    bool byteColour = false;
    if (vertices) {
      const char* names[] = {"x",   "y",    "z",         "nx", "ny", "nz", "red", "green",
                             "blue", "component", "", "", "vx", "vy", "vz"};
      for (size_t p = 0; p < e.properties.size(); ++p) {
        for (int s = 0; s < 15; ++s) {
          if (!*names[s]) continue;
          if (e.properties[p].name == names[s] && !e.properties[p].list) {
            slot[p] = s;
            has[s / 3] = true;
            if (s >= 6 && s < 9) byteColour = e.properties[p].type == PlyType::UInt8;
          }
        }
      }
      if (!has[0]) throw IoError(fmt::format("{}: PLY vertices have no x y z", path));
      sawVertices = true;
      mesh.points.assign(e.count, Vec3::Zero());
      if (has[1]) mesh.normals.assign(e.count, Vec3::Zero());
      if (has[2]) mesh.colours.assign(e.count, Vec3::Zero());
      if (has[3]) mesh.components.assign(e.count, -1);
      if (has[4]) mesh.velocities.assign(e.count, Vec3::Zero());
    }
    std::vector<std::uint32_t> polygon;
    for (std::uint64_t i = 0; i < e.count; ++i) {
      for (size_t p = 0; p < e.properties.size(); ++p) {
        const PlyProperty& prop = e.properties[p];
        if (prop.list) {
          const auto n = static_cast<std::uint64_t>(readValue(in, prop.countType));
          const bool indices =
              faces && (prop.name == "vertex_indices" || prop.name == "vertex_index");
          polygon.clear();
          for (std::uint64_t k = 0; k < n; ++k) {
            const double v = readValue(in, prop.type);
            if (!indices) continue;
            if (!sawVertices || v < 0 || v >= double(mesh.points.size())) {
              throw IoError(
                  fmt::format("{}: face {} has vertex index {} out of range", path, i, v));
            }
            polygon.push_back(static_cast<std::uint32_t>(v));
          }
          for (size_t k = 2; k < polygon.size(); ++k) {
            mesh.triangles.push_back({polygon[0], polygon[k - 1], polygon[k]});
          }
          continue;
        }
        const double v = readValue(in, prop.type);
        const int s = slot[p];
        if (s < 0) continue;
        if (s < 3)
          mesh.points[i][s] = v;
        else if (s < 6)
          mesh.normals[i][s - 3] = v;
        else if (s < 9)
          mesh.colours[i][s - 6] = srgbToLinear(byteColour ? v / 255.0 : v);
        else if (s == 9)
          mesh.components[i] = static_cast<std::int32_t>(v);
        else
          mesh.velocities[i][s - 12] = v;
      }
    }
  }
  return mesh;
}

std::string meshFormatFor(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return "obj";
  if (ext == ".ply") return "ply";
  throw ModelError(
      fmt::format("cannot tell the mesh format of '{}': the extension must be .obj or .ply", path));
}

void writeMesh(const std::string& path, const TriangleMesh& mesh) {
  if (meshFormatFor(path) == "obj") {
    writeObj(path, mesh);
  } else {
    writePly(path, mesh);
  }
}

}  // namespace clay::io
