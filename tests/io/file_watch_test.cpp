// SPDX-License-Identifier: Apache-2.0
// What the live authoring loop sees of a save: in place, by rename, deleted, made again,
// two saves within the debounce, and files beside the watched ones.
#include "io/file_watch.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <thread>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace clay {
namespace {

using std::chrono::milliseconds;
using Strings = std::vector<std::string>;

class FileWatchTest : public test::TempDirTest {
 protected:
  void write(const std::string& name, const std::string& text) {
    std::ofstream(path(name)) << text;
  }
  // Everything reported within five seconds (a loaded machine may deliver late).
  Strings reported(io::FileWatch& watch) {
    Strings all;
    for (int i = 0; i < 100 && all.empty(); ++i) {
      for (std::string& p : watch.poll(milliseconds(50))) all.push_back(std::move(p));
    }
    return all;
  }
};

TEST_F(FileWatchTest, ASaveInPlaceIsReportedOnceAsGiven) {
  write("a.model", "one");
  io::FileWatch watch({path("a.model")});
  EXPECT_TRUE(watch.poll(milliseconds(0)).empty());
  write("a.model", "two");
  EXPECT_EQ(reported(watch), Strings{path("a.model")});
  EXPECT_TRUE(watch.poll(milliseconds(150)).empty()) << "reported twice";
}

TEST_F(FileWatchTest, ASaveByRenameIsReported) {
  write("a.model", "one");
  io::FileWatch watch({path("a.model")});
  write(".a.model.swp", "two");
  ASSERT_EQ(std::rename(path(".a.model.swp").c_str(), path("a.model").c_str()), 0);
  EXPECT_EQ(reported(watch), Strings{path("a.model")});
}

TEST_F(FileWatchTest, ADeletedFileIsReportedAndStillWatchedWhenMadeAgain) {
  write("a.model", "one");
  io::FileWatch watch({path("a.model")});
  std::remove(path("a.model").c_str());
  EXPECT_EQ(reported(watch), Strings{path("a.model")});
  write("a.model", "again");
  EXPECT_EQ(reported(watch), Strings{path("a.model")});
}

TEST_F(FileWatchTest, TwoSavesWithinTheDebounceAreOneReport) {
  write("a.model", "one");
  // A long debounce, so that a loaded machine's pauses do not split the two saves.
  io::FileWatch watch({path("a.model")}, milliseconds(1000));
  write("a.model", "two");
  std::this_thread::sleep_for(milliseconds(20));
  write("a.model", "three");
  EXPECT_TRUE(watch.poll(milliseconds(0)).empty()) << "reported before the debounce";
  EXPECT_EQ(reported(watch), Strings{path("a.model")});
  EXPECT_TRUE(watch.poll(milliseconds(1200)).empty());
}

TEST_F(FileWatchTest, OtherFilesInTheDirectoryAreNotReported) {
  write("a.model", "one");
  write("b.anim", "one");
  io::FileWatch watch({path("a.model"), path("b.anim")});
  write("notes.txt", "unrelated");
  EXPECT_TRUE(watch.poll(milliseconds(150)).empty());
  write("b.anim", "two");
  EXPECT_EQ(reported(watch), Strings{path("b.anim")});
}

TEST_F(FileWatchTest, AMissingDirectoryIsAnIoError) {
  EXPECT_THROW(io::FileWatch({path("no/such/dir/a.model")}), IoError);
}

}  // namespace
}  // namespace clay
