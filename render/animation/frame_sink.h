// Frame sinks take the frames of an animation one by one and write them,
// without knowing who drew them (matplotlib's movie writers: setup,
// grab_frame, finish). The sink is chosen from the output name: a `.gif`
// file, or a folder for a PNG sequence (frame_0000.png, ...). Output appears
// under its final name only when Finish() succeeds.
#ifndef SAFETRACK_RENDER_ANIMATION_FRAME_SINK_H_
#define SAFETRACK_RENDER_ANIMATION_FRAME_SINK_H_

#include <memory>
#include <string>
#include <vector>

#include "render/canvas/image.h"

namespace safetrack {

struct FrameSetup {
  int width_px = 0;
  int height_px = 0;
  int frame_count = 0;
  double fps = 15.0;
  int loop_count = 0;   // plays this many times; 0 plays forever
  bool dither = false;  // ordered dithering where a sink quantizes colours
  // The colours the scene is drawn with, for sinks that keep them exact.
  std::vector<Color> key_colors;
  // When the data's samples are not evenly spaced in time: the time, in
  // centiseconds from the start, at which each frame ends (FrameEndsCs);
  // empty when they are, and each frame lasts 1 / fps.
  std::vector<int> frame_ends_cs;
};

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Sinks that plan their encoding before the first frame (the GIF
  // palette) are shown this many frames spread over the animation, one by
  // one through AddPreview, before Setup; the images are not kept.
  virtual int PreviewFramesWanted() const { return 0; }
  virtual void AddPreview(const ImageRgba& /*frame*/) {}
  virtual void Setup(const FrameSetup& setup) = 0;
  virtual void AddFrame(const ImageRgba& frame) = 0;
  virtual void Finish() = 0;
  // The files the sink has written under their final names, in order.
  virtual std::vector<std::string> WrittenFiles() const = 0;
};

class PngSequenceSink final : public FrameSink {
 public:
  explicit PngSequenceSink(std::string folder) : folder_(std::move(folder)) {}
  void Setup(const FrameSetup& setup) override;
  void AddFrame(const ImageRgba& frame) override;
  void Finish() override {}
  std::vector<std::string> WrittenFiles() const override { return written_; }

 private:
  std::string folder_;
  std::vector<std::string> written_;
};

// A `.gif` path gives a GifSink (with `gif_copy` receiving its bytes when
// set), anything else a PngSequenceSink folder.
std::unique_ptr<FrameSink> MakeFrameSink(const std::string& path,
                                         std::string* gif_copy = nullptr);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_ANIMATION_FRAME_SINK_H_
