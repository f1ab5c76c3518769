#include "render/snapshot/snapshot_image_files.h"

#include <filesystem>

#include "render/cairo/cairo_renderer.h"
#include "render/codec/gif_reader.h"
#include "render/codec/png_io.h"
#include "render/snapshot/snapshot_diff.h"
#include "render/snapshot/snapshot_overlay.h"
#include "src/base/input_error.h"

namespace safetrack {
namespace {

bool IsGif(const std::string& path) {
  return std::filesystem::path(path).extension() == ".gif";
}

std::vector<ImageRgba> ReadFrames(const std::string& path) {
  if (IsGif(path)) return ReadGif(path).frames;
  return {ReadPng(path)};
}

}  // namespace

ImageFileComparison SnapshotImageFiles::CompareImageFiles(
    const std::string& golden_path, const std::string& fresh_path,
    const ImageTolerance& tolerance, const std::string& diff_prefix,
    std::vector<std::string>* written) const {
  if (IsGif(golden_path) != IsGif(fresh_path)) {
    throw InputError("cannot compare " + fresh_path + " with " + golden_path +
                     ": one is a GIF and the other is not");
  }
  const std::vector<ImageRgba> golden = ReadFrames(golden_path);
  const std::vector<ImageRgba> fresh = ReadFrames(fresh_path);
  if (golden.empty() || fresh.empty()) {
    throw InputError("cannot compare " + fresh_path + " with " + golden_path +
                     ": " + (golden.empty() ? golden_path : fresh_path) +
                     " has no frames");
  }
  ImageFileComparison result;
  result.width = golden.front().width;
  result.height = golden.front().height;
  result.fresh_width = fresh.front().width;
  result.fresh_height = fresh.front().height;
  result.golden_frames = static_cast<int>(golden.size());
  result.fresh_frames = static_cast<int>(fresh.size());
  if (result.width != result.fresh_width ||
      result.height != result.fresh_height ||
      result.golden_frames != result.fresh_frames) {
    result.matches = false;
    return result;
  }
  long long worst_pixels = -1;
  for (std::size_t f = 0; f < golden.size(); ++f) {
    const ImageDifference d =
        MeasureImageDifference(golden[f], fresh[f], tolerance.pixel_threshold);
    if (d.differing_pixels > worst_pixels) {
      worst_pixels = d.differing_pixels;
      result.worst_frame = static_cast<int>(f);
      result.worst_fraction = d.differing_fraction;
    }
    if (d.largest > result.largest_difference) {
      result.largest_difference = d.largest;
      result.largest_frame = static_cast<int>(f);
      result.largest_x = d.largest_x;
      result.largest_y = d.largest_y;
    }
  }
  result.matches = result.worst_fraction <= tolerance.max_differing_fraction;
  if (!result.matches && !diff_prefix.empty()) {
    const ImageRgba& a = golden[result.worst_frame];
    const ImageRgba& b = fresh[result.worst_frame];
    const ImageRgba diff = MakeDiffImage(a, b, tolerance.pixel_threshold);
    const std::string diff_path = diff_prefix + ".diff.png";
    const std::string side_path = diff_prefix + ".side_by_side.png";
    WritePng(diff_path, diff);
    WritePng(side_path, MakeSideBySide(a, b, diff));
    written->push_back(diff_path);
    written->push_back(side_path);
  }
  return result;
}

void SnapshotImageFiles::WriteTrajectoryOverlay(
    const TrajectoryRecord& golden, const TrajectoryRecord& fresh,
    const World& world, long long first_diverging_step,
    const std::string& png_path) const {
  CairoRenderer renderer;
  RenderScene(BuildTrajectoryOverlayScene(golden, fresh, world,
                                          first_diverging_step, OverlayStyle()),
              &renderer);
  WritePng(png_path, renderer.TakeImage());
}

}  // namespace safetrack
