// Reads an animated GIF back into full frames with giflib's decoder, for
// tests, quality measurements and snapshot comparisons. Frames are
// composited as a viewer shows them (transparency and disposal applied).
#ifndef SAFETRACK_RENDER_CODEC_GIF_READER_H_
#define SAFETRACK_RENDER_CODEC_GIF_READER_H_

#include <memory>
#include <string>
#include <vector>

#include "render/canvas/image.h"

namespace safetrack {

struct DecodedGif {
  int width = 0;
  int height = 0;
  std::vector<ImageRgba> frames;
  std::vector<int> delays_cs;
  int loop_count = 1;  // plays this many times; 0 forever (NETSCAPE2.0)
  int image_blocks = 0;
};

// Decodes a GIF one frame at a time into a single canvas, for comparisons
// that must not hold every frame: its memory is one canvas (and, for a
// frame disposed to the previous one, a second) whatever the length.
// Throws InputError naming `source` when the bytes are not a GIF or break
// off; the images are counted on opening, without decoding them.
class GifFrameStream {
 public:
  GifFrameStream(std::string bytes, std::string source);
  ~GifFrameStream();
  GifFrameStream(const GifFrameStream&) = delete;
  GifFrameStream& operator=(const GifFrameStream&) = delete;

  int width() const;
  int height() const;
  int frame_count() const;
  // Decodes the next frame into canvas(); false after the last.
  bool Next();
  // The frame as a viewer shows it (transparency and disposal applied).
  const ImageRgba& canvas() const;
  // Where canvas() may differ from the frame before it: the whole canvas
  // for the first frame; the image's own rectangle and what the previous
  // frame's disposal cleared or restored for the others.
  PixelRect changed() const;
  int delay_cs() const;
  // Known once the NETSCAPE2.0 block has been read (it comes first in
  // every GIF seen): plays this many times; 0 forever.
  int loop_count() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Decodes a GIF's bytes; throws InputError naming `source` if they are not a
// GIF, or would decode to more than 1 GiB of frames (counted before any is
// decoded).
DecodedGif DecodeGif(const std::string& bytes, const std::string& source);
// Throws InputError naming `path` if it is not a readable GIF.
DecodedGif ReadGif(const std::string& path);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CODEC_GIF_READER_H_
