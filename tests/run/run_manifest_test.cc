#include "src/run/run_manifest.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;

class RunFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("run_manifest_test_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  void Write(const std::string& relative, const std::string& content) {
    WriteFileAtomically((folder_ / relative).string(), content);
  }
  std::string folder() const { return folder_.string(); }
  fs::path folder_;
};

TEST(Sha256Test, KnownDigests) {
  EXPECT_EQ(Sha256Hex(""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(RunManifestTest, FormatsAndParsesBack) {
  RunManifest m;
  m.safetrack_version = "0.1.0";
  m.command = {"safetrack", "run", "--seed", "3"};
  m.scenario = "pr3";
  m.controller = "cec";
  m.seed = 3;
  m.scenario_sha256 = Sha256Hex("x");
  m.files = {{"a.csv", 12, Sha256Hex("a")}, {"figures/b.png", 7, "00"}};
  const RunManifest back = ParseRunManifest(FormatRunManifest(m), "run.json");
  EXPECT_EQ(back.command, m.command);
  EXPECT_EQ(back.seed, 3u);
  ASSERT_EQ(back.files.size(), 2u);
  EXPECT_EQ(back.files[1].path, "figures/b.png");
  EXPECT_EQ(back.files[1].bytes, 7u);
}

TEST(RunManifestTest, RefusesPathsOutsideTheFolderAndOtherFormats) {
  const std::string good = FormatRunManifest({});
  std::string escaping = good;
  escaping.replace(escaping.find("\"files\": []"), 11,
                   "\"files\": [{\"path\": \"../x\", \"bytes\": 1, "
                   "\"sha256\": \"00\"}]");
  EXPECT_THROW(ParseRunManifest(escaping, "run.json"), InputError);
  EXPECT_THROW(ParseRunManifest("{\"format\": \"other\"}", "run.json"),
               InputError);
  EXPECT_THROW(ParseRunManifest("{", "run.json"), InputError);
}

TEST(RunManifestTest, RefusesCountsThatAreNotUnsignedIntegers) {
  RunManifest m;
  m.seed = 3;
  m.files = {{"a.csv", 12, Sha256Hex("a")}};
  const std::string good = FormatRunManifest(m);
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"\"seed\": 3", "\"seed\": 2e106"},
        {"\"seed\": 3", "\"seed\": -3"},
        {"\"bytes\": 12", "\"bytes\": 1.5"}}) {
    std::string changed = good;
    ASSERT_NE(changed.find(from), std::string::npos) << from;
    changed.replace(changed.find(from), from.size(), to);
    EXPECT_THROW(ParseRunManifest(changed, "run.json"), InputError) << to;
  }
}

TEST_F(RunFolderTest, ManifestIsRemovedAtTheStartAndWrittenLast) {
  Write("trajectory.csv", "step\n0\n");
  Write("frames/frame_0000.png", "png");
  Write("notes.txt", "the user's own file");
  EXPECT_TRUE(BeginRunFolder(folder()).empty());
  FinishRunFolder(folder(), {}, {"trajectory.csv", "frames/frame_0000.png"},
                  {});
  RunManifest manifest;
  ASSERT_TRUE(ReadRunManifest(folder(), &manifest));
  ASSERT_EQ(manifest.files.size(), 2u);
  EXPECT_EQ(manifest.files[0].path, "frames/frame_0000.png");  // sorted
  EXPECT_EQ(manifest.files[1].bytes, 7u);
  EXPECT_EQ(manifest.files[1].sha256, Sha256Hex("step\n0\n"));
  EXPECT_TRUE(VerifyRunFolder(folder(), manifest).empty());

  // A new run: the manifest goes first; the previous run's files that the
  // new one does not write go at the end, the user's file stays.
  const std::vector<std::string> previous = BeginRunFolder(folder());
  EXPECT_FALSE(fs::exists(folder_ / kRunManifestName));
  EXPECT_EQ(previous.size(), 2u);
  Write("trajectory.csv", "step\n0\n1\n");
  FinishRunFolder(folder(), previous, {"trajectory.csv"}, {});
  EXPECT_FALSE(fs::exists(folder_ / "frames"));
  EXPECT_TRUE(fs::exists(folder_ / "notes.txt"));
  ASSERT_TRUE(ReadRunManifest(folder(), &manifest));
  EXPECT_EQ(manifest.files.size(), 1u);
}

TEST_F(RunFolderTest, VerifyFindsTruncatedChangedAndMissingFiles) {
  Write("trajectory.csv", "step,t\n0,0\n1,0.5\n");
  Write("metrics.json", "{}\n");
  Write("animation.gif", "GIF89a");
  FinishRunFolder(folder(), {},
                  {"trajectory.csv", "metrics.json", "animation.gif"}, {});
  RunManifest manifest;
  ASSERT_TRUE(ReadRunManifest(folder(), &manifest));
  fs::resize_file(folder_ / "trajectory.csv", 9);
  Write("metrics.json", "{]\n");
  fs::remove(folder_ / "animation.gif");
  const std::vector<std::string> problems = VerifyRunFolder(folder(), manifest);
  ASSERT_EQ(problems.size(), 3u);
  // In the manifest's (path) order.
  EXPECT_EQ(problems[0], "animation.gif: missing");
  EXPECT_EQ(problems[1], "metrics.json: contents differ from the manifest");
  EXPECT_EQ(problems[2], "trajectory.csv: 9 bytes, the manifest says 17");
}

}  // namespace
}  // namespace safetrack
