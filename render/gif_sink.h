// Animated GIF output with giflib. One global palette built from preview
// frames (see palette.h) keeps the scene's colours exact; each frame encodes
// only the rectangle that changed since the previous one, with unchanged
// pixels inside it transparent, and identical frames merge into one longer
// frame. Delays are whole centiseconds that add up to the true duration
// (frame i ends at round(100 (i + 1) / fps) cs). Output is deterministic and
// appears under its name only when Finish() succeeds.
#ifndef SAFETRACK_RENDER_GIF_SINK_H_
#define SAFETRACK_RENDER_GIF_SINK_H_

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "frame_sink.h"
#include "palette.h"

namespace safetrack {

class GifSink final : public FrameSink {
 public:
  explicit GifSink(std::string path);
  ~GifSink() override;  // removes the temporary file if not finished

  int PreviewFramesWanted() const override { return 12; }
  void AddPreview(const ImageRgba& frame) override;
  void Setup(const FrameSetup& setup) override;
  void AddFrame(const ImageRgba& frame) override;
  void Finish() override;
  std::vector<std::string> WrittenFiles() const override;

 private:
  struct Pending {
    int left = 0, top = 0, width = 0, height = 0;
    std::vector<std::uint8_t> indices;
    int delay_cs = 0;
  };
  struct Encoder;

  int DelayOfFrame(int frame) const;
  void WritePending();
  void Encode(const Pending& frame);
  void WriterLoop();
  void StopWriter();

  std::string path_;
  std::string temporary_path_;
  FrameSetup setup_;
  std::unique_ptr<Encoder> encoder_;
  ColorHistogram preview_colors_;  // of the previews, until Setup
  std::unique_ptr<PaletteMapper> mapper_;
  std::uint8_t transparent_ = 0;
  ImageRgba previous_frame_;
  std::vector<std::uint8_t> displayed_;  // palette index shown per pixel
  std::vector<std::uint8_t> changed_;    // new index per pixel, scratch
  Pending pending_;
  bool has_pending_ = false;
  // giflib's LZW encoding runs on a writer thread, one frame behind.
  std::thread writer_;
  std::mutex writer_mutex_;
  std::condition_variable writer_changed_;
  Pending job_;  // the frame the writer is encoding
  bool job_ready_ = false;
  bool writer_stop_ = false;
  std::exception_ptr writer_error_;
  int frames_added_ = 0;
  bool finished_ = false;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_GIF_SINK_H_
