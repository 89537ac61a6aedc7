#pragma once
// A settled bed kept on disk (HDF5) so that a sweep settles once. The file is untrusted when read:
// its sizes, its states and a checksum over them are checked, and one that fails is set aside by
// the caller and made again, never used.
#include <cstddef>
#include <string>
#include <vector>

#include "sim/fill.hpp"
#include "sim/setup.hpp"

namespace rheomap {

enum class FillCacheRead { kUsed, kAbsent, kDamaged };

// Written aside and renamed into place: a reader sees a whole cache or none.
void write_fill_cache(const std::string& path, const std::vector<SphereState>& spheres, const FillInfo& info);
// kUsed: spheres and info's settling facts read; kDamaged: `why` says what was wrong with it.
FillCacheRead read_fill_cache(const std::string& path, std::size_t n, std::vector<SphereState>& spheres, FillInfo& info,
                              std::string& why);

}  // namespace rheomap
