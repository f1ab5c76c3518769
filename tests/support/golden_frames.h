// Golden images are only read by tests. To regenerate them on purpose,
// tests/update_goldens.sh runs the tests with SAFETRACK_GOLDEN_OUT set to a
// scratch folder: each test still compares with its golden (and fails if
// it differs) and also writes the image it drew there under the golden's
// name; the script then copies what changed into tests/golden/ and lists it.
#ifndef SAFETRACK_TESTS_SUPPORT_GOLDEN_FRAMES_H_
#define SAFETRACK_TESTS_SUPPORT_GOLDEN_FRAMES_H_

#include <cstdlib>
#include <string>

#include "render/canvas/image.h"
#include "render/codec/png_io.h"

namespace safetrack::test_support {

// Writes `image` as SAFETRACK_GOLDEN_OUT/name when that is set.
inline void OfferGoldenCandidate(const ImageRgba& image,
                                 const std::string& name) {
  const char* folder = std::getenv("SAFETRACK_GOLDEN_OUT");
  if (folder == nullptr || *folder == '\0') return;
  WritePng(std::string(folder) + "/" + name, image);
}

}  // namespace safetrack::test_support

#endif  // SAFETRACK_TESTS_SUPPORT_GOLDEN_FRAMES_H_
