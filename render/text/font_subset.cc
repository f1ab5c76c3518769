#include "render/text/font_subset.h"

#include <hb-subset.h>
#include <hb.h>

#include <cstdint>
#include <memory>

#include "render/text/embedded_font.h"
#include "render/text/text_metrics.h"

namespace safetrack {
namespace {

// HarfBuzz's reference-counted objects, released on every path.
struct HbBlobDeleter {
  void operator()(hb_blob_t* blob) const { hb_blob_destroy(blob); }
};
struct HbFaceDeleter {
  void operator()(hb_face_t* face) const { hb_face_destroy(face); }
};
struct HbInputDeleter {
  void operator()(hb_subset_input_t* input) const {
    hb_subset_input_destroy(input);
  }
};
using HbBlob = std::unique_ptr<hb_blob_t, HbBlobDeleter>;
using HbFace = std::unique_ptr<hb_face_t, HbFaceDeleter>;
using HbSubsetInput = std::unique_ptr<hb_subset_input_t, HbInputDeleter>;

}  // namespace

std::string EmbeddedFontSubset(const std::vector<std::string>& texts) {
  const std::string whole(reinterpret_cast<const char*>(EmbeddedFontData()),
                          EmbeddedFontSize());
  // Decoded first, so that invalid text is refused before any work.
  std::vector<std::uint32_t> code_points;
  for (const std::string& text : texts) {
    const std::vector<std::uint32_t> decoded = DecodeUtf8(text);
    code_points.insert(code_points.end(), decoded.begin(), decoded.end());
  }
  const HbBlob blob(hb_blob_create(whole.data(),
                                   static_cast<unsigned>(whole.size()),
                                   HB_MEMORY_MODE_READONLY, nullptr, nullptr));
  const HbFace face(hb_face_create(blob.get(), 0));
  const HbSubsetInput input(hb_subset_input_create_or_fail());
  if (!input) return whole;
  hb_set_t* unicodes = hb_subset_input_unicode_set(input.get());
  for (std::uint32_t code : code_points) hb_set_add(unicodes, code);
  // Browsers draw the outlines unhinted at any size anyway.
  hb_subset_input_set_flags(input.get(), HB_SUBSET_FLAGS_NO_HINTING);
  const HbFace subset(hb_subset_or_fail(face.get(), input.get()));
  if (!subset) return whole;
  const HbBlob bytes(hb_face_reference_blob(subset.get()));
  unsigned length = 0;
  const char* data = hb_blob_get_data(bytes.get(), &length);
  if (data == nullptr || length == 0) return whole;
  return std::string(data, length);
}

}  // namespace safetrack
