#include "sim/fill.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/checksum.hpp"
#include "sim/fill_cache.hpp"
#include "sim/time_step.hpp"

namespace rheomap {
namespace {

// splitmix64: a fixed, portable generator so a seed means the same fill everywhere.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

}  // namespace

std::vector<double> sphere_diameters(const Scene& s) {
  std::vector<double> d(s.particles.count, s.particles.diameter_m);
  Rng rng{s.particles.seed * 0x2545F4914F6CDD1DULL + 7};
  for (int k = 0; k < s.particles.count; ++k) {
    if (!s.particles.diameter_list_m.empty())
      d[k] = s.particles.diameter_list_m[k % s.particles.diameter_list_m.size()];
    else if (s.particles.diameter_hi_m > 0)
      d[k] = s.particles.diameter_lo_m + (s.particles.diameter_hi_m - s.particles.diameter_lo_m) * rng.uniform();
  }
  return d;
}

namespace {
// Random sequential insertion: each sphere at uniform random positions until it overlaps none.
// Empty when one cannot be placed (it jams near a third of the box's volume).
std::vector<SphereState> sequential_insertion(const Scene& s) {
  auto diam = sphere_diameters(s);
  // Largest first: small spheres still find room between big ones.
  std::vector<int> order(diam.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return diam[a] > diam[b]; });
  const double dmax = s.particles.max_diameter_m();
  const Vec3 L = s.container.size_m;
  const int nx = std::max(1, static_cast<int>(L.x / dmax)), ny = std::max(1, static_cast<int>(L.y / dmax)),
            nz = std::max(1, static_cast<int>(L.z / dmax));
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(nx) * ny * nz);
  auto cell = [&](double v, double len, int n) { return std::clamp(static_cast<int>(v / len * n), 0, n - 1); };
  std::vector<SphereState> out(diam.size());
  Rng rng{s.particles.seed};
  const long max_tries = 20000;
  for (int k : order) {
    const double r = 0.5 * diam[k];
    bool placed = false;
    for (long t = 0; t < max_tries && !placed; ++t) {
      const Vec3 c{r + (L.x - 2 * r) * rng.uniform(), r + (L.y - 2 * r) * rng.uniform(), r + (L.z - 2 * r) * rng.uniform()};
      const int cx = cell(c.x, L.x, nx), cy = cell(c.y, L.y, ny), cz = cell(c.z, L.z, nz);
      bool free = true;
      for (int dz = -1; dz <= 1 && free; ++dz)
        for (int dy = -1; dy <= 1 && free; ++dy)
          for (int dx = -1; dx <= 1 && free; ++dx) {
            const int X = cx + dx, Y = cy + dy, Z = cz + dz;
            if (X < 0 || Y < 0 || Z < 0 || X >= nx || Y >= ny || Z >= nz) continue;
            for (int m : grid[(static_cast<std::size_t>(Z) * ny + Y) * nx + X]) {
              const double rr = r + 0.5 * diam[m];
              if (norm2(c - out[m].position_m) < rr * rr) {
                free = false;
                break;
              }
            }
          }
      if (free) {
        out[k] = {c, {}, {}, diam[k]};
        grid[(static_cast<std::size_t>(cz) * ny + cy) * nx + cx].push_back(k);
        placed = true;
      }
    }
    if (!placed) return {};
  }
  return out;
}

// Denser fills: sites of a loose hexagonal lattice (rows along x, layers staggered by half a
// spacing, a spacing of 1.02 d_max), as many columns across y as fit, filled from the floor up,
// the top layer's sites and each sphere's place jittered at random. Empty when the sites are too few.
std::vector<SphereState> lattice_insertion(const Scene& s) {
  const auto diam = sphere_diameters(s);
  const double dmax = s.particles.max_diameter_m(), r = dmax / 2, a = 1.02 * dmax, jitter = 0.004 * dmax;
  const Vec3 L = s.container.size_m;
  if (L.x < dmax || L.y < dmax || L.z < dmax) return {};
  const int ny = 1 + static_cast<int>((L.y - dmax) / a);
  const double dy = ny > 1 ? (L.y - dmax) / (ny - 1) : 0;
  const double dz = a * std::sqrt(3.0) / 2;
  const int nz = 1 + static_cast<int>((L.z - dmax - 2 * jitter) / dz);
  std::vector<Vec3> sites;
  Rng rng{s.particles.seed * 0x9E3779B97F4A7C15ULL + 11};
  for (int k = 0; k < nz && sites.size() < diam.size(); ++k) {
    std::vector<Vec3> layer;
    const double x0 = r + jitter + (k % 2 ? a / 2 : 0);
    for (int j = 0; j < ny; ++j)
      for (double x = x0; x <= L.x - r - jitter; x += a) layer.push_back({x, ny > 1 ? r + j * dy : L.y / 2, r + jitter + k * dz});
    for (std::size_t i = layer.size(); i > 1; --i)  // a partly filled top layer is a random subset
      std::swap(layer[i - 1], layer[static_cast<std::size_t>(rng.uniform() * i)]);
    for (const Vec3& c : layer)
      if (sites.size() < diam.size()) sites.push_back(c);
  }
  if (sites.size() < diam.size()) return {};
  std::vector<SphereState> out(diam.size());
  for (std::size_t k = 0; k < diam.size(); ++k) {
    // Off the site by at most jitter per axis: neighbours stay >= 1.02 d_max - 2 sqrt(3) jitter > d_max apart.
    Vec3 c = sites[k];
    c.x += jitter * (2 * rng.uniform() - 1);
    c.z += jitter * (2 * rng.uniform() - 1);
    if (ny > 1) c.y = std::clamp(c.y + jitter * (2 * rng.uniform() - 1), 0.5 * diam[k], L.y - 0.5 * diam[k]);
    out[k] = {c, {}, {}, diam[k]};
  }
  return out;
}
}  // namespace

std::vector<SphereState> random_insertion(const Scene& s, bool* lattice) {
  if (lattice) *lattice = false;
  if (s.particles.count == 0) return {};  // a host's empty box
  auto out = sequential_insertion(s);
  if (!out.empty()) return out;
  out = lattice_insertion(s);
  if (lattice) *lattice = true;
  if (out.empty())
    throw SceneError(s.source + ": particles.count: could not place " + std::to_string(s.particles.count) +
                     " non-overlapping spheres in the box, neither at random nor on a loose lattice; use "
                     "fewer or smaller spheres or a larger box");
  return out;
}

double settle_min_time_s(const Scene& s) {
  const double g = norm(s.gravity_m_s2);
  return g > 0 ? 2 * std::sqrt(2 * s.container.size_m.z / g) : 0.0;
}

std::vector<SphereState> settle(const Scene& s, std::vector<SphereState> spheres, FillInfo& info, const FillOptions& opt) {
  const double g = norm(s.gravity_m_s2);
  if (!(g > 0)) {  // weightless: nothing pulls the spheres together, and no fall sets a time step
    info.weightless = true;
    return spheres;
  }
  const TimeStep ts = choose_time_step(s, settling_impact_speed_m_s(s));
  System sys = make_system(s, spheres, ts.dt_s);
  sys.threads = opt.threads;
  info.dt_s = ts.dt_s;
  const double d = s.particles.mean_diameter_m();
  const double m = sys.total_mass_kg() / sys.p.n;
  const double scale = m * std::max(g, 1e-12) * d;
  const double t_min = settle_min_time_s(s);
  const long check_every = std::max(1L, static_cast<long>(1e-3 / ts.dt_s));
  double ratio = 1;
  while (true) {
    sys.forces_and_kick();
    if (sys.steps % check_every == 0) {
      ratio = sys.stored_energy().kinetic_J / sys.p.n / scale;
      if (opt.progress) opt.progress(sys.t_s, ratio);
      if (sys.t_s >= t_min && ratio < s.particles.settle_energy_ratio) break;
      if (sys.t_s >= s.particles.settle_max_s) {
        info.settled = false;
        break;
      }
    }
    sys.drift();
  }
  info.settle_time_s = sys.t_s;
  info.final_energy_ratio = ratio;
  info.steps = sys.steps;
  std::vector<SphereState> out(sys.p.n);
  for (std::size_t k = 0; k < sys.p.n; ++k) {
    const int id = sys.p.id[k];
    out[id] = {{sys.p.x[k], sys.p.y[k], sys.p.z[k]}, sys.synced_velocity(k), sys.synced_angular_velocity(k), 2 * sys.p.radius[k]};
  }
  return out;
}

std::string fill_cache_key(const Scene& s) {
  // Everything the settled bed depends on, and nothing of the drive.
  std::ostringstream k;
  k.precision(17);
  auto mat = [&](const Material& m) {
    k << m.name << ' ' << m.density_kg_m3 << ' ' << m.youngs_modulus_pa << ' ' << m.poisson << ';';
  };
  k << "v2;"  // bump when the physics of settling changes, so stale caches are not reused
    << s.container.size_m.x << ' ' << s.container.size_m.y << ' ' << s.container.size_m.z << ';' << s.particles.count << ' '
    << s.particles.diameter_m << ' ' << s.particles.diameter_lo_m << ' ' << s.particles.diameter_hi_m << ';';
  for (double x : s.particles.diameter_list_m) k << x << ',';
  mat(s.material(s.particles.material));
  mat(s.material(s.container.wall_material));
  k << s.particles.seed << ';' << s.particles.settle_energy_ratio << ' ' << s.particles.settle_max_s << ';';
  for (const ContactSpec* c : {&s.contact.pair, &s.contact.wall})
    k << c->restitution << ' ' << c->friction << ' ' << c->rolling_friction << ';';
  k << s.gravity_m_s2.x << ' ' << s.gravity_m_s2.y << ' ' << s.gravity_m_s2.z << ';' << s.numerics.fill_stiffness_scale << ' '
    << s.numerics.rayleigh_fraction << ' ' << s.numerics.contact_time_fraction << ' ' << s.numerics.dt_s << ' '
    << s.numerics.skin_over_d;
  if (s.numerics.step_scale != 1) k << ' ' << s.numerics.step_scale;  // absent at 1: the caches made before the knob stay valid
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(k.str())));
  return buf;
}

std::string default_cache_dir() {
  if (const char* c = std::getenv("RHEOMAP_CACHE")) return c;
  if (const char* x = std::getenv("XDG_CACHE_HOME")) return std::string(x) + "/rheomap";
  if (const char* h = std::getenv("HOME")) return std::string(h) + "/.cache/rheomap";
  return "";
}

std::vector<SphereState> initial_spheres(const Scene& driven, const FillOptions& opt, FillInfo& info) {
  if (driven.particles.fill == "explicit") return explicit_spheres(driven);
  Scene s = driven;  // the bed settles at its own stiffness, whatever drive follows
  s.numerics.stiffness_scale = driven.numerics.fill_stiffness_scale;
  std::string path;
  if (!opt.cache_dir.empty()) {
    path = opt.cache_dir + "/fill-" + fill_cache_key(s) + ".h5";
    info.cache_file = path;
    std::vector<SphereState> cached;
    std::string why;
    switch (read_fill_cache(path, s.particles.count, cached, info, why)) {
      case FillCacheRead::kUsed:
        info.from_cache = true;
        return cached;
      case FillCacheRead::kDamaged: {  // kept for a look, never used; the bed settles afresh
        std::error_code ec;
        std::filesystem::rename(path, path + ".damaged", ec);
        info.cache_set_aside = "the cached fill " + path + " was " + why + ": set aside as " + path +
                               ".damaged, the bed settled afresh";
        break;
      }
      case FillCacheRead::kAbsent:
        break;
    }
  }
  auto spheres = settle(s, random_insertion(s, &info.lattice_insertion), info, opt);
  if (!path.empty() && !info.weightless) {  // a weightless fill costs nothing to make again
    std::error_code ec;
    std::filesystem::create_directories(opt.cache_dir, ec);
    try {
      write_fill_cache(path, spheres, info);
    } catch (const std::exception&) {
      // A cache we cannot write only costs time next run.
    }
  }
  return spheres;
}

}  // namespace rheomap
