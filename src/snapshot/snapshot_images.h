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
  // When figures were asked for and the images differ: the worst frame of
  // each (the golden's and the new one), the diff image (differences in
  // red over a faded golden) and golden | new | diff side by side, each
  // the bytes of a PNG file.
  std::string golden_png;
  std::string fresh_png;
  std::string diff_png;
  std::string side_by_side_png;
};

class SnapshotImages {
 public:
  virtual ~SnapshotImages() = default;

  // Compares two PNG files or two GIF files (every frame) under
  // `tolerance`; with `figures`, a mismatch also returns the figures of its
  // worst frame. Throws InputError if a file cannot be read as an image.
  virtual ImageFileComparison CompareImageFiles(const std::string& golden_path,
                                                const std::string& fresh_path,
                                                const ImageTolerance& tolerance,
                                                bool figures) const = 0;

  // The golden (solid) and new (dashed) paths on axes in metres, over the
  // world's arena and obstacles (none when `world` is null), marking the
  // first diverging step (-1: none): the bytes of a PNG file.
  virtual std::string TrajectoryOverlayPng(
      const TrajectoryRecord& golden, const TrajectoryRecord& fresh,
      const World* world, long long first_diverging_step) const = 0;
};

}  // namespace safetrack

#endif  // SAFETRACK_SRC_SNAPSHOT_SNAPSHOT_IMAGES_H_
