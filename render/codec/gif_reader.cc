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

}  // namespace

// Named, not anonymous: GifFrameStream::State holds these.
namespace gif_reader_internal {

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

}  // namespace gif_reader_internal

namespace {

using gif_reader_internal::GifHandle;
using gif_reader_internal::MemoryReader;
using gif_reader_internal::ReadFromMemory;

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

// The part of an image's rectangle that lies on the canvas.
PixelRect OnCanvas(const GifImageDesc& desc, int width, int height) {
  PixelRect rect{std::max(0, desc.Left), std::max(0, desc.Top),
                 std::min(width, desc.Left + desc.Width) - 1,
                 std::min(height, desc.Top + desc.Height) - 1};
  return rect;
}

}  // namespace

struct GifFrameStream::State {
  std::string bytes;
  std::string source;
  MemoryReader reader;
  GifHandle gif;
  int frame_count = 0;
  ImageRgba canvas;
  ImageRgba before_previous;  // the canvas to restore (DISPOSE_PREVIOUS)
  PixelRect changed;
  PixelRect pending;  // what the last frame's disposal will change
  int pending_disposal = DISPOSAL_UNSPECIFIED;
  GifImageDesc pending_desc{};
  int delay_cs = 0;
  int loop_count = 1;
  bool first = true;
};

GifFrameStream::GifFrameStream(std::string bytes, std::string source)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.bytes = std::move(bytes);
  s.source = std::move(source);
  s.frame_count = CountImages(s.bytes, s.source);
  s.reader = MemoryReader{&s.bytes};
  s.gif = OpenGif(&s.reader, s.source);
  s.canvas = ImageRgba(s.gif->SWidth, s.gif->SHeight);
}

GifFrameStream::~GifFrameStream() = default;

int GifFrameStream::width() const { return state_->canvas.width; }
int GifFrameStream::height() const { return state_->canvas.height; }
int GifFrameStream::frame_count() const { return state_->frame_count; }
const ImageRgba& GifFrameStream::canvas() const { return state_->canvas; }
PixelRect GifFrameStream::changed() const { return state_->changed; }
int GifFrameStream::delay_cs() const { return state_->delay_cs; }
int GifFrameStream::loop_count() const { return state_->loop_count; }

bool GifFrameStream::Next() {
  State& s = *state_;
  GifFileType* gif = s.gif.get();
  // The previous frame's disposal is applied now, so that canvas() shows
  // that frame until this call.
  PixelRect changed = s.pending;
  if (s.pending_disposal == DISPOSE_BACKGROUND) {
    ClearRectangle(s.pending_desc, &s.canvas);
  } else if (s.pending_disposal == DISPOSE_PREVIOUS) {
    s.canvas = s.before_previous;
  }
  s.pending_disposal = DISPOSAL_UNSPECIFIED;
  s.pending = PixelRect();
  const GraphicsControlBlock no_control{DISPOSAL_UNSPECIFIED, false, 0,
                                        NO_TRANSPARENT_COLOR};
  // The first graphic control extension since the last image applies to
  // the next one.
  GraphicsControlBlock control = no_control;
  bool control_seen = false;
  for (;;) {
    const GifRecordType type = NextRecord(gif, s.source);
    if (type == TERMINATE_RECORD_TYPE) return false;
    if (type == EXTENSION_RECORD_TYPE) {
      bool netscape = false;
      ReadExtension(
          gif, s.source, [&](int code, int index, const GifByteType* data) {
            if (code == GRAPHICS_EXT_FUNC_CODE && index == 0 && !control_seen) {
              control_seen = true;
              DGifExtensionToGCB(data[0], data + 1, &control);
            } else if (code == APPLICATION_EXT_FUNC_CODE && index == 0) {
              netscape = data[0] == 11 &&
                         std::memcmp(data + 1, "NETSCAPE2.0", 11) == 0;
            } else if (netscape && index == 1 && data[0] >= 3) {
              const int repeats = data[2] | (data[3] << 8);
              s.loop_count = repeats == 0 ? 0 : repeats + 1;
            }
          });
      continue;
    }
    if (type != IMAGE_DESC_RECORD_TYPE) continue;
    const GifImageDesc desc = ReadImageDesc(gif, s.source);
    const ColorMapObject* map =
        desc.ColorMap != nullptr ? desc.ColorMap : gif->SColorMap;
    if (map == nullptr) {
      throw InputError(s.source + ": GIF without a colour map");
    }
    const std::vector<GifPixelType> raster = ReadRaster(gif, desc, s.source);
    if (control.DisposalMode == DISPOSE_PREVIOUS) s.before_previous = s.canvas;
    DrawImage(desc, raster, *map, control.TransparentColor, &s.canvas);
    const PixelRect drawn = OnCanvas(desc, s.canvas.width, s.canvas.height);
    s.changed = s.first
                    ? PixelRect{0, 0, s.canvas.width - 1, s.canvas.height - 1}
                    : changed.Union(drawn);
    s.first = false;
    s.delay_cs = control.DelayTime;
    if (control.DisposalMode == DISPOSE_BACKGROUND ||
        control.DisposalMode == DISPOSE_PREVIOUS) {
      s.pending_disposal = control.DisposalMode;
      s.pending_desc = desc;
      s.pending = drawn;
    }
    return true;
  }
}

DecodedGif DecodeGif(const std::string& bytes, const std::string& source) {
  // The images are counted without decoding (on opening the stream), so the
  // frames are sized before any is decoded.
  GifFrameStream stream(bytes, source);
  const std::uint64_t frame_bytes =
      4 * static_cast<std::uint64_t>(stream.width()) * stream.height();
  const int images = stream.frame_count();
  if (frame_bytes * static_cast<std::uint64_t>(images) > kMaxDecodedBytes) {
    throw InputError(source + ": " + std::to_string(images) + " frames of " +
                     std::to_string(stream.width()) + " x " +
                     std::to_string(stream.height()) +
                     " pixels would take over 1 GiB decoded (at most " +
                     std::to_string(kMaxDecodedBytes / frame_bytes) +
                     " frames of that size)");
  }
  DecodedGif out;
  out.width = stream.width();
  out.height = stream.height();
  out.image_blocks = images;
  out.frames.reserve(images);
  while (stream.Next()) {
    out.frames.push_back(stream.canvas());
    out.delays_cs.push_back(stream.delay_cs());
  }
  out.loop_count = stream.loop_count();
  return out;
}

DecodedGif ReadGif(const std::string& path) {
  return DecodeGif(ReadFile(path), path);
}

}  // namespace safetrack
