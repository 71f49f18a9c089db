// SPDX-License-Identifier: Apache-2.0
// The corpus of bad modelling scripts (tests/data/bad_scripts): each file is one mistake a
// user can make, and its first line states the diagnostic Clay must give,
// `# expect: LINE:COLUMN: MESSAGE-SUBSTRING`. Each file is its own test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/scene_builder.h"

namespace clay {
namespace {

namespace fs = std::filesystem;

constexpr size_t kMinimumCorpusSize = 24;

std::string corpusDirectory() {
  return std::string(CLAY_SOURCE_DIR) + "/tests/data/bad_scripts";
}

// Every `.model` file of the corpus, sorted, as paths.
std::vector<std::string> corpusFiles() {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(corpusDirectory(), ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".model") {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The file's lines, split on '\n', with a trailing '\r' removed.
std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

struct Expectation {
  int line = 0;
  int column = 0;
  std::string message;
};

// Parses the first line, `# expect: LINE:COLUMN: MESSAGE-SUBSTRING`.
std::optional<Expectation> parseExpectation(const std::string& firstLine) {
  static const std::regex pattern(R"(^# expect: ([0-9]+):([0-9]+): (.+)$)");
  std::smatch m;
  if (!std::regex_match(firstLine, m, pattern)) return std::nullopt;
  Expectation e;
  e.line = std::stoi(m[1].str());
  e.column = std::stoi(m[2].str());
  e.message = m[3].str();
  return e;
}

std::string testNameOf(const std::string& path) {
  std::string name = fs::path(path).stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name.empty() ? "unnamed" : name;
}

class BadScripts : public testing::TestWithParam<std::string> {};

TEST_P(BadScripts, ReportsTheExpectedDiagnostic) {
  const std::string path = GetParam();
  const std::vector<std::string> lines = splitLines(readFile(path));
  ASSERT_FALSE(lines.empty()) << path << " is empty";
  const std::optional<Expectation> expected = parseExpectation(lines.front());
  ASSERT_TRUE(expected) << path << ": the first line must be "
                        << "`# expect: LINE:COLUMN: MESSAGE`, found: " << lines.front();

  std::optional<ScriptError> error;
  try {
    loadScene(path);
  } catch (const ScriptError& e) {
    error = e;
  } catch (const std::exception& e) {
    FAIL() << path << ": expected a ScriptError, got another exception: " << e.what();
  } catch (...) {
    FAIL() << path << ": expected a ScriptError, got a non-standard exception";
  }
  ASSERT_TRUE(error) << path << ": loaded without error, expected " << lines.front().substr(10);

  const std::string what = error->what();
  SCOPED_TRACE(what);
  EXPECT_EQ(error->location().file, path);
  EXPECT_EQ(error->location().line, expected->line);
  EXPECT_EQ(error->location().column, expected->column);
  EXPECT_NE(error->message().find(expected->message), std::string::npos)
      << "message: " << error->message() << "\nexpected to contain: " << expected->message;

  const std::string prefix =
      path + ":" + std::to_string(expected->line) + ":" + std::to_string(expected->column) + ": ";
  EXPECT_EQ(what.compare(0, prefix.size(), prefix), 0) << "what() should start with " << prefix;

  // The excerpt: the offending line, then a caret under the column, both indented.
  ASSERT_GE(expected->line, 1);
  ASSERT_LE(static_cast<size_t>(expected->line), lines.size());
  const std::string& sourceLine = lines[static_cast<size_t>(expected->line - 1)];
  ASSERT_FALSE(sourceLine.empty()) << "the expected location is on an empty line";
  EXPECT_LE(static_cast<size_t>(expected->column), sourceLine.size() + 1)
      << "the column lies beyond the end of its line";
  // The excerpt is the second line of what(), the caret line the third. Long lines are
  // shown as a window around the column, marked with "...".
  const std::vector<std::string> whatLines = splitLines(what);
  ASSERT_GE(whatLines.size(), 3u) << "no excerpt and caret line";
  const std::string& quotedLine = whatLines[1];
  const std::string& caretLine = whatLines[2];
  ASSERT_EQ(quotedLine.compare(0, 4, "    "), 0) << "excerpt not indented: " << quotedLine;
  ASSERT_EQ(caretLine.compare(0, 4, "    "), 0) << "caret line not indented: " << caretLine;
  std::string quoted = quotedLine.substr(4);
  const std::string caret = caretLine.substr(4);
  size_t shift = 0;  // bytes of the source line cut off before the window
  if (quoted == sourceLine) {
    // the whole line
  } else {
    ASSERT_GT(sourceLine.size(), 120u) << "what() does not quote the line: " << sourceLine;
    EXPECT_LE(quoted.size(), 126u) << "a long line is not abbreviated";
    std::string inner = quoted;
    const bool cutFront = inner.compare(0, 3, "...") == 0;
    if (cutFront) inner = inner.substr(3);
    if (inner.size() >= 3 && inner.compare(inner.size() - 3, 3, "...") == 0) {
      inner.resize(inner.size() - 3);
    }
    const size_t at = sourceLine.find(inner);
    ASSERT_NE(at, std::string::npos) << "the window is not part of the line: " << quoted;
    shift = at - (cutFront ? 3 : 0);
  }
  const size_t column = static_cast<size_t>(expected->column);
  const size_t caretAt = column - 1 - shift;
  EXPECT_EQ(caret.size(), caretAt + 1) << "caret line: '" << caret << "'";
  EXPECT_EQ(caret.find('^'), caretAt) << "caret line: '" << caret << "'";
  EXPECT_EQ(caret.find_first_not_of(" \t"), caretAt) << "caret line: '" << caret << "'";
  if (column <= sourceLine.size()) {
    EXPECT_EQ(quoted[caretAt], sourceLine[column - 1]) << "the caret is not under the column";
  }
}

std::string paramName(const testing::TestParamInfo<std::string>& param) {
  return testNameOf(param.param);
}

INSTANTIATE_TEST_SUITE_P(BadScripts, BadScripts, testing::ValuesIn(corpusFiles()), paramName);

TEST(BadScriptsCorpus, HasAtLeast24Files) {
  EXPECT_GE(corpusFiles().size(), kMinimumCorpusSize) << "in " << corpusDirectory();
}

TEST(BadScriptsCorpus, TestNamesAreDistinct) {
  std::vector<std::string> names;
  for (const auto& f : corpusFiles()) names.push_back(testNameOf(f));
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
}

}  // namespace
}  // namespace clay
