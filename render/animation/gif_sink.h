// Animated GIF output with giflib. One global palette built from preview
// frames (see palette.h) keeps the scene's colours exact; each frame encodes
// only the rectangle that changed since the previous one, with unchanged
// pixels inside it transparent, and identical frames merge into one longer
// frame. Delays are whole centiseconds that add up to the true duration
// (frame i ends at round(100 (i + 1) / fps) cs, or where the setup's
// frame_ends_cs says for samples unevenly spaced in time). Output is
// deterministic and appears under its name only when Finish() succeeds.
#ifndef SAFETRACK_RENDER_ANIMATION_GIF_SINK_H_
#define SAFETRACK_RENDER_ANIMATION_GIF_SINK_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/animation/frame_sink.h"
#include "render/codec/gif_encoder.h"
#include "render/codec/palette.h"

namespace safetrack {

class GifSink final : public FrameSink {
 public:
  // `copy`, when set, receives the GIF's bytes (complete after Finish).
  explicit GifSink(std::string path, std::string* copy = nullptr);
  ~GifSink() override;  // removes the temporary file if not finished

  int PreviewFramesWanted() const override { return 12; }
  void AddPreview(const ImageRgba& frame) override;
  void Setup(const FrameSetup& setup) override;
  void AddFrame(const ImageRgba& frame) override;
  void Finish() override;
  std::vector<std::string> WrittenFiles() const override;

 private:
  int DelayOfFrame(int frame) const;
  // The rectangle of `frame` that differs from the previous frame; false
  // when none does.
  bool ChangedRect(const ImageRgba& frame, PixelRect* rect) const;
  // Quantizes `rect` into changed_ (the palette index of each pixel whose
  // shown index changes, transparent elsewhere), updates previous_frame_
  // and returns the bounds of the changed pixels; false when there are none.
  bool QuantizeRect(const ImageRgba& frame, bool first, const PixelRect& rect,
                    PixelRect* changed);
  // Makes pending_ the frame image of the changed pixels and updates
  // displayed_.
  void FillPending(const PixelRect& rect, const PixelRect& changed, int delay);
  void WritePending();

  std::string path_;
  std::string temporary_path_;
  std::string* copy_ = nullptr;
  FrameSetup setup_;
  std::unique_ptr<GifEncoder> encoder_;
  ColorHistogram preview_colors_;  // of the previews, until Setup
  std::unique_ptr<PaletteMapper> mapper_;
  std::uint8_t transparent_ = 0;
  ImageRgba previous_frame_;
  std::vector<std::uint8_t> displayed_;  // palette index shown per pixel
  std::vector<std::uint8_t> changed_;    // new index per pixel, scratch
  // The last frame, written when the next one differs (its delay grows
  // while frames repeat it).
  GifImage pending_;
  bool has_pending_ = false;
  int frames_added_ = 0;
  bool finished_ = false;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_ANIMATION_GIF_SINK_H_
