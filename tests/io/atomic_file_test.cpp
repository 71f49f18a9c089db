// SPDX-License-Identifier: Apache-2.0
#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace clay::io {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public test::TempDirTest {
 protected:
  static std::string contents(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
};

TEST_F(AtomicFileTest, ReplacesTheTargetWholeAndLeavesNoTemporary) {
  { std::ofstream(path("out.txt")) << "old"; }
  AtomicFile file(path("out.txt"));
  file.write("new ");
  file.stream() << "contents";
  // Until commit, readers see the old file; the temporary is hidden beside it.
  EXPECT_EQ(contents(path("out.txt")), "old");
  const auto names = entries();
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names[0].rfind(".out.txt.clay-" + std::to_string(::getpid()) + "-", 0), 0u) << names[0];
  EXPECT_EQ(file.commit(), 12u);
  EXPECT_EQ(contents(path("out.txt")), "new contents");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.txt"});
}

TEST_F(AtomicFileTest, AbandonedWritesLeaveThePreviousFile) {
  { std::ofstream(path("keep.txt")) << "previous"; }
  {
    AtomicFile file(path("keep.txt"));
    file.write("half a file");
  }  // destroyed without commit: an exception unwinding, say
  EXPECT_EQ(contents(path("keep.txt")), "previous");
  EXPECT_EQ(entries(), std::vector<std::string>{"keep.txt"});
}

TEST_F(AtomicFileTest, TemporaryNamesAreUnpredictableAndNeverFollowALink) {
  // Two temporaries for the same target in one process get different names.
  AtomicFile a(path("t.vdb")), b(path("t.vdb"));
  const auto names = entries();
  ASSERT_EQ(names.size(), 2u);
  EXPECT_NE(names[0], names[1]);
  // A link planted under the predictable part of the name is not used.
  fs::create_symlink("/dev/null", path(".t.vdb.clay-" + std::to_string(::getpid()) + "-"));
  AtomicFile c(path("t.vdb"));
  c.write("x");
  c.commit();
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(path("t.vdb"))));
  EXPECT_EQ(contents(path("t.vdb")), "x");
}

TEST_F(AtomicFileTest, NewFilesGetTheUsualPermissions) {
  const mode_t mask = ::umask(022);
  writeFileAtomically(path("p.txt"), "x");
  ::umask(mask);
  struct stat st;
  ASSERT_EQ(::stat(path("p.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST_F(AtomicFileTest, ALinkAtTheTargetsNameIsReplacedNeverFollowed) {
  // Another user's links in a shared output directory: to a device, and to a file of ours.
  { std::ofstream(path("victim")) << "victim"; }
  fs::create_symlink("/dev/null", path("d.0001.vdb"));
  fs::create_symlink(path("victim"), path("d.0002.vdb"));
  writeFileAtomically(path("d.0001.vdb"), "frame 1");
  writeFileAtomically(path("d.0002.vdb"), "frame 2");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(path("d.0001.vdb"))));
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(path("d.0002.vdb"))));
  EXPECT_EQ(contents(path("d.0001.vdb")), "frame 1");
  EXPECT_EQ(contents(path("d.0002.vdb")), "frame 2");
  EXPECT_EQ(contents(path("victim")), "victim");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(entries(), (std::vector<std::string>{"d.0001.vdb", "d.0002.vdb", "victim"}));
}

TEST_F(AtomicFileTest, DevicesNamedThemselvesAreWrittenInPlace) {
  writeFileAtomically("/dev/null", "discarded");
  writeFileAtomically("/dev/stdout", "");  // the system's own link, followed
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicFileTest, AFifoNobodyReadsIsAnIoErrorNotAHang) {
  ASSERT_EQ(::mkfifo(path("f.vdb").c_str(), 0600), 0);
  try {
    writeFileAtomically(path("f.vdb"), "x");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("no process is reading"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_fifo(path("f.vdb")));
  EXPECT_EQ(entries(), std::vector<std::string>{"f.vdb"});
}

TEST_F(AtomicFileTest, ANameOfUpTo255BytesCanBeWritten) {
  for (const std::size_t n : {200u, 233u, 240u, 255u}) {
    const std::string name = std::string(n - 4, 'n') + ".vdb";
    writeFileAtomically(path(name), "x");
    EXPECT_EQ(contents(path(name)), "x") << n;
    fs::remove(path(name));
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicFileTest, MissingDirectoryAndDirectoryTargetsAreIoErrors) {
  EXPECT_THROW(writeFileAtomically(path("no/such/dir/f"), "x"), IoError);
  fs::create_directories(path("d"));
  try {
    writeFileAtomically(path("d"), "x");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
}

// A full disk, as a file size limit in a child process: the write fails with the OS's
// reason and the previous file stays as it was.
TEST_F(AtomicFileTest, FullDiskIsAnIoErrorAndKeepsThePreviousFile) {
  { std::ofstream(path("big.bin")) << "previous"; }
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG instead of killing us
    const rlimit limit{1 << 16, 1 << 16};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      writeFileAtomically(path("big.bin"), std::string(1 << 20, 'x'));
      ::_exit(1);  // no error: wrong
    } catch (const IoError& e) {
      const std::string what = e.what();
      ::_exit(what.find("big.bin") != std::string::npos && what.find("large") != std::string::npos
                  ? 0
                  : 2);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(contents(path("big.bin")), "previous");
  EXPECT_EQ(entries(), std::vector<std::string>{"big.bin"});
}

TEST_F(AtomicFileTest, InterruptCleanupRemovesOpenTemporaries) {
  AtomicFile file(path("i.txt"));
  file.write("partial");
  ASSERT_EQ(entries().size(), 1u);
  removeTemporariesNow();  // what the SIGINT handler calls
  EXPECT_TRUE(entries().empty());
}

}  // namespace
}  // namespace clay::io
