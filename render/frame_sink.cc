#include "frame_sink.h"

#include <cstdio>
#include <filesystem>

#include "gif_sink.h"
#include "png_io.h"

namespace safetrack {

void PngSequenceSink::Setup(const FrameSetup&) { next_ = 0; }

void PngSequenceSink::AddFrame(const ImageRgba& frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", next_++);
  WritePng((std::filesystem::path(folder_) / name).string(), frame);
}

std::unique_ptr<FrameSink> MakeFrameSink(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension();
  if (extension == ".gif" || extension == ".GIF") {
    return std::make_unique<GifSink>(path);
  }
  return std::make_unique<PngSequenceSink>(path);
}

}  // namespace safetrack
