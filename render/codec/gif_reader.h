// Reads an animated GIF back into full frames with giflib's decoder, for
// tests, quality measurements and snapshot comparisons. Frames are
// composited as a viewer shows them (transparency and disposal applied).
#ifndef SAFETRACK_RENDER_CODEC_GIF_READER_H_
#define SAFETRACK_RENDER_CODEC_GIF_READER_H_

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

// Decodes a GIF's bytes; throws InputError naming `source` if they are not a
// GIF, or would decode to more than 1 GiB of frames (counted before any is
// decoded).
DecodedGif DecodeGif(const std::string& bytes, const std::string& source);
// Throws InputError naming `path` if it is not a readable GIF.
DecodedGif ReadGif(const std::string& path);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CODEC_GIF_READER_H_
