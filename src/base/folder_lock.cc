#include "src/base/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

namespace fs = std::filesystem;

// The holder's "PID command" line, as it wrote it ("" if unreadable).
std::string HolderOf(int fd) {
  char text[128] = {};
  const ssize_t count = ::pread(fd, text, sizeof text - 1, 0);
  if (count <= 0) return "";
  std::string holder(text, static_cast<std::size_t>(count));
  const std::size_t end = holder.find('\n');
  if (end != std::string::npos) holder.resize(end);
  const std::size_t space = holder.find(' ');
  if (space == std::string::npos || space == 0) return "";
  // Only what this class writes: digits, a space, a lower-case command.
  for (std::size_t i = 0; i < holder.size(); ++i) {
    const char c = holder[i];
    const bool ok = i < space ? (c >= '0' && c <= '9')
                              : (c == ' ' || (c >= 'a' && c <= 'z'));
    if (!ok) return "";
  }
  return "safetrack " + holder.substr(space + 1) + " (PID " +
         holder.substr(0, space) + ")";
}

// Whether `path` names the file open as `fd` (not a link to it).
bool SameFile(int fd, const std::string& path) {
  struct stat opened = {};
  struct stat named = {};
  return ::fstat(fd, &opened) == 0 && ::lstat(path.c_str(), &named) == 0 &&
         opened.st_dev == named.st_dev && opened.st_ino == named.st_ino;
}

}  // namespace

FolderLock::FolderLock(const std::string& folder, std::string_view command)
    : path_((fs::path(folder) / kFolderLockName).string()) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) {
    throw InputError(folder + ": cannot create folder: " + error.message());
  }
  // The holder removes the file as it lets go; a lock taken on a file that
  // was removed meanwhile guards nothing, so it is taken again on the file
  // the name now holds.
  for (int attempt = 0; fd_ < 0; ++attempt) {
    const int fd =
        ::open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int reason = errno;
      throw InputError(
          path_ + ": cannot open the folder's lock: " +
          (reason == ELOOP ? "it is a symbolic link" : std::strerror(reason)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const std::string holder = HolderOf(fd);
      ::close(fd);
      throw InputError(folder + ": " +
                       (holder.empty() ? "another process" : holder) +
                       " is writing this folder; wait for it to finish or "
                       "write elsewhere");
    }
    if (SameFile(fd, path_)) {
      fd_ = fd;
    } else {
      ::close(fd);
      if (attempt == 100) {
        throw InputError(path_ +
                         ": cannot take the folder's lock: the file "
                         "keeps being replaced");
      }
    }
  }
  const std::string line =
      std::to_string(::getpid()) + " " + std::string(command) + "\n";
  // The lock is held whether or not the note of who holds it is written.
  if (::ftruncate(fd_, 0) == 0) WriteAll(fd_, line);
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  // Only our own file: the folder may have been replaced under the name
  // (snapshot update swaps it) and hold another writer's lock by now.
  if (SameFile(fd_, path_)) ::unlink(path_.c_str());
  ::close(fd_);
}

void RemoveLeftoverTemporaries(const std::string& folder) {
  std::error_code error;
  fs::recursive_directory_iterator it(folder, error), end;
  for (; !error && it != end; it.increment(error)) {
    const fs::path& path = it->path();
    std::error_code ignored;
    if (IsTemporaryName(path.filename().string()) &&
        !fs::is_directory(fs::symlink_status(path, ignored))) {
      fs::remove(path, ignored);  // a link is removed, not what it names
    }
  }
}

}  // namespace safetrack
