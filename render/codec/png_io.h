// PNG encoding and decoding with libpng, for frame sinks, single frames and
// image comparisons. Encoding is deterministic: the same image gives the
// same bytes.
#ifndef SAFETRACK_RENDER_CODEC_PNG_IO_H_
#define SAFETRACK_RENDER_CODEC_PNG_IO_H_

#include <string>

#include "render/canvas/image.h"

namespace safetrack {

// The PNG file's bytes (RGBA, 8 bits per channel).
std::string EncodePng(const ImageRgba& image);
// Writes atomically; throws InputError naming the path on failure.
void WritePng(const std::string& path, const ImageRgba& image);
// Decodes any PNG libpng reads into RGBA; throws InputError naming `source`
// if the bytes are not a valid PNG.
ImageRgba DecodePng(const std::string& bytes, const std::string& source);
ImageRgba ReadPng(const std::string& path);

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_CODEC_PNG_IO_H_
