#pragma once
// FNV-1a, 64 bits: a fixed, portable hash of bytes. It names a cached fill by what it depends on
// and tells a damaged cache or checkpoint from a whole one (not a defence against forgery).
#include <cstdint>
#include <string_view>

namespace rheomap {

inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 1469598103934665603ULL) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  return h;
}

}  // namespace rheomap
