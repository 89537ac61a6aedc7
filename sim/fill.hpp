#pragma once
// Filling the box: random non-overlapping insertion, then settling under gravity
// with the box at rest. The settled bed is cached by a hash of everything it
// depends on (not the drive), so a sweep settles once.
#include <functional>
#include <string>
#include <vector>

#include "sim/scene.hpp"
#include "sim/setup.hpp"

namespace rheomap {

struct FillInfo {
  bool from_cache = false;
  std::string cache_file;
  double settle_time_s = 0;
  double final_energy_ratio = 0;   // E_kin per sphere / (m g d) when settling stopped
  bool settled = true;             // false: stopped at settle_max_s
  bool lattice_insertion = false;  // random insertion jammed: the spheres started on a loose lattice
  bool weightless = false;         // no gravity: nothing to settle under, the random fill is the start
  std::string cache_set_aside;     // a damaged cached fill that was set aside: what and where (else empty)
  long steps = 0;
  double dt_s = 0;
};

struct FillOptions {
  std::string cache_dir;  // empty: no cache
  std::function<void(double t_s, double energy_ratio)> progress;
  int threads = 1;  // OpenMP threads while settling
};

std::vector<double> sphere_diameters(const Scene& s);
// Non-overlapping positions (container frame): random sequential insertion, or, for fills too
// dense for it, a jittered loose lattice (*lattice set); throws SceneError when neither fits them.
std::vector<SphereState> random_insertion(const Scene& s, bool* lattice = nullptr);
std::vector<SphereState> settle(const Scene& s, std::vector<SphereState> spheres, FillInfo& info, const FillOptions& opt);
// The bed counts as settled from this time on, once its mean kinetic energy a sphere is below
// particles.settle_energy_ratio x m g d: two fall times from the lid, so rest is not the insertion's.
double settle_min_time_s(const Scene& s);
// The spheres a run starts from: explicit, or random + settled (cached).
std::vector<SphereState> initial_spheres(const Scene& s, const FillOptions& opt, FillInfo& info);

std::string fill_cache_key(const Scene& s);
std::string default_cache_dir();

}  // namespace rheomap
