// libFuzzer target for the image readers of `safetrack snapshot check`:
// DecodeGif and DecodePng, each given every input. A small file whose
// header promises gigabytes must be refused before they are allocated (the
// fuzzer's RSS limit makes that a finding). Bad input may only throw
// InputError; any other exception, crash, leak, undefined behaviour or hang
// is a finding. What is accepted must be as large as it says.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "render/codec/gif_reader.h"
#include "render/codec/png_io.h"
#include "src/base/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data,
                                      std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const safetrack::DecodedGif gif = safetrack::DecodeGif(bytes, "fuzz.gif");
    if (gif.frames.size() != gif.delays_cs.size()) std::abort();
    for (const safetrack::ImageRgba& frame : gif.frames) {
      if (frame.width != gif.width || frame.height != gif.height ||
          frame.pixels.size() != 4u * frame.width * frame.height) {
        std::abort();
      }
    }
  } catch (const safetrack::InputError&) {
  }
  try {
    const safetrack::ImageRgba image = safetrack::DecodePng(bytes, "fuzz.png");
    if (image.pixels.size() != 4u * image.width * image.height) std::abort();
  } catch (const safetrack::InputError&) {
  }
  return 0;
}
