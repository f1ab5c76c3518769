#include "render/codec/gif_reader.h"

#include <gif_lib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>

#include "src/base/input_error.h"

namespace safetrack {
namespace {

constexpr long kMaxCanvasPixels = 64L << 20;
// Every frame is held decoded (4 bytes a pixel of the canvas): a small file
// of tiny frames on a vast canvas would otherwise take gigabytes.
constexpr std::uint64_t kMaxDecodedBytes = std::uint64_t{1} << 30;

struct GifCloser {
  void operator()(GifFileType* gif) const {
    int error = 0;
    DGifCloseFile(gif, &error);
  }
};

}  // namespace

DecodedGif ReadGif(const std::string& path) {
  int error = 0;
  std::unique_ptr<GifFileType, GifCloser> gif(
      DGifOpenFileName(path.c_str(), &error));
  if (gif == nullptr) {
    const char* reason = GifErrorString(error);
    throw InputError(path + ": cannot read GIF: " +
                     (reason != nullptr ? reason : "unknown error"));
  }
  if (static_cast<long>(gif->SWidth) * gif->SHeight > kMaxCanvasPixels) {
    throw InputError(path + ": GIF canvas too large");
  }
  if (DGifSlurp(gif.get()) == GIF_ERROR) {
    const char* reason = GifErrorString(gif->Error);
    throw InputError(path + ": corrupt GIF: " +
                     (reason != nullptr ? reason : "unknown error"));
  }
  const std::uint64_t frame_bytes =
      4 * static_cast<std::uint64_t>(gif->SWidth) * gif->SHeight;
  if (frame_bytes * static_cast<std::uint64_t>(gif->ImageCount) >
      kMaxDecodedBytes) {
    throw InputError(path + ": " + std::to_string(gif->ImageCount) +
                     " frames of " + std::to_string(gif->SWidth) + " x " +
                     std::to_string(gif->SHeight) +
                     " pixels would take over 1 GiB decoded (at most " +
                     std::to_string(kMaxDecodedBytes / frame_bytes) +
                     " frames of that size)");
  }
  DecodedGif out;
  out.width = gif->SWidth;
  out.height = gif->SHeight;
  out.image_blocks = gif->ImageCount;
  ImageRgba canvas(out.width, out.height);
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& image = gif->SavedImages[i];
    GraphicsControlBlock control{DISPOSAL_UNSPECIFIED, false, 0,
                                 NO_TRANSPARENT_COLOR};
    DGifSavedExtensionToGCB(gif.get(), i, &control);
    for (int e = 0; e < image.ExtensionBlockCount; ++e) {
      const ExtensionBlock& block = image.ExtensionBlocks[e];
      if (block.Function == APPLICATION_EXT_FUNC_CODE &&
          block.ByteCount == 11 &&
          std::memcmp(block.Bytes, "NETSCAPE2.0", 11) == 0 &&
          e + 1 < image.ExtensionBlockCount &&
          image.ExtensionBlocks[e + 1].ByteCount >= 3) {
        const GifByteType* loop = image.ExtensionBlocks[e + 1].Bytes;
        const int repeats = loop[1] | (loop[2] << 8);
        out.loop_count = repeats == 0 ? 0 : repeats + 1;
      }
    }
    const ColorMapObject* map = image.ImageDesc.ColorMap != nullptr
                                    ? image.ImageDesc.ColorMap
                                    : gif->SColorMap;
    if (map == nullptr) throw InputError(path + ": GIF without a colour map");
    const ImageRgba before =
        control.DisposalMode == DISPOSE_PREVIOUS ? canvas : ImageRgba();
    const GifImageDesc& desc = image.ImageDesc;
    for (int y = 0; y < desc.Height; ++y) {
      const int cy = desc.Top + y;
      if (cy < 0 || cy >= out.height) continue;
      for (int x = 0; x < desc.Width; ++x) {
        const int cx = desc.Left + x;
        if (cx < 0 || cx >= out.width) continue;
        const int index = image.RasterBits[y * desc.Width + x];
        if (index == control.TransparentColor || index >= map->ColorCount) {
          continue;
        }
        std::uint8_t* p = &canvas.pixels[4u * (cy * out.width + cx)];
        p[0] = map->Colors[index].Red;
        p[1] = map->Colors[index].Green;
        p[2] = map->Colors[index].Blue;
        p[3] = 255;
      }
    }
    out.frames.push_back(canvas);
    out.delays_cs.push_back(control.DelayTime);
    if (control.DisposalMode == DISPOSE_BACKGROUND) {
      for (int y = std::max(0, desc.Top);
           y < std::min(out.height, desc.Top + desc.Height); ++y) {
        for (int x = std::max(0, desc.Left);
             x < std::min(out.width, desc.Left + desc.Width); ++x) {
          std::memset(&canvas.pixels[4u * (y * out.width + x)], 0, 4);
        }
      }
    } else if (control.DisposalMode == DISPOSE_PREVIOUS) {
      canvas = before;
    }
  }
  return out;
}

}  // namespace safetrack
