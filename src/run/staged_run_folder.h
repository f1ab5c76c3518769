// A run folder's files written aside until all of them are done, so that a
// run that fails part way (a full disk, an image too large to draw, Ctrl-C)
// leaves no output and the folder's previous run whole, run.json included.
// The run writes into path(), FOLDER/.run-staging/NAME (named as the folder
// itself, so a report written there names and links the run as it will be
// read), and Commit moves each file into FOLDER. Hidden, the staging folder
// is never taken for a run's file; one a killed run left is removed by the
// next.
#ifndef SAFETRACK_SRC_RUN_STAGED_RUN_FOLDER_H_
#define SAFETRACK_SRC_RUN_STAGED_RUN_FOLDER_H_

#include <string>
#include <vector>

namespace safetrack {

class StagedRunFolder {
 public:
  // Call holding FOLDER's lock (src/base/folder_lock.h); `created` says
  // that FOLDER did not exist before this run (the lock made it).
  StagedRunFolder(const std::string& folder, bool created);
  // Uncommitted: removes the staging folder, and FOLDER when this run
  // created it and it holds nothing else (its lock aside).
  ~StagedRunFolder();
  StagedRunFolder(const StagedRunFolder&) = delete;
  StagedRunFolder& operator=(const StagedRunFolder&) = delete;

  const std::string& path() const { return path_; }
  // Moves `files` (relative to path(), '/'-separated) into FOLDER, each
  // with one rename that replaces what had its name, and removes the
  // staging folder. Throws InputError naming a file that cannot be moved.
  void Commit(const std::vector<std::string>& files);

 private:
  std::string folder_;
  std::string root_;  // FOLDER/.run-staging
  std::string path_;
  bool created_;
  bool committed_ = false;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_RUN_STAGED_RUN_FOLDER_H_
