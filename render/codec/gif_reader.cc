#include "render/codec/gif_reader.h"

#include <gif_lib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "src/base/files.h"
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
using GifHandle = std::unique_ptr<GifFileType, GifCloser>;

struct MemoryReader {
  const std::string* bytes = nullptr;
  std::size_t offset = 0;
};

int ReadFromMemory(GifFileType* gif, GifByteType* out, int length) {
  auto* reader = static_cast<MemoryReader*>(gif->UserData);
  const std::size_t n = std::min(static_cast<std::size_t>(std::max(length, 0)),
                                 reader->bytes->size() - reader->offset);
  std::memcpy(out, reader->bytes->data() + reader->offset, n);
  reader->offset += n;
  return static_cast<int>(n);
}

// giflib's words for an error code.
std::string GifReason(int error) {
  const char* reason = GifErrorString(error);
  return reason != nullptr ? reason : "unknown error";
}

[[noreturn]] void FailCorrupt(const std::string& source, int error) {
  throw InputError(source + ": corrupt GIF: " + GifReason(error));
}

GifHandle OpenGif(MemoryReader* reader, const std::string& source) {
  int error = 0;
  GifHandle gif(DGifOpen(reader, ReadFromMemory, &error));
  if (gif == nullptr) {
    throw InputError(source + ": cannot read GIF: " + GifReason(error));
  }
  if (static_cast<long>(gif->SWidth) * gif->SHeight > kMaxCanvasPixels) {
    throw InputError(source + ": GIF canvas too large");
  }
  return gif;
}

// Reads the next record's type; a file that ends first is corrupt.
GifRecordType NextRecord(GifFileType* gif, const std::string& source) {
  GifRecordType type = UNDEFINED_RECORD_TYPE;
  if (DGifGetRecordType(gif, &type) == GIF_ERROR) {
    FailCorrupt(source, gif->Error);
  }
  return type;
}

// Reads an image's descriptor, refusing one larger than a canvas may be
// (its raster is held while it is decoded).
const GifImageDesc& ReadImageDesc(GifFileType* gif, const std::string& source) {
  if (DGifGetImageDesc(gif) == GIF_ERROR) FailCorrupt(source, gif->Error);
  if (static_cast<long>(gif->Image.Width) * gif->Image.Height >
      kMaxCanvasPixels) {
    throw InputError(source + ": GIF image too large");
  }
  return gif->Image;
}

// Calls `block` with each data block of an extension: the first, then its
// continuations.
void ReadExtension(GifFileType* gif, const std::string& source,
                   const std::function<void(int code, int index,
                                            const GifByteType* data)>& block) {
  int code = 0;
  GifByteType* data = nullptr;
  if (DGifGetExtension(gif, &code, &data) == GIF_ERROR) {
    FailCorrupt(source, gif->Error);
  }
  for (int index = 0; data != nullptr; ++index) {
    block(code, index, data);
    if (DGifGetExtensionNext(gif, &data) == GIF_ERROR) {
      FailCorrupt(source, gif->Error);
    }
  }
}

// The number of images, without decoding them: the decoded frames are
// sized before any is decoded.
int CountImages(const std::string& bytes, const std::string& source) {
  MemoryReader reader{&bytes};
  const GifHandle gif = OpenGif(&reader, source);
  int images = 0;
  for (;;) {
    const GifRecordType type = NextRecord(gif.get(), source);
    if (type == TERMINATE_RECORD_TYPE) return images;
    if (type == IMAGE_DESC_RECORD_TYPE) {
      ReadImageDesc(gif.get(), source);
      int code_size = 0;
      GifByteType* block = nullptr;
      if (DGifGetCode(gif.get(), &code_size, &block) == GIF_ERROR) {
        FailCorrupt(source, gif->Error);
      }
      while (block != nullptr) {
        if (DGifGetCodeNext(gif.get(), &block) == GIF_ERROR) {
          FailCorrupt(source, gif->Error);
        }
      }
      ++images;
    } else if (type == EXTENSION_RECORD_TYPE) {
      ReadExtension(gif.get(), source, [](int, int, const GifByteType*) {});
    }
  }
}

// The image's colour indices, row by row (interlaced images in their four
// passes).
std::vector<GifPixelType> ReadRaster(GifFileType* gif, const GifImageDesc& desc,
                                     const std::string& source) {
  std::vector<GifPixelType> raster(static_cast<std::size_t>(desc.Width) *
                                   desc.Height);
  if (raster.empty()) return raster;
  if (!desc.Interlace) {
    if (DGifGetLine(gif, raster.data(), static_cast<int>(raster.size())) ==
        GIF_ERROR) {
      FailCorrupt(source, gif->Error);
    }
    return raster;
  }
  constexpr int kOffsets[] = {0, 4, 2, 1};
  constexpr int kJumps[] = {8, 8, 4, 2};
  for (int pass = 0; pass < 4; ++pass) {
    for (int y = kOffsets[pass]; y < desc.Height; y += kJumps[pass]) {
      if (DGifGetLine(gif, &raster[static_cast<std::size_t>(y) * desc.Width],
                      desc.Width) == GIF_ERROR) {
        FailCorrupt(source, gif->Error);
      }
    }
  }
  return raster;
}

void DrawImage(const GifImageDesc& desc,
               const std::vector<GifPixelType>& raster,
               const ColorMapObject& map, int transparent, ImageRgba* canvas) {
  for (int y = 0; y < desc.Height; ++y) {
    const int cy = desc.Top + y;
    if (cy < 0 || cy >= canvas->height) continue;
    for (int x = 0; x < desc.Width; ++x) {
      const int cx = desc.Left + x;
      if (cx < 0 || cx >= canvas->width) continue;
      const int index = raster[static_cast<std::size_t>(y) * desc.Width + x];
      if (index == transparent || index >= map.ColorCount) continue;
      std::uint8_t* p =
          &canvas->pixels[4 *
                          (static_cast<std::size_t>(cy) * canvas->width + cx)];
      p[0] = map.Colors[index].Red;
      p[1] = map.Colors[index].Green;
      p[2] = map.Colors[index].Blue;
      p[3] = 255;
    }
  }
}

void ClearRectangle(const GifImageDesc& desc, ImageRgba* canvas) {
  for (int y = std::max(0, desc.Top);
       y < std::min(canvas->height, desc.Top + desc.Height); ++y) {
    for (int x = std::max(0, desc.Left);
         x < std::min(canvas->width, desc.Left + desc.Width); ++x) {
      std::memset(
          &canvas
               ->pixels[4 * (static_cast<std::size_t>(y) * canvas->width + x)],
          0, 4);
    }
  }
}

}  // namespace

DecodedGif DecodeGif(const std::string& bytes, const std::string& source) {
  // First the images are counted without decoding, so the frames are sized
  // before any is decoded; then each is decoded in turn, never holding more
  // than its own raster besides the frames.
  const int images = CountImages(bytes, source);
  MemoryReader reader{&bytes};
  const GifHandle gif = OpenGif(&reader, source);
  const std::uint64_t frame_bytes =
      4 * static_cast<std::uint64_t>(gif->SWidth) * gif->SHeight;
  if (frame_bytes * static_cast<std::uint64_t>(images) > kMaxDecodedBytes) {
    throw InputError(source + ": " + std::to_string(images) + " frames of " +
                     std::to_string(gif->SWidth) + " x " +
                     std::to_string(gif->SHeight) +
                     " pixels would take over 1 GiB decoded (at most " +
                     std::to_string(kMaxDecodedBytes / frame_bytes) +
                     " frames of that size)");
  }
  DecodedGif out;
  out.width = gif->SWidth;
  out.height = gif->SHeight;
  out.image_blocks = images;
  out.frames.reserve(images);
  ImageRgba canvas(out.width, out.height);
  const GraphicsControlBlock no_control{DISPOSAL_UNSPECIFIED, false, 0,
                                        NO_TRANSPARENT_COLOR};
  // The first graphic control extension since the last image applies to
  // the next one.
  GraphicsControlBlock control = no_control;
  bool control_seen = false;
  for (;;) {
    const GifRecordType type = NextRecord(gif.get(), source);
    if (type == TERMINATE_RECORD_TYPE) break;
    if (type == EXTENSION_RECORD_TYPE) {
      bool netscape = false;
      ReadExtension(
          gif.get(), source, [&](int code, int index, const GifByteType* data) {
            if (code == GRAPHICS_EXT_FUNC_CODE && index == 0 && !control_seen) {
              control_seen = true;
              DGifExtensionToGCB(data[0], data + 1, &control);
            } else if (code == APPLICATION_EXT_FUNC_CODE && index == 0) {
              netscape = data[0] == 11 &&
                         std::memcmp(data + 1, "NETSCAPE2.0", 11) == 0;
            } else if (netscape && index == 1 && data[0] >= 3) {
              const int repeats = data[2] | (data[3] << 8);
              out.loop_count = repeats == 0 ? 0 : repeats + 1;
            }
          });
      continue;
    }
    if (type != IMAGE_DESC_RECORD_TYPE) continue;
    const GifImageDesc desc = ReadImageDesc(gif.get(), source);
    const ColorMapObject* map =
        desc.ColorMap != nullptr ? desc.ColorMap : gif->SColorMap;
    if (map == nullptr) {
      throw InputError(source + ": GIF without a colour map");
    }
    const std::vector<GifPixelType> raster =
        ReadRaster(gif.get(), desc, source);
    const ImageRgba before =
        control.DisposalMode == DISPOSE_PREVIOUS ? canvas : ImageRgba();
    DrawImage(desc, raster, *map, control.TransparentColor, &canvas);
    out.frames.push_back(canvas);
    out.delays_cs.push_back(control.DelayTime);
    if (control.DisposalMode == DISPOSE_BACKGROUND) {
      ClearRectangle(desc, &canvas);
    } else if (control.DisposalMode == DISPOSE_PREVIOUS) {
      canvas = before;
    }
    control = no_control;
    control_seen = false;
  }
  return out;
}

DecodedGif ReadGif(const std::string& path) {
  return DecodeGif(ReadFile(path), path);
}

}  // namespace safetrack
