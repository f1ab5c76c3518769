// FNV-1a, 64 bit: the hash of policy files' problems and payloads and of
// sweep plans and records. Not cryptographic (run manifests use SHA-256).
#ifndef SAFETRACK_SRC_BASE_HASH_H_
#define SAFETRACK_SRC_BASE_HASH_H_

#include <cstddef>
#include <cstdint>

namespace safetrack {

inline constexpr std::uint64_t kFnv1aOffsetBasis = 0xcbf29ce484222325ull;

// FNV-1a, 64 bit, of `size` bytes, continuing from `hash`.
std::uint64_t Fnv1a64(const void* data, std::size_t size,
                      std::uint64_t hash = kFnv1aOffsetBasis);

}  // namespace safetrack

#endif  // SAFETRACK_SRC_BASE_HASH_H_
