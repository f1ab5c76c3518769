#include "render/codec/gif_encoder.h"

#include <gif_lib.h>
#include <pthread.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

std::string GifError(int code) {
  const char* text = GifErrorString(code);
  return text != nullptr ? text : "unknown giflib error";
}

int AppendToString(GifFileType* gif, const GifByteType* data, int length) {
  static_cast<std::string*>(gif->UserData)
      ->append(reinterpret_cast<const char*>(data), length);
  return length;
}

}  // namespace

struct GifEncoder::Job {
  GifImage image;
  std::string bytes;
  long sequence = 0;
};

// A giflib encoder whose output goes into `bytes`. It starts with the
// screen descriptor and global colour table, which giflib needs before any
// image; a frame's bytes are what one Encode appends.
struct GifEncoder::MemoryGif {
  GifFileType* gif = nullptr;
  std::string bytes;
  std::string path;

  MemoryGif(std::string path_for_errors, const GifStreamOptions& options)
      : path(std::move(path_for_errors)) {
    int error = 0;
    gif = EGifOpen(&bytes, AppendToString, &error);
    if (gif == nullptr) {
      throw InputError(path + ": cannot write GIF: " + GifError(error));
    }
    EGifSetGifVersion(gif, true);
    int map_size = 2;
    while (map_size < static_cast<int>(options.palette.size()) + 1) {
      map_size *= 2;
    }
    std::vector<GifColorType> colors(map_size, GifColorType{0, 0, 0});
    for (std::size_t i = 0; i < options.palette.size(); ++i) {
      const Rgb color = options.palette[i];
      colors[i] = {static_cast<GifByteType>(color >> 16),
                   static_cast<GifByteType>(color >> 8),
                   static_cast<GifByteType>(color)};
    }
    ColorMapObject* map = GifMakeMapObject(map_size, colors.data());
    const int result =
        EGifPutScreenDesc(gif, options.width_px, options.height_px, 8, 0, map);
    GifFreeMapObject(map);
    Check(result, "screen descriptor");
  }
  ~MemoryGif() {
    if (gif != nullptr) {
      int error = 0;
      EGifCloseFile(gif, &error);
    }
  }

  void Check(int result, const char* what) const {
    if (result != GIF_ERROR) return;
    throw InputError(path + ": cannot write GIF (" + what +
                     "): " + GifError(gif->Error));
  }

  void Encode(const GifImage& image, std::uint8_t transparent) {
    GraphicsControlBlock control;
    control.DisposalMode = DISPOSE_DO_NOT;
    control.UserInputFlag = false;
    control.DelayTime = image.delay_cs;
    control.TransparentColor = transparent;
    GifByteType extension[4];
    const std::size_t length = EGifGCBToExtension(&control, extension);
    Check(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE,
                           static_cast<int>(length), extension),
          "frame delay");
    Check(EGifPutImageDesc(gif, image.left, image.top, image.width,
                           image.height, false, nullptr),
          "image descriptor");
    for (int y = 0; y < image.height; ++y) {
      Check(EGifPutLine(
                gif,
                const_cast<GifByteType*>(
                    &image.indices[static_cast<std::size_t>(y) * image.width]),
                image.width),
            "pixels");
    }
  }

  // The trailer, which giflib writes on closing.
  void Close() {
    int error = 0;
    const int result = EGifCloseFile(gif, &error);
    gif = nullptr;
    if (result == GIF_ERROR) {
      throw InputError(path + ": cannot write GIF: " + GifError(error));
    }
  }
};

GifEncoder::GifEncoder(int fd, std::string path,
                       const GifStreamOptions& options)
    : fd_(fd), path_(std::move(path)), copy_(options.copy) {
  int threads = options.threads > 0
                    ? options.threads
                    : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, 4);
  std::vector<std::unique_ptr<MemoryGif>> encoders;
  try {
    WriteHeader(options);
    for (int i = 0; i < threads; ++i) {
      encoders.push_back(std::make_unique<MemoryGif>(path_, options));
      encoders.back()->bytes.clear();
    }
  } catch (...) {
    ::close(fd_);
    throw;
  }
  // Two frames per thread in flight keep every thread busy while the one
  // whose turn it is writes.
  for (int i = 0; i < 2 * threads + 1; ++i) {
    spare_.push_back(std::make_unique<Job>());
  }
  for (std::unique_ptr<MemoryGif>& encoder : encoders) {
    threads_.emplace_back([this, gif = std::move(encoder)]() mutable {
      EncodeLoop(std::move(gif));
    });
  }
}

void GifEncoder::WriteHeader(const GifStreamOptions& options) {
  transparent_ = static_cast<std::uint8_t>(options.palette.size());
  header_ = std::make_unique<MemoryGif>(path_, options);
  if (options.loop_count != 1) {
    // NETSCAPE2.0 counts repetitions after the first play; 0 is forever.
    const int repeats = options.loop_count == 0 ? 0 : options.loop_count - 1;
    const GifByteType loop[3] = {1, static_cast<GifByteType>(repeats & 0xFF),
                                 static_cast<GifByteType>(repeats >> 8)};
    GifFileType* gif = header_->gif;
    header_->Check(EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE),
                   "loop extension");
    header_->Check(EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0"),
                   "loop extension");
    header_->Check(EGifPutExtensionBlock(gif, 3, loop), "loop extension");
    header_->Check(EGifPutExtensionTrailer(gif), "loop extension");
  }
  WriteAll(header_->bytes);
  header_->bytes.clear();
}

GifEncoder::~GifEncoder() {
  Stop(/*abandon=*/true);
  if (fd_ >= 0) ::close(fd_);
}

void GifEncoder::Add(GifImage* image) {
  std::unique_ptr<Job> job;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return error_ || !spare_.empty(); });
    if (error_) std::rethrow_exception(error_);
    job = std::move(spare_.back());
    spare_.pop_back();
    job->sequence = next_sequence_++;
    std::swap(job->image, *image);
    queue_.push_back(std::move(job));
  }
  changed_.notify_all();
}

// Takes the oldest queued frame, encodes it, waits for its turn and writes
// it; frames are taken in order, so the frame whose turn it is is always
// being encoded or waiting to be written.
void GifEncoder::EncodeLoop(std::unique_ptr<MemoryGif> gif) {
  pthread_setname_np(pthread_self(), "safetrack-gif");
  while (true) {
    std::unique_ptr<Job> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    std::exception_ptr failure;
    try {
      gif->bytes.clear();
      gif->Encode(job->image, transparent_);
      std::swap(job->bytes, gif->bytes);
    } catch (...) {
      failure = std::current_exception();
    }
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock,
                  [&] { return abandon_ || next_write_ == job->sequence; });
    if (failure && !error_) error_ = failure;
    if (!error_ && !abandon_) {
      try {
        WriteAll(job->bytes);
      } catch (...) {
        error_ = std::current_exception();
      }
    }
    ++next_write_;
    spare_.push_back(std::move(job));
    lock.unlock();
    changed_.notify_all();
  }
}

void GifEncoder::WriteAll(const std::string& bytes) {
  if (copy_ != nullptr) copy_->append(bytes);
  if (!safetrack::WriteAll(fd_, bytes)) {
    throw InputError(path_ + ": cannot write: " + std::strerror(errno));
  }
}

void GifEncoder::Stop(bool abandon) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    if (abandon) {
      // Frames not yet taken are dropped and nothing more is written.
      abandon_ = true;
      queue_.clear();
    }
  }
  changed_.notify_all();
  for (std::thread& thread : threads_) thread.join();
  threads_.clear();
}

void GifEncoder::Finish() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock,
                  [this] { return error_ || next_write_ == next_sequence_; });
  }
  Stop(/*abandon=*/false);
  if (error_) std::rethrow_exception(error_);
  header_->Close();
  WriteAll(header_->bytes);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    throw InputError(path_ + ": cannot write: " + std::strerror(errno));
  }
}

}  // namespace safetrack
