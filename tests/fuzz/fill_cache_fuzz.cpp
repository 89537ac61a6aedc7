// A cached fill (HDF5) as a file someone else may hand us, read for 60 spheres. Whatever it holds,
// the reader says used, absent or damaged; anything escaping, or a crash, is a finding (inside
// libhdf5 itself: said so in docs/robustness.md, the input kept aside).
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/fill_cache.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  static const fs::path file = fs::temp_directory_path() / ("rheomap_fuzz_fill_" + std::to_string(::getpid()) + ".h5");
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  std::vector<rheomap::SphereState> spheres;
  rheomap::FillInfo info;
  std::string why;
  if (rheomap::read_fill_cache(file.string(), 60, spheres, info, why) == rheomap::FillCacheRead::kUsed && spheres.size() != 60)
    __builtin_trap();  // a cache read as used holds the spheres asked for
  return 0;
}
