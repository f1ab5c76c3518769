// The renderer's SnapshotImages: PNG and GIF files compared pixel by pixel
// (giflib, libpng), diff and side-by-side figures and the trajectory
// overlay drawn with Cairo. Pass one to CheckSnapshot.
#ifndef SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_IMAGE_FILES_H_
#define SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_IMAGE_FILES_H_

#include <string>

#include "src/snapshot/snapshot_images.h"

namespace safetrack {

class SnapshotImageFiles final : public SnapshotImages {
 public:
  ImageFileComparison CompareImageFiles(const std::string& golden_path,
                                        const std::string& fresh_path,
                                        const ImageTolerance& tolerance,
                                        bool figures) const override;
  std::string TrajectoryOverlayPng(
      const TrajectoryRecord& golden, const TrajectoryRecord& fresh,
      const World* world, long long first_diverging_step) const override;
};

}  // namespace safetrack

#endif  // SAFETRACK_RENDER_SNAPSHOT_SNAPSHOT_IMAGE_FILES_H_
