// SPDX-License-Identifier: Apache-2.0
// TetGen in a child process (see tet/tetgen_process.h for why).
#include "tet/tetgen_process.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"

namespace clay::tet {
namespace {

std::string tetgenErrorText(int code) {
  switch (code) {
    case 1:
      return "out of memory";
    case 2:
      return "internal error";
    case 3:
      return "the surface mesh self-intersects";
    case 4:
      return "a very small input feature size (nearly touching parts)";
    case 5:
      return "two very close input facets";
    case 10:
      return "an input error";
    default:
      return "an error";
  }
}

// TetGen runs in a child process. Debian's TetGen 1.5.0 frees its memory twice when it
// reports an error (terminatetetgen frees it, then the unwinding destructor again), so every
// error (self-intersection, nearly touching facets, out of memory) crashes the process
// instead of throwing the documented int. The child also keeps TetGen's unconditional
// printf off our stdout. It sends a Header, then the points (doubles) and tets (ints).
struct Header {
  std::int32_t kind;   // 0: mesh follows, 1: self-intersections found, 2: TetGen threw
  std::int32_t value;  // intersecting triangles, or the thrown code
  std::int64_t points, tets;
};

bool writeAll(int fd, const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

bool readAll(int fd, void* data, size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

[[noreturn]] void childMain(int fd, tetgenio& in, tetgenbehavior& behaviour, bool quiet) {
  const rlimit noCore{0, 0};
  ::setrlimit(RLIMIT_CORE, &noCore);  // a crash is expected on bad input: no core file
  if (quiet) {
    const int devNull = ::open("/dev/null", O_WRONLY);
    if (devNull >= 0) ::dup2(devNull, STDOUT_FILENO);
  }
  Header header{2, -1, 0, 0};
  try {
    // -d first: it reports self-intersections as faces instead of failing on them.
    tetgenbehavior diagnose;
    char diagnoseSwitches[] = "pdQ";
    diagnose.parse_commandline(diagnoseSwitches);
    tetgenio found;
    ::tetrahedralize(&diagnose, &in, &found);
    if (found.numberoftrifaces > 0) {
      header = {1, found.numberoftrifaces, 0, 0};
      writeAll(fd, &header, sizeof header);
      ::_exit(0);
    }
    tetgenio out;
    ::tetrahedralize(&behaviour, &in, &out);
    header = {0, out.firstnumber, out.numberofpoints,
              out.numberofcorners == 4 ? out.numberoftetrahedra : 0};
    const bool ok = writeAll(fd, &header, sizeof header) &&
                    writeAll(fd, out.pointlist, sizeof(REAL) * 3 * size_t(header.points)) &&
                    writeAll(fd, out.tetrahedronlist, sizeof(int) * 4 * size_t(header.tets));
    ::_exit(ok ? 0 : 1);
  } catch (int code) {
    header.value = code;
  } catch (...) {
  }
  writeAll(fd, &header, sizeof header);
  ::_exit(0);
}

}  // namespace

TetMesh runTetGen(tetgenio& in, tetgenbehavior& behaviour, bool quiet) {
  int fds[2];
  if (::pipe(fds) != 0) throw ModelError("cannot start TetGen: no pipe");
  std::fflush(stdout);  // the child must not flush our buffered output a second time
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw RefusedError("cannot start TetGen: fork failed (out of memory or processes)");
  }
  if (pid == 0) {
    ::close(fds[0]);
    childMain(fds[1], in, behaviour, quiet);
  }
  ::close(fds[1]);
  Header header{};
  std::vector<double> points;
  std::vector<int> tets;
  bool complete = readAll(fds[0], &header, sizeof header);
  if (complete && header.kind == 0) {
    points.resize(3 * size_t(header.points));
    tets.resize(4 * size_t(header.tets));
    complete = readAll(fds[0], points.data(), sizeof(double) * points.size()) &&
               readAll(fds[0], tets.data(), sizeof(int) * tets.size());
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!complete) {
    const std::string how = WIFSIGNALED(status) ? fmt::format("signal {}", WTERMSIG(status))
                                                : fmt::format("exit {}", WEXITSTATUS(status));
    throw ModelError(fmt::format(
        "TetGen failed on the surface mesh ({}): the surface probably has nearly touching or "
        "coincident parts (TetGen 1.5.0 crashes instead of reporting them)",
        how));
  }
  if (header.kind == 1) {
    throw ModelError(fmt::format(
        "the surface mesh self-intersects: {} triangles cross others (TetGen error code 3)",
        header.value));
  }
  if (header.kind == 2) {
    if (header.value == 1)
      throw RefusedError("TetGen ran out of memory: raise the maximum tet volume");
    throw ModelError(fmt::format(
        "TetGen cannot tetrahedralise the surface mesh: {} (TetGen error code {}); the surface "
        "must be closed and must not self-intersect",
        tetgenErrorText(header.value), header.value));
  }
  if (header.tets <= 0) {
    throw ModelError("TetGen made no tetrahedra: the surface mesh encloses no volume");
  }
  TetMesh result;
  result.points.resize(size_t(header.points));
  for (size_t i = 0; i < result.points.size(); ++i) {
    result.points[i] = Vec3(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
  }
  result.tets.resize(size_t(header.tets));
  for (size_t t = 0; t < result.tets.size(); ++t) {
    for (size_t k = 0; k < 4; ++k) {
      result.tets[t][k] = static_cast<std::uint32_t>(tets[4 * t + k] - header.value);
    }
  }
  return result;
}

}  // namespace clay::tet
