// Whole-file reads and complete-or-absent writes: a file is written under a
// temporary name in its folder and renamed into place once complete, so no
// reader ever sees a half-written file under its final name.
#ifndef SAFETRACK_SRC_BASE_FILES_H_
#define SAFETRACK_SRC_BASE_FILES_H_

#include <string>
#include <string_view>

namespace safetrack {

// Throws InputError if the file cannot be read or exceeds max_bytes.
std::string ReadFile(const std::string& path,
                     std::size_t max_bytes = std::size_t{1} << 30);

// A file opened for writing under the temporary name a file is written
// under before it is moved into place: a hidden name in the same folder,
// ".NAME.tmp." and random letters, created with O_CREAT | O_EXCL |
// O_NOFOLLOW, so neither a file nor a symbolic link planted there (in a
// shared folder, say) is ever followed or reused. The caller owns fd.
struct TemporaryFile {
  int fd = -1;
  std::string path;
};
// Throws InputError naming `path` when the folder cannot take the file.
TemporaryFile CreateTemporaryFor(const std::string& path);
// Whether a file name is one CreateTemporaryFor makes (for removing the
// leftovers of a process that was killed while writing).
bool IsTemporaryName(const std::string& file_name);

// Whether `relative` names a path inside `root` that no symbolic link
// leads to: relative, without "..", and no folder on the way is a link
// (the last component may be one: removing it removes the link). Only such
// paths are removed on a manifest's word.
bool IsPlainPathInside(const std::string& root, const std::string& relative);

// Writes all of `bytes` to `fd`, resuming after signals; false on an error,
// with errno saying which.
bool WriteAll(int fd, std::string_view bytes);

// Moves a complete temporary file to its final name; on failure removes it
// and throws InputError naming `path`.
void MoveIntoPlace(const std::string& temporary_path, const std::string& path);

// A folder's own name, also for "." or a trailing slash ("out/p/" and
// "out/p" are "p"); the whole path for a root, which has none.
std::string FolderName(const std::string& folder);

// Writes `content` to `path` atomically, creating parent folders; throws
// InputError (naming the path and the system's reason) on failure.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_FILES_H_
