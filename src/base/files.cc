#include "src/base/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "src/base/input_error.h"

namespace safetrack {
namespace fs = std::filesystem;

std::string ReadFile(const std::string& path, std::size_t max_bytes) {
  std::error_code error;
  if (fs::is_directory(path, error)) {
    throw InputError(path + ": is a folder, expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path +
                     ": cannot open for reading: " + std::strerror(errno));
  }
  const auto size = fs::file_size(path, error);
  if (!error && size > max_bytes) {
    throw InputError(path + ": file is " + std::to_string(size) +
                     " bytes, more than the limit of " +
                     std::to_string(max_bytes));
  }
  // Read in bounded chunks: a device or pipe (/dev/zero) has no size to
  // check up front and may never end.
  std::string content;
  if (!error) content.reserve(size);
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    const auto count = static_cast<std::size_t>(in.gcount());
    if (content.size() + count > max_bytes) {
      throw InputError(path + ": more than the limit of " +
                       std::to_string(max_bytes) + " bytes");
    }
    content.append(chunk, count);
  }
  if (in.bad()) throw InputError(path + ": read failed");
  return content;
}

namespace {

constexpr char kTemporaryInfix[] = ".tmp.";
constexpr char kTemporaryAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
constexpr int kTemporaryLetters = 12;

}  // namespace

TemporaryFile CreateTemporaryFor(const std::string& path) {
  const fs::path target(path);
  std::random_device entropy;  // /dev/urandom: names no one can predict
  std::uniform_int_distribution<int> letter(0, sizeof kTemporaryAlphabet - 2);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = "." + target.filename().string() + kTemporaryInfix;
    for (int i = 0; i < kTemporaryLetters; ++i)
      name += kTemporaryAlphabet[letter(entropy)];
    TemporaryFile file;
    file.path = (target.parent_path() / name).string();
    // With the usual 0666 & ~umask permissions, as other output files.
    file.fd =
        ::open(file.path.c_str(),
               O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (file.fd >= 0) return file;
    if (errno != EEXIST) {
      throw InputError(path + ": cannot write: " + std::strerror(errno));
    }
  }
  throw InputError(path + ": cannot write: no free temporary name");
}

bool IsTemporaryName(const std::string& file_name) {
  const std::size_t infix = file_name.rfind(kTemporaryInfix);
  if (file_name.empty() || file_name[0] != '.' || infix == std::string::npos ||
      infix == 0) {
    return false;
  }
  const std::string letters =
      file_name.substr(infix + sizeof kTemporaryInfix - 1);
  return letters.size() == kTemporaryLetters &&
         letters.find_first_not_of(kTemporaryAlphabet) == std::string::npos;
}

bool IsPlainPathInside(const std::string& root, const std::string& relative) {
  const std::filesystem::path path(relative);
  if (path.empty() || path.is_absolute()) return false;
  std::filesystem::path at(root);
  for (auto part = path.begin(); part != path.end(); ++part) {
    if (*part == ".." || *part == ".") return false;
    at /= *part;
    if (std::next(part) == path.end()) break;
    std::error_code error;
    if (!std::filesystem::is_directory(
            std::filesystem::symlink_status(at, error))) {
      return false;  // a link, a file or nothing: not a folder on the way
    }
  }
  return true;
}

bool WriteAll(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t count = ::write(fd, bytes.data(), bytes.size());
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(count));
  }
  return true;
}

void MoveIntoPlace(const std::string& temporary_path, const std::string& path) {
  std::error_code error;
  fs::rename(temporary_path, path, error);
  if (error) {
    const std::string reason = error.message();
    fs::remove(temporary_path, error);
    throw InputError(path + ": cannot move into place: " + reason);
  }
}

void WriteFileAtomically(const std::string& path, const std::string& content) {
  const fs::path target(path);
  std::error_code error;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), error);
    if (error) {
      throw InputError(target.parent_path().string() +
                       ": cannot create folder: " + error.message());
    }
  }
  const TemporaryFile temporary = CreateTemporaryFor(path);
  const bool written = WriteAll(temporary.fd, content);
  const std::string reason = std::strerror(errno);
  const bool closed = ::close(temporary.fd) == 0;
  if (!written || !closed) {
    fs::remove(temporary.path, error);
    throw InputError(
        path + ": write failed: " + (written ? std::strerror(errno) : reason));
  }
  MoveIntoPlace(temporary.path, path);
}

std::string FolderName(const std::string& folder) {
  std::filesystem::path path =
      std::filesystem::absolute(folder).lexically_normal();
  if (!path.has_filename()) path = path.parent_path();
  const std::string name = path.filename().string();
  return name.empty() ? path.string() : name;
}

}  // namespace safetrack
