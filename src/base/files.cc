#include "src/base/files.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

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

std::string TemporaryPathFor(const std::string& path) {
  const fs::path target(path);
  return (target.parent_path() / ("." + target.filename().string() + ".tmp." +
                                  std::to_string(::getpid())))
      .string();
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
  const fs::path temporary = TemporaryPathFor(path);
  FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) {
    throw InputError(path + ": cannot write: " + std::strerror(errno));
  }
  const bool written =
      std::fwrite(content.data(), 1, content.size(), file) == content.size();
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    const std::string reason = std::strerror(errno);
    fs::remove(temporary, error);
    throw InputError(path + ": write failed: " + reason);
  }
  MoveIntoPlace(temporary.string(), path);
}

}  // namespace safetrack
