// SPDX-License-Identifier: Apache-2.0
// A main for the fuzz targets without libFuzzer: runs LLVMFuzzerTestOneInput once on every
// file named (a directory stands for the files in it, recursively). The CI form of the fuzz
// run (docs/reliability.md): the normal build replays the committed corpus, the seeds and
// every reproducer, so a regression on a known input fails the suite even where clang's
// sanitizers are not built. A crash or an escaping exception (an internal error) fails the
// run; exit 2 for an unreadable argument.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

// Runs the target on one file; false if it cannot be read.
bool replayFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  long replayed = 0;
  for (int i = 1; i < argc; ++i) {
    std::vector<fs::path> files;
    std::error_code error;
    if (fs::is_directory(argv[i], error)) {
      for (const auto& entry : fs::recursive_directory_iterator(argv[i]))
        if (entry.is_regular_file()) files.push_back(entry.path());
    } else {
      files.emplace_back(argv[i]);
    }
    for (const fs::path& file : files) {
      if (!replayFile(file)) {
        std::fprintf(stderr, "replay: cannot read %s\n", file.c_str());
        return 2;
      }
      ++replayed;
    }
  }
  std::fprintf(stderr, "replay: %ld inputs, none failed\n", replayed);
  return replayed > 0 ? 0 : 2;
}
