#include "src/base/folder_lock.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;

class FolderLockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("safetrack_folder_lock_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "elsewhere");
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string Path(const std::string& name) const {
    return (root_ / name).string();
  }
  static void Touch(const std::string& path) { std::ofstream(path) << "x"; }
  static std::string ErrorOf(const std::string& folder,
                             const std::string& command) {
    try {
      FolderLock lock(folder, command);
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  }
  fs::path root_;
};

// flock locks belong to an open file, so a second lock in this process
// conflicts as another process's would, and names the holder.
TEST_F(FolderLockTest, ASecondWriterIsRefusedNamingTheFirst) {
  {
    const FolderLock lock(Path("out"), "run");
    EXPECT_TRUE(fs::exists(Path("out/.lock")));
    EXPECT_EQ(ErrorOf(Path("out"), "report"),
              Path("out") + ": safetrack run (PID " +
                  std::to_string(::getpid()) +
                  ") is writing this folder; wait for it to finish or write "
                  "elsewhere");
  }
  // Let go: the file is gone and the next writer gets the folder.
  EXPECT_FALSE(fs::exists(Path("out/.lock")));
  EXPECT_EQ(ErrorOf(Path("out"), "report"), "");
}

// A lock file left by a killed writer holds no lock: it is taken over.
TEST_F(FolderLockTest, AStaleLockFileIsTakenOver) {
  fs::create_directories(Path("out"));
  std::ofstream(Path("out/.lock")) << "4242 sweep\n";
  EXPECT_EQ(ErrorOf(Path("out"), "run"), "");
}

TEST_F(FolderLockTest, APlantedLinkIsNotFollowed) {
  fs::create_directories(Path("out"));
  Touch(Path("elsewhere/victim"));
  fs::create_symlink(Path("elsewhere/victim"), Path("out/.lock"));
  EXPECT_NE(ErrorOf(Path("out"), "run").find("is a symbolic link"),
            std::string::npos);
  EXPECT_EQ(ReadFile(Path("elsewhere/victim")), "x");
}

TEST_F(FolderLockTest, RemovesLeftoverTemporariesOnlyInside) {
  fs::create_directories(Path("out/figures"));
  const std::string leftover = ".metrics.json.tmp.abcdefghijkl";
  ASSERT_TRUE(IsTemporaryName(leftover));
  Touch(Path("out/" + leftover));
  Touch(Path("out/figures/.trajectory.png.tmp.abcdefghijkl"));
  Touch(Path("out/metrics.json"));
  Touch(Path("out/.metrics.json.tmp.123"));  // not one of our names
  Touch(Path("elsewhere/" + leftover));
  fs::create_directory_symlink(Path("elsewhere"), Path("out/linked"));
  RemoveLeftoverTemporaries(Path("out"));
  EXPECT_FALSE(fs::exists(Path("out/" + leftover)));
  EXPECT_FALSE(
      fs::exists(Path("out/figures/.trajectory.png.tmp.abcdefghijkl")));
  EXPECT_TRUE(fs::exists(Path("out/metrics.json")));
  EXPECT_TRUE(fs::exists(Path("out/.metrics.json.tmp.123")));
  EXPECT_TRUE(fs::exists(Path("elsewhere/" + leftover)));
}

TEST_F(FolderLockTest, PlainPathsInsideHaveNoLinkOnTheWay) {
  fs::create_directories(Path("out/figures"));
  fs::create_directory_symlink(Path("elsewhere"), Path("out/link"));
  EXPECT_TRUE(IsPlainPathInside(Path("out"), "metrics.json"));
  EXPECT_TRUE(IsPlainPathInside(Path("out"), "figures/trajectory.png"));
  EXPECT_TRUE(IsPlainPathInside(Path("out"), "link"));  // the link itself
  EXPECT_FALSE(IsPlainPathInside(Path("out"), "link/victim.txt"));
  EXPECT_FALSE(IsPlainPathInside(Path("out"), "../elsewhere/victim.txt"));
  EXPECT_FALSE(IsPlainPathInside(Path("out"), Path("elsewhere/victim.txt")));
  EXPECT_FALSE(IsPlainPathInside(Path("out"), ""));
}

}  // namespace
}  // namespace safetrack
