#include "render/animation/frame_sink.h"

#include <cstdio>
#include <filesystem>

#include "render/animation/gif_sink.h"
#include "render/codec/png_io.h"

namespace safetrack {

void PngSequenceSink::Setup(const FrameSetup&) { written_.clear(); }

void PngSequenceSink::AddFrame(const ImageRgba& frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04zu.png", written_.size());
  const std::string path = (std::filesystem::path(folder_) / name).string();
  WritePng(path, frame);
  written_.push_back(path);
}

std::unique_ptr<FrameSink> MakeFrameSink(const std::string& path,
                                         std::string* gif_copy) {
  const std::string extension = std::filesystem::path(path).extension();
  if (extension == ".gif" || extension == ".GIF") {
    return std::make_unique<GifSink>(path, gif_copy);
  }
  return std::make_unique<PngSequenceSink>(path);
}

}  // namespace safetrack
