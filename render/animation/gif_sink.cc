#include "render/animation/gif_sink.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <utility>

#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

constexpr int kMaxPaletteColors = 255;  // one more entry is transparency

std::uint32_t PixelAt(const ImageRgba& image, std::size_t index) {
  std::uint32_t value;
  std::memcpy(&value, &image.pixels[4 * index], 4);
  return value;
}

// Ordered dithering: a 4x4 Bayer threshold, the same for a pixel in every
// frame, so unchanged pixels keep their index and stay transparent.
constexpr int kBayer4[4][4] = {
    {0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
constexpr double kDitherSpread = 10.0;  // on the 0-255 scale

Rgb DitheredColor(const std::uint8_t* rgba, int x, int y) {
  const double offset = (kBayer4[y & 3][x & 3] - 7.5) / 16.0 * kDitherSpread;
  auto channel = [offset](std::uint8_t value) {
    return static_cast<std::uint8_t>(
        std::clamp(std::lround(value + offset), 0L, 255L));
  };
  return PackRgb(channel(rgba[0]), channel(rgba[1]), channel(rgba[2]));
}

}  // namespace

GifSink::GifSink(std::string path, std::string* copy)
    : path_(std::move(path)), copy_(copy) {}

GifSink::~GifSink() {
  if (!finished_ && encoder_ != nullptr) {
    encoder_.reset();
    std::remove(temporary_path_.c_str());
  }
}

int GifSink::DelayOfFrame(int frame) const {
  if (!setup_.frame_ends_cs.empty()) {
    return setup_.frame_ends_cs[frame] -
           (frame > 0 ? setup_.frame_ends_cs[frame - 1] : 0);
  }
  return static_cast<int>(std::lround(100.0 * (frame + 1) / setup_.fps) -
                          std::lround(100.0 * frame / setup_.fps));
}

void GifSink::AddPreview(const ImageRgba& frame) { preview_colors_.Add(frame); }

void GifSink::Setup(const FrameSetup& setup) {
  setup_.width_px = setup.width_px;
  setup_.height_px = setup.height_px;
  setup_.frame_count = setup.frame_count;
  setup_.fps = setup.fps;
  setup_.loop_count = setup.loop_count;
  setup_.dither = setup.dither;
  setup_.frame_ends_cs = setup.frame_ends_cs;
  std::vector<Rgb> exact;
  for (const Color& color : setup.key_colors) {
    if (color.a == 255) exact.push_back(PackRgb(color.r, color.g, color.b));
  }
  std::vector<Rgb> palette =
      BuildPalette(preview_colors_, exact, kMaxPaletteColors);
  preview_colors_ = ColorHistogram();
  if (palette.empty()) palette.push_back(0);
  GifStreamOptions stream;
  stream.width_px = setup.width_px;
  stream.height_px = setup.height_px;
  stream.palette = palette;
  stream.loop_count = setup.loop_count;
  stream.copy = copy_;
  if (copy_ != nullptr) copy_->clear();
  mapper_ = std::make_unique<PaletteMapper>(std::move(palette));

  std::error_code error;
  const std::filesystem::path parent =
      std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, error);
  const TemporaryFile temporary = CreateTemporaryFor(path_);
  temporary_path_ = temporary.path;
  const int fd = temporary.fd;
  try {
    encoder_ = std::make_unique<GifEncoder>(fd, path_, stream);
  } catch (...) {
    std::remove(temporary_path_.c_str());
    throw;
  }
  transparent_ = encoder_->transparent_index();
  displayed_.assign(static_cast<std::size_t>(setup.width_px) * setup.height_px,
                    transparent_);
  previous_frame_ = ImageRgba();
  has_pending_ = false;
  frames_added_ = 0;
}

void GifSink::AddFrame(const ImageRgba& frame) {
  if (encoder_ == nullptr) throw std::logic_error("GifSink: Setup() first");
  if (frame.width != setup_.width_px || frame.height != setup_.height_px) {
    throw std::logic_error("GifSink: frame of another size");
  }
  const int delay = DelayOfFrame(frames_added_++);
  const bool first = previous_frame_.pixels.empty();
  PixelRect rect{0, 0, frame.width - 1, frame.height - 1};
  PixelRect changed;
  if ((!first && !ChangedRect(frame, &rect)) ||
      !QuantizeRect(frame, first, rect, &changed)) {
    pending_.delay_cs += delay;  // shows the same picture for longer
    return;
  }
  // The previous frame's delay is final now; its buffer is reused.
  if (has_pending_) WritePending();
  FillPending(rect, changed, delay);
}

bool GifSink::ChangedRect(const ImageRgba& frame, PixelRect* rect) const {
  const int width = frame.width;
  const int height = frame.height;
  const std::size_t row_bytes = 4u * width;
  auto row_same = [&](int y) {
    return std::memcmp(&frame.pixels[y * row_bytes],
                       &previous_frame_.pixels[y * row_bytes], row_bytes) == 0;
  };
  int top = 0, bottom = height - 1;
  while (top < height && row_same(top)) ++top;
  if (top == height) return false;
  while (row_same(bottom)) --bottom;
  int left = width, right = -1;
  for (int y = top; y <= bottom; ++y) {
    const std::size_t base = static_cast<std::size_t>(y) * width;
    int x0 = 0;
    while (x0 < left &&
           PixelAt(frame, base + x0) == PixelAt(previous_frame_, base + x0)) {
      ++x0;
    }
    left = std::min(left, x0);
    int x1 = width - 1;
    while (x1 > right &&
           PixelAt(frame, base + x1) == PixelAt(previous_frame_, base + x1)) {
      --x1;
    }
    right = std::max(right, x1);
  }
  *rect = {left, top, right, bottom};
  return true;
}

bool GifSink::QuantizeRect(const ImageRgba& frame, bool first,
                           const PixelRect& rect, PixelRect* changed_rect) {
  const int width = frame.width;
  const int rect_width = rect.right - rect.left + 1;
  const int rect_height = rect.bottom - rect.top + 1;
  changed_.resize(static_cast<std::size_t>(rect_width) * rect_height);
  if (first) previous_frame_ = frame;
  int min_x = width, max_x = -1, min_y = frame.height, max_y = -1;
  Rgb last_color = 0xFFFFFFFF;
  std::uint8_t last_index = 0;
  for (int y = rect.top; y <= rect.bottom; ++y) {
    const std::size_t row_start = static_cast<std::size_t>(y) * width;
    std::uint8_t* changed =
        &changed_[static_cast<std::size_t>(y - rect.top) * rect_width];
    const std::uint8_t* shown = &displayed_[row_start];
    for (int x = rect.left; x <= rect.right; ++x) {
      const std::size_t p = row_start + x;
      changed[x - rect.left] = transparent_;
      if (!first && PixelAt(frame, p) == PixelAt(previous_frame_, p)) continue;
      const std::uint8_t* rgba = &frame.pixels[4 * p];
      const Rgb color = setup_.dither ? DitheredColor(rgba, x, y)
                                      : PackRgb(rgba[0], rgba[1], rgba[2]);
      if (color != last_color) {
        last_color = color;
        last_index = mapper_->Index(color);
      }
      if (last_index == shown[x]) continue;
      changed[x - rect.left] = last_index;
      min_x = std::min(min_x, x);
      max_x = std::max(max_x, x);
      min_y = std::min(min_y, y);
      max_y = std::max(max_y, y);
    }
    // Only the rectangle can differ from the previous frame.
    if (!first) {
      std::memcpy(&previous_frame_.pixels[4 * (row_start + rect.left)],
                  &frame.pixels[4 * (row_start + rect.left)], 4u * rect_width);
    }
  }
  *changed_rect = {min_x, min_y, max_x, max_y};
  return max_x >= 0;
}

void GifSink::FillPending(const PixelRect& rect, const PixelRect& changed,
                          int delay) {
  // Unchanged pixels are written transparent, except in a gap between two
  // changed pixels of the same colour that the gap already shows: filling
  // it continues the run (better compression) and shows the same picture.
  const int width = setup_.width_px;
  const int rect_width = rect.right - rect.left + 1;
  GifImage& next = pending_;
  next.width = changed.right - changed.left + 1;
  next.height = changed.bottom - changed.top + 1;
  next.indices.resize(static_cast<std::size_t>(next.width) * next.height);
  for (int y = changed.top; y <= changed.bottom; ++y) {
    const std::uint8_t* row =
        &changed_[static_cast<std::size_t>(y - rect.top) * rect_width];
    std::uint8_t* out =
        &next.indices[static_cast<std::size_t>(y - changed.top) * next.width];
    const std::size_t base = static_cast<std::size_t>(y) * width;
    int run_start = -1;  // first unchanged pixel after a changed one
    std::uint8_t run_color = transparent_;
    for (int x = changed.left; x <= changed.right; ++x) {
      const std::uint8_t value = row[x - rect.left];
      out[x - changed.left] = value;
      if (value == transparent_) {
        if (run_start >= 0 && displayed_[base + x] != run_color) run_start = -1;
        continue;
      }
      if (run_start >= 0 && value == run_color) {
        std::fill(out + (run_start - changed.left), out + (x - changed.left),
                  value);
      }
      displayed_[base + x] = value;
      run_color = value;
      run_start = x + 1;
    }
  }
  next.left = changed.left;
  next.top = changed.top;
  next.delay_cs = delay;
  has_pending_ = true;
}

// Hands the pending frame to the encoder, which encodes frames on its
// threads while the next ones are quantized here, and takes back a spare
// buffer for the next.
void GifSink::WritePending() {
  encoder_->Add(&pending_);
  has_pending_ = false;
}

void GifSink::Finish() {
  if (encoder_ == nullptr) throw std::logic_error("GifSink: Setup() first");
  try {
    if (has_pending_) WritePending();
    encoder_->Finish();
  } catch (...) {
    encoder_.reset();
    std::remove(temporary_path_.c_str());
    throw;
  }
  encoder_.reset();
  MoveIntoPlace(temporary_path_, path_);
  finished_ = true;
}

std::vector<std::string> GifSink::WrittenFiles() const {
  if (!finished_) return {};
  return {path_};
}

}  // namespace safetrack
