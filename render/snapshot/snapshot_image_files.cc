#include "render/snapshot/snapshot_image_files.h"

#include <filesystem>
#include <future>
#include <memory>
#include <utility>

#include "render/codec/gif_reader.h"
#include "render/codec/png_io.h"
#include "render/figures/figure_file.h"
#include "render/snapshot/snapshot_diff.h"
#include "render/snapshot/snapshot_overlay.h"
#include "src/base/files.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

bool IsGif(const std::string& path) {
  return std::filesystem::path(path).extension() == ".gif";
}

// One image's frames in turn: a PNG's one frame, or a GIF's decoded one at
// a time (never all held), each with the rectangle that changed.
class FrameSource {
 public:
  FrameSource(const std::string& bytes, const std::string& path) {
    if (IsGif(path)) {
      gif_ = std::make_unique<GifFrameStream>(bytes, path);
    } else {
      png_ = DecodePng(bytes, path);
    }
  }
  int width() const { return gif_ ? gif_->width() : png_.width; }
  int height() const { return gif_ ? gif_->height() : png_.height; }
  int frame_count() const { return gif_ ? gif_->frame_count() : 1; }
  bool Next() {
    if (gif_) return gif_->Next();
    return !std::exchange(png_read_, true);
  }
  const ImageRgba& frame() const { return gif_ ? gif_->canvas() : png_; }
  PixelRect changed() const {
    return gif_ ? gif_->changed()
                : PixelRect{0, 0, png_.width - 1, png_.height - 1};
  }

 private:
  std::unique_ptr<GifFrameStream> gif_;
  ImageRgba png_;
  bool png_read_ = false;
};

// The figures of the frames `a` (golden) and `b` (new).
void AddFigures(const ImageRgba& a, const ImageRgba& b, int pixel_threshold,
                ImageFileComparison* result) {
  const ImageRgba diff = MakeDiffImage(a, b, pixel_threshold);
  result->golden_png = EncodePng(a);
  result->fresh_png = EncodePng(b);
  result->diff_png = EncodePng(diff);
  result->side_by_side_png = EncodePng(MakeSideBySide(a, b, diff));
}

}  // namespace

ImageFileComparison SnapshotImageFiles::CompareImageFiles(
    const std::string& golden_path, const std::string& fresh_path,
    const ImageTolerance& tolerance, bool figures) const {
  if (IsGif(golden_path) != IsGif(fresh_path)) {
    throw InputError("cannot compare " + fresh_path + " with " + golden_path +
                     ": one is a GIF and the other is not");
  }
  const std::string golden_bytes = ReadFile(golden_path);
  const std::string fresh_bytes = ReadFile(fresh_path);
  FrameSource golden(golden_bytes, golden_path);
  const auto no_frames = [&](const std::string& path) {
    return InputError("cannot compare " + fresh_path + " with " + golden_path +
                      ": " + path + " has no frames");
  };
  if (golden.frame_count() == 0) throw no_frames(golden_path);
  ImageFileComparison result;
  result.width = result.fresh_width = golden.width();
  result.height = result.fresh_height = golden.height();
  result.golden_frames = result.fresh_frames = golden.frame_count();
  // Decoding is most of a GIF check's time, and files of the same bytes
  // decode to the same frames: their structure is read (sizes, images
  // counted on opening), their pixels are not.
  if (IsGif(golden_path) && golden_bytes == fresh_bytes) return result;
  FrameSource fresh(fresh_bytes, fresh_path);
  if (fresh.frame_count() == 0) throw no_frames(fresh_path);
  result.fresh_width = fresh.width();
  result.fresh_height = fresh.height();
  result.fresh_frames = fresh.frame_count();
  if (result.width != result.fresh_width ||
      result.height != result.fresh_height ||
      result.golden_frames != result.fresh_frames) {
    result.matches = false;
    return result;
  }
  RunningImageDifference running(result.width, result.height,
                                 tolerance.pixel_threshold);
  long long worst_pixels = -1;
  ImageRgba worst_golden, worst_fresh;
  // The two files are decoded side by side, the golden on a second thread:
  // decoding is most of the time.
  const auto next_pair = [&golden, &fresh] {
    std::future<bool> golden_next =
        std::async(std::launch::async, [&golden] { return golden.Next(); });
    const bool fresh_next = fresh.Next();
    return golden_next.get() && fresh_next;
  };
  for (int f = 0; next_pair(); ++f) {
    const ImageDifference d = running.Update(
        golden.frame(), fresh.frame(), golden.changed().Union(fresh.changed()));
    if (d.differing_pixels > worst_pixels) {
      worst_pixels = d.differing_pixels;
      result.worst_frame = f;
      result.worst_fraction = d.differing_fraction;
      // Kept for the diff figures: two canvases more, whatever the length.
      if (figures) {
        worst_golden = golden.frame();
        worst_fresh = fresh.frame();
      }
    }
    if (d.largest > result.largest_difference) {
      result.largest_difference = d.largest;
      result.largest_frame = f;
      result.largest_x = d.largest_x;
      result.largest_y = d.largest_y;
    }
  }
  result.matches = result.worst_fraction <= tolerance.max_differing_fraction;
  if (!result.matches && figures) {
    AddFigures(worst_golden, worst_fresh, tolerance.pixel_threshold, &result);
  }
  return result;
}

std::string SnapshotImageFiles::TrajectoryOverlayPng(
    const TrajectoryRecord& golden, const TrajectoryRecord& fresh,
    const World* world, long long first_diverging_step) const {
  FigureFileOptions options;
  options.formats = {FigureFormat::kPng};
  options.title = "snapshot trajectory overlay";
  return RenderFigureBytes(BuildFigureScene(TrajectoryOverlayFigure(
                               golden, fresh, world, first_diverging_step)),
                           FigureFormat::kPng, options);
}

}  // namespace safetrack
