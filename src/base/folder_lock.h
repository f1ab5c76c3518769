// One writer per folder. Every command that writes a folder (run, report,
// render into a run folder or a frames folder, snapshot update, sweep,
// merge) holds the folder's lock while it writes: FOLDER/.lock, locked with
// flock(2) and holding the holder's PID and command. A second writer is
// refused at once, naming the holder, rather than interleaving its files
// with the first one's (which left manifests that described neither run).
// The lock is the kernel's: it goes with the process, however it ends. The
// holder removes the file as it lets go; one left by a killed process means
// nothing by itself and is taken over by the next writer.
#ifndef SAFETRACK_SRC_BASE_FOLDER_LOCK_H_
#define SAFETRACK_SRC_BASE_FOLDER_LOCK_H_

#include <string>
#include <string_view>

namespace safetrack {

inline constexpr const char* kFolderLockName = ".lock";

class FolderLock {
 public:
  // Creates the folder if it does not exist and takes its lock for
  // `command` ("run", "sweep", ...). Throws InputError when another process
  // holds it ("FOLDER: safetrack run (PID 1234) is writing this folder"),
  // or when the lock file cannot be made (a symbolic link there is not
  // followed).
  FolderLock(const std::string& folder, std::string_view command);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

// Removes what writers killed before they finished left in `folder` and
// its sub-folders: files with CreateTemporaryFor's names (src/base/files.h).
// Call it holding the folder's lock, when no other writer can be making
// them. Sub-folders reached through symbolic links are not entered.
void RemoveLeftoverTemporaries(const std::string& folder);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_FOLDER_LOCK_H_
