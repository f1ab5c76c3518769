// What a snapshot check asks of the renderer: comparing image files pixel
// by pixel and drawing the figures of a mismatch. The core declares the
// interface and the renderer implements it (SnapshotImageFiles in
// render/snapshot/snapshot_image_files.h); whoever calls CheckSnapshot
// passes one in, so the core neither includes nor links render/.
#ifndef SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_IMAGES_H_
#define SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_IMAGES_H_

#include <string>
#include <vector>

#include "src/model/world.h"
#include "src/sim/trajectory.h"
#include "src/snapshot/snapshot_options.h"

namespace safetrack {

struct ImageFileComparison {
  int width = 0;  // the golden's size
  int height = 0;
  int fresh_width = 0;
  int fresh_height = 0;
  int golden_frames = 1;  // 1 for a PNG
  int fresh_frames = 1;
  // The frame with the most differing pixels and its fraction of pixels
  // that differ by more than the threshold in some channel.
  int worst_frame = 0;
  double worst_fraction = 0.0;
  // The largest channel difference over all frames and where.
  int largest_difference = 0;
  int largest_frame = 0;
  int largest_x = 0;
  int largest_y = 0;
  bool matches = true;
};

class SnapshotImages {
 public:
  virtual ~SnapshotImages() = default;

  // Compares two PNG files or two GIF files (every frame) under
  // `tolerance`. When they differ and `diff_prefix` is not empty, writes
  // `diff_prefix`.diff.png (differences in red over a faded golden) and
  // `diff_prefix`.side_by_side.png (golden | new | diff) for the worst
  // frame and appends their paths to `written`. Throws InputError if a file
  // cannot be read as an image.
  virtual ImageFileComparison CompareImageFiles(
      const std::string& golden_path, const std::string& fresh_path,
      const ImageTolerance& tolerance, const std::string& diff_prefix,
      std::vector<std::string>* written) const = 0;

  // Draws the golden (solid) and new (dashed) paths on axes in metres, over
  // the world's arena and obstacles (none when `world` is null), marking
  // the first diverging step (-1: none), as PNG.
  virtual void WriteTrajectoryOverlay(const TrajectoryRecord& golden,
                                      const TrajectoryRecord& fresh,
                                      const World* world,
                                      long long first_diverging_step,
                                      const std::string& png_path) const = 0;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_IMAGES_H_
