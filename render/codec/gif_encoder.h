// The byte-level half of GIF output. giflib encodes everything into memory
// (the header with the global colour table and the loop extension; each
// frame's graphics control extension, image descriptor and LZW data; the
// trailer), and the bytes go to the file in frame order. Each frame's LZW
// stream starts afresh, so frames are encoded on several threads at once
// and the file is the same bytes whatever the thread count.
#ifndef SAFETRACK_RENDER_CODEC_GIF_ENCODER_H_
#define SAFETRACK_RENDER_CODEC_GIF_ENCODER_H_

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/codec/palette.h"

namespace safetrack {

// One frame: a rectangle of palette indices drawn over what is shown (no
// disposal), `transparent` pixels leaving it as it was.
struct GifImage {
  int left = 0, top = 0, width = 0, height = 0;
  std::vector<std::uint8_t> indices;  // width * height, row by row
  int delay_cs = 0;
};

struct GifStreamOptions {
  int width_px = 0;
  int height_px = 0;
  std::vector<Rgb> palette;  // at most 255 colours; the next index is
                             // transparency
  int loop_count = 0;        // plays this many times; 0 forever
  int threads = 0;           // encoding threads; 0 picks from the cores
  // When set, receives every byte written, in order (complete once Finish
  // returns): for a caller that also needs the file's contents.
  std::string* copy = nullptr;
};

class GifEncoder {
 public:
  // Writes the header to `fd`, which the encoder owns from now on; `path`
  // names the file in errors (InputError).
  GifEncoder(int fd, std::string path, const GifStreamOptions& options);
  ~GifEncoder();  // stops the threads and closes the file

  std::uint8_t transparent_index() const { return transparent_; }

  // Queues a frame: `image`'s contents are taken and it gets a spare
  // buffer back to fill. Rethrows the error of an earlier frame.
  void Add(GifImage* image);
  // Writes every queued frame and the trailer and closes the file.
  void Finish();

 private:
  struct Job;
  struct MemoryGif;

  void WriteHeader(const GifStreamOptions& options);
  void EncodeLoop(std::unique_ptr<MemoryGif> gif);
  void WriteAll(const std::string& bytes);
  // Joins the threads once the queue is empty; `abandon` drops what is
  // queued instead and writes nothing more.
  void Stop(bool abandon);

  int fd_ = -1;
  std::string path_;
  std::string* copy_ = nullptr;
  std::uint8_t transparent_ = 0;
  std::unique_ptr<MemoryGif> header_;  // kept open for the trailer
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::unique_ptr<Job>> spare_;
  std::deque<std::unique_ptr<Job>> queue_;
  // Frames next_write_ ... next_sequence_ - 1 are queued or being encoded.
  long next_sequence_ = 0;  // the next frame Add queues
  long next_write_ = 0;     // the next frame to reach the file
  bool stop_ = false;
  bool abandon_ = false;
  std::exception_ptr error_;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CODEC_GIF_ENCODER_H_
