#include "render/codec/png_io.h"

#include <png.h>

#include <cstring>
#include <vector>

#include "src/base/files.h"
#include "src/base/input_error.h"
#include "src/base/interrupt.h"
#include "src/scenario/render_settings.h"

namespace safetrack {
namespace {

// The largest image safetrack draws (kMaxImageSide) on each side: a 50 KB
// PNG can declare 16384 x 16384, a gigabyte once decoded.
constexpr int kMaxSide = kMaxImageSide;

void AppendToString(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

struct ReadCursor {
  const std::string* bytes;
  std::size_t offset;
};

void ReadFromString(png_structp png, png_bytep data, png_size_t length) {
  auto* cursor = static_cast<ReadCursor*>(png_get_io_ptr(png));
  if (cursor->offset + length > cursor->bytes->size()) {
    png_error(png, "unexpected end of file");
  }
  std::memcpy(data, cursor->bytes->data() + cursor->offset, length);
  cursor->offset += length;
}

// libpng reports errors by longjmp; throwing C++ exceptions through it is
// not safe, so errors are caught with setjmp below and the message is kept
// for the exception thrown there.
void SilentWarning(png_structp, png_const_charp) {}

void RecordError(png_structp png, png_const_charp message) {
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  if (text != nullptr) *text = message;
  png_longjmp(png, 1);
}

}  // namespace

std::string EncodePng(const ImageRgba& image) {
  struct WriteStructs {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~WriteStructs() { png_destroy_write_struct(&png, &info); }
  } structs;
  std::string out;
  structs.png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_structp png = structs.png;
  structs.info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || structs.info == nullptr) {
    throw std::runtime_error("libpng: out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    throw std::runtime_error("libpng: encoding failed");
  }
  png_set_write_fn(png, &out, AppendToString, nullptr);
  png_set_IHDR(png, structs.info, image.width, image.height, 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, 6);
  png_write_info(png, structs.info);
  // Row by row, so that Ctrl-C stops a large figure (a 1200 dpi page is
  // some 40 million pixels) within a fraction of a second.
  for (int y = 0; y < image.height; ++y) {
    if (y % 256 == 0) ThrowIfInterrupted();
    png_write_row(png, &image.pixels[4u * y * image.width]);
  }
  png_write_end(png, nullptr);
  return out;
}

void WritePng(const std::string& path, const ImageRgba& image) {
  WriteFileAtomically(path, EncodePng(image));
}

ImageRgba DecodePng(const std::string& bytes, const std::string& source) {
  if (bytes.size() < 8 ||
      png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0) {
    throw InputError(source + ": not a PNG file");
  }
  std::string libpng_message;
  png_structp png = png_create_read_struct(
      PNG_LIBPNG_VER_STRING, &libpng_message, RecordError, SilentWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error("libpng: out of memory");
  }
  ImageRgba image;
  std::vector<png_bytep> rows;
  ReadCursor cursor{&bytes, 0};
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(source + ": corrupt, truncated or too large PNG (" +
                     libpng_message + "; at most " + std::to_string(kMaxSide) +
                     " x " + std::to_string(kMaxSide) + " pixels)");
  }
  png_set_read_fn(png, &cursor, ReadFromString);
  png_set_user_limits(png, kMaxSide, kMaxSide);
  png_read_info(png, info);
  // Normalize every PNG flavour to 8-bit RGBA.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  image = ImageRgba(static_cast<int>(png_get_image_width(png, info)),
                    static_cast<int>(png_get_image_height(png, info)));
  rows.resize(image.height);
  for (int y = 0; y < image.height; ++y) {
    rows[y] = &image.pixels[4u * y * image.width];
  }
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

ImageRgba ReadPng(const std::string& path) {
  return DecodePng(ReadFile(path, std::size_t{1} << 30), path);
}

}  // namespace safetrack
