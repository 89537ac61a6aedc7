#include "sim/fill_cache.hpp"

#include <unistd.h>

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include "sim/checksum.hpp"
#include "sim/h5.hpp"

namespace rheomap {
namespace {

// Everything a cache holds, as one block of doubles for its checksum.
struct CacheArrays {
  std::vector<double> d, x, v, w;
  double settle_time_s = 0, final_energy_ratio = 0, settled = 0, lattice_insertion = 0;

  std::string checksum() const {
    std::uint64_t h = 1469598103934665603ULL;
    for (const auto* a : {&d, &x, &v, &w})
      h = fnv1a64({reinterpret_cast<const char*>(a->data()), a->size() * sizeof(double)}, h);
    for (double q : {settle_time_s, final_energy_ratio, settled, lattice_insertion})
      h = fnv1a64({reinterpret_cast<const char*>(&q), sizeof q}, h);
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016" PRIx64, h);
    return buf;
  }
};

}  // namespace

void write_fill_cache(const std::string& path, const std::vector<SphereState>& sp, const FillInfo& info) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    const hsize_t n = sp.size();
    CacheArrays c;
    c.d.resize(n), c.x.resize(3 * n), c.v.resize(3 * n), c.w.resize(3 * n);
    for (hsize_t k = 0; k < n; ++k) {
      c.d[k] = sp[k].diameter_m;
      const Vec3 a[3] = {sp[k].position_m, sp[k].velocity_m_s, sp[k].angular_velocity_rad_s};
      std::vector<double>* out[3] = {&c.x, &c.v, &c.w};
      for (int q = 0; q < 3; ++q) {
        (*out[q])[3 * k] = a[q].x;
        (*out[q])[3 * k + 1] = a[q].y;
        (*out[q])[3 * k + 2] = a[q].z;
      }
    }
    c.settle_time_s = info.settle_time_s, c.final_energy_ratio = info.final_energy_ratio;
    c.settled = info.settled ? 1 : 0, c.lattice_insertion = info.lattice_insertion ? 1 : 0;
    h5::Handle f = h5::create_file(tmp);
    h5::write_array(f, "diameter", c.d, {n});
    h5::write_array(f, "position", c.x, {n, 3});
    h5::write_array(f, "velocity", c.v, {n, 3});
    h5::write_array(f, "angular_velocity", c.w, {n, 3});
    h5::write_double_attribute(f, "settle_time_s", c.settle_time_s);
    h5::write_double_attribute(f, "final_energy_ratio", c.final_energy_ratio);
    h5::write_double_attribute(f, "settled", c.settled);
    h5::write_double_attribute(f, "lattice_insertion", c.lattice_insertion);
    h5::write_string_attribute(f, "checksum", c.checksum());
  }
  std::filesystem::rename(tmp, path);
}

FillCacheRead read_fill_cache(const std::string& path, std::size_t n, std::vector<SphereState>& sp, FillInfo& info,
                              std::string& why) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return FillCacheRead::kAbsent;
  CacheArrays c;
  std::string stored;
  try {
    h5::Handle f = h5::open_file_read(path);
    try {
      stored = h5::read_string_attribute(f, "checksum");
    } catch (const h5::Error&) {
      why = "without a checksum (written by an older rheomap)";
      return FillCacheRead::kDamaged;
    }
    c.d = h5::read_doubles(f, "diameter");
    c.x = h5::read_doubles(f, "position");
    c.v = h5::read_doubles(f, "velocity");
    c.w = h5::read_doubles(f, "angular_velocity");
    c.settle_time_s = h5::read_double_attribute(f, "settle_time_s");
    c.final_energy_ratio = h5::read_double_attribute(f, "final_energy_ratio");
    c.settled = h5::read_double_attribute(f, "settled");
    c.lattice_insertion = h5::read_double_attribute(f, "lattice_insertion");
  } catch (const h5::Error& e) {
    why = std::string("unreadable (") + e.what() + ")";
    return FillCacheRead::kDamaged;
  }
  if (c.d.size() != n || c.x.size() != 3 * n || c.v.size() != 3 * n || c.w.size() != 3 * n) {
    why = "for another number of spheres";
    return FillCacheRead::kDamaged;
  }
  if (stored != c.checksum()) {
    why = "damaged (its checksum does not match its contents)";
    return FillCacheRead::kDamaged;
  }
  // A settling that blew up, or a sphere without size, is no start even when stored faithfully.
  for (const auto* a : {&c.d, &c.x, &c.v, &c.w})
    for (double q : *a)
      if (!std::isfinite(q)) {
        why = "holding a state that is not finite";
        return FillCacheRead::kDamaged;
      }
  for (double q : c.d)
    if (!(q > 0)) {
      why = "holding a sphere without size";
      return FillCacheRead::kDamaged;
    }
  sp.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    sp[k] = {{c.x[3 * k], c.x[3 * k + 1], c.x[3 * k + 2]},
             {c.v[3 * k], c.v[3 * k + 1], c.v[3 * k + 2]},
             {c.w[3 * k], c.w[3 * k + 1], c.w[3 * k + 2]},
             c.d[k]};
  info.settle_time_s = c.settle_time_s;
  info.final_energy_ratio = c.final_energy_ratio;
  info.settled = c.settled > 0;
  info.lattice_insertion = c.lattice_insertion > 0;
  return FillCacheRead::kUsed;
}

}  // namespace rheomap
