#include "src/base/files.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <set>
#include <string>

#include "src/base/input_error.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;

class FilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("safetrack_files_test_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_ / "out");
    fs::create_directories(folder_ / "elsewhere");
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string Path(const std::string& name) const {
    return (folder_ / name).string();
  }
  fs::path folder_;
};

TEST_F(FilesTest, WritesCompleteFilesWithNoTemporaryLeft) {
  WriteFileAtomically(Path("out/a/b/metrics.json"), "{}\n");
  EXPECT_EQ(ReadFile(Path("out/a/b/metrics.json")), "{}\n");
  WriteFileAtomically(Path("out/a/b/metrics.json"), "{\"x\": 1}\n");
  EXPECT_EQ(ReadFile(Path("out/a/b/metrics.json")), "{\"x\": 1}\n");
  for (const auto& entry : fs::directory_iterator(folder_ / "out/a/b")) {
    EXPECT_EQ(entry.path().filename(), "metrics.json");
  }
}

// Temporary names cannot be guessed and are created, never reused: two
// for the same file differ, sit hidden beside it and are recognised as
// temporaries; other names are not.
TEST_F(FilesTest, TemporaryNamesAreFreshAndRecognised) {
  std::set<std::string> names;
  for (int i = 0; i < 20; ++i) {
    const TemporaryFile file = CreateTemporaryFor(Path("out/trajectory.csv"));
    ASSERT_GE(file.fd, 0);
    ::close(file.fd);
    const fs::path path(file.path);
    EXPECT_EQ(path.parent_path(), folder_ / "out");
    EXPECT_EQ(path.filename().string().rfind(".trajectory.csv.tmp.", 0), 0u);
    EXPECT_TRUE(IsTemporaryName(path.filename().string()));
    names.insert(file.path);
  }
  EXPECT_EQ(names.size(), 20u);
  EXPECT_FALSE(IsTemporaryName("trajectory.csv"));
  EXPECT_FALSE(IsTemporaryName(".trajectory.csv.tmp.1234"));  // a pid
  EXPECT_FALSE(IsTemporaryName(".tmp.abcdefghijkl"));
}

// A symbolic link planted where safetrack writes (under the final name, or
// under the name the old predictable scheme used) is not followed: the
// file it points to outside the output folder is left as it was.
TEST_F(FilesTest, PlantedLinksAreNotFollowed) {
  WriteFileAtomically(Path("elsewhere/victim.txt"), "precious\n");
  fs::create_symlink(folder_ / "elsewhere/victim.txt",
                     folder_ / "out/metrics.json");
  fs::create_symlink(
      folder_ / "elsewhere/victim.txt",
      folder_ / "out" / (".scenario.toml.tmp." + std::to_string(::getpid())));
  WriteFileAtomically(Path("out/metrics.json"), "{}\n");
  WriteFileAtomically(Path("out/scenario.toml"), "name = \"x\"\n");
  EXPECT_EQ(ReadFile(Path("elsewhere/victim.txt")), "precious\n");
  EXPECT_FALSE(fs::is_symlink(folder_ / "out/metrics.json"));
  EXPECT_EQ(ReadFile(Path("out/metrics.json")), "{}\n");
  EXPECT_EQ(ReadFile(Path("out/scenario.toml")), "name = \"x\"\n");
}

TEST_F(FilesTest, AFolderThatCannotTakeTheFileNamesThePath) {
  try {
    CreateTemporaryFor(Path("out/no_such_folder/x.txt"));
    ADD_FAILURE() << "created a file in a folder that does not exist";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              Path("out/no_such_folder/x.txt") +
                  ": cannot write: No such file or directory");
  }
}

// A write that fails part way (here the file-size limit, as a full disk
// would) leaves the old file as it was and no temporary beside it.
TEST_F(FilesTest, AFailedOverwriteKeepsTheOldFile) {
  WriteFileAtomically(Path("out/animation.gif"), "the old animation\n");
  struct rlimit saved;
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit limited = saved;
  limited.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  std::string error;
  try {
    WriteFileAtomically(Path("out/animation.gif"), std::string(100000, 'x'));
  } catch (const InputError& e) {
    error = e.what();
  }
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &saved), 0);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(error,
            Path("out/animation.gif") + ": write failed: File too large");
  EXPECT_EQ(ReadFile(Path("out/animation.gif")), "the old animation\n");
  for (const auto& entry : fs::directory_iterator(folder_ / "out")) {
    EXPECT_EQ(entry.path().filename(), "animation.gif");
  }
}

// A rename that fails (the final name is taken by a folder) leaves the
// folder as it was and no temporary file.
TEST_F(FilesTest, AFailedRenameLeavesNoTemporary) {
  fs::create_directories(folder_ / "out/metrics.json");
  WriteFileAtomically(Path("out/metrics.json/inside"), "kept\n");
  EXPECT_THROW(WriteFileAtomically(Path("out/metrics.json"), "{}\n"),
               InputError);
  EXPECT_EQ(ReadFile(Path("out/metrics.json/inside")), "kept\n");
  for (const auto& entry : fs::directory_iterator(folder_ / "out")) {
    EXPECT_EQ(entry.path().filename(), "metrics.json");
  }
}

}  // namespace
}  // namespace safetrack
