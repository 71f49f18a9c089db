// SPDX-License-Identifier: Apache-2.0
// Temporaries of killed writers (io/stale_temporaries.h): removed when their process is gone
// and no one holds them, left (and said) when the PID runs, never touched while a writer
// holds them, and only those of the target being written.
#include "io/stale_temporaries.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/atomic_file.h"
#include "tests/support/temp_dir.h"

namespace clay::io {
namespace {

namespace fs = std::filesystem;

class StaleTemporariesTest : public test::TempDirTest {
 protected:
  std::string plant(const std::string& name) const {
    std::ofstream(path(name)) << "half a frame";
    return path(name);
  }
};

// A PID that ran and no longer does.
int deadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

std::vector<StaleTemporary> gReported;
void remember(const StaleTemporary& t) { gReported.push_back(t); }

TEST_F(StaleTemporariesTest, AKilledWritersTemporaryIsRemovedWhenTheTargetIsWrittenAgain) {
  const int pid = deadPid();
  const std::string stale = plant(".d.0003.vdb.clay-" + std::to_string(pid) + "-Ab12Cd");
  const std::string other = plant(".d.0004.vdb.clay-" + std::to_string(pid) + "-Ab12Cd");
  const std::string unlike = plant(".d.0003.vdb.tmp-" + std::to_string(pid));
  gReported.clear();
  setStaleTemporaryReporter(remember);
  {
    AtomicFile file(path("d.0003.vdb"));
    file.write("whole");
    file.commit();
  }
  setStaleTemporaryReporter(nullptr);
  ASSERT_EQ(gReported.size(), 1u);
  EXPECT_EQ(gReported[0].path, stale);
  EXPECT_EQ(gReported[0].pid, pid);
  EXPECT_TRUE(gReported[0].removed);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(other));   // another target's: its own run will see to it
  EXPECT_TRUE(fs::exists(unlike));  // not named as clay names its temporaries
}

TEST_F(StaleTemporariesTest, OneWhosePidRunsIsListedNotRemoved) {
  const std::string name = ".x.vdb.clay-" + std::to_string(::getppid()) + "-ZZZZZZ";
  plant(name);
  const auto found = removeStaleTemporaries(path("x.vdb"));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_FALSE(found[0].removed);
  EXPECT_TRUE(fs::exists(path(name)));
}

TEST_F(StaleTemporariesTest, ALiveWritersTemporaryIsNeverTouched) {
  // A writer in another process, holding its temporary (and so its lock) open.
  int ready[2], done[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(done), 0);
  const pid_t child = ::fork();
  if (child == 0) {
    AtomicFile file(path("y.vdb"));
    file.write("in progress");
    char c = 'r';
    (void)!::write(ready[1], &c, 1);
    (void)!::read(done[0], &c, 1);
    ::_exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  // Even a PID that looks dead does not make a held temporary stale.
  std::string held;
  for (const auto& e : fs::directory_iterator(dir_)) held = e.path().string();
  const std::string renamed = path(".y.vdb.clay-" + std::to_string(deadPid()) + "-Qq99Qq");
  fs::rename(held, renamed);
  EXPECT_TRUE(removeStaleTemporaries(path("y.vdb")).empty());
  EXPECT_TRUE(fs::exists(renamed));
  (void)!::write(done[1], &c, 1);
  ::waitpid(child, nullptr, 0);
}

}  // namespace
}  // namespace clay::io
