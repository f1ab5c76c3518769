#include "src/run/staged_run_folder.h"

#include <filesystem>

#include "src/base/files.h"
#include "src/base/folder_lock.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace fs = std::filesystem;
namespace {

constexpr const char* kStagingName = ".run-staging";

// The staged copy is named as the folder (a root, which has no name of its
// own, gives "run").
std::string StagingName(const std::string& folder) {
  const std::string name = FolderName(folder);
  return fs::path(name).is_absolute() ? "run" : name;
}

}  // namespace

StagedRunFolder::StagedRunFolder(const std::string& folder, bool created)
    : folder_(folder),
      root_((fs::path(folder) / kStagingName).string()),
      path_((fs::path(root_) / StagingName(folder)).string()),
      created_(created) {
  std::error_code error;
  fs::remove_all(root_, error);  // what a killed run left
  fs::create_directories(path_, error);
  if (error) {
    throw InputError(path_ + ": cannot create folder: " + error.message());
  }
}

StagedRunFolder::~StagedRunFolder() {
  std::error_code error;
  fs::remove_all(root_, error);
  if (committed_ || !created_) return;
  for (const fs::directory_entry& entry :
       fs::directory_iterator(folder_, error)) {
    if (entry.path().filename() != kFolderLockName) return;
  }
  if (!error) fs::remove_all(folder_, error);
}

void StagedRunFolder::Commit(const std::vector<std::string>& files) {
  for (const std::string& file : files) {
    const fs::path from = fs::path(path_) / file;
    const fs::path to = fs::path(folder_) / file;
    std::error_code error;
    fs::create_directories(to.parent_path(), error);
    if (!error) fs::rename(from, to, error);
    if (error) {
      throw InputError(to.string() + ": cannot move the run's file into " +
                       "place: " + error.message());
    }
  }
  committed_ = true;
  std::error_code error;
  fs::remove_all(root_, error);
}

}  // namespace safetrack
