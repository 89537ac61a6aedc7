#pragma once
// Helpers for physics tests: scenes from TOML text, systems with the automatic step.
#include <cstdio>
#include <string>

#include "sim/run.hpp"
#include "sim/scene.hpp"
#include "sim/setup.hpp"
#include "sim/system.hpp"
#include "sim/time_step.hpp"

namespace rheomap::test {

inline Scene scene_from(const std::string& toml, const std::vector<std::string>& overrides = {}) {
  return load_scene_text(toml, "test.toml", overrides);
}

// A system for the scene with the automatic time step for impacts at `impact_speed`.
inline System system_for(const Scene& s, double impact_speed_m_s) {
  const TimeStep ts = choose_time_step(s, impact_speed_m_s);
  return make_system(s, explicit_spheres(s), ts.dt_s);
}

inline std::size_t slot_of(const System& sys, int id) {
  for (std::size_t k = 0; k < sys.p.n; ++k)
    if (sys.p.id[k] == id) return k;
  return sys.p.n;
}

// Total mechanical energy at the current synchronised time (call between the two half steps).
inline double total_energy(const System& sys) { return sys.stored_energy().total_J(); }

// Materials written out so tests compute their expectations from the numbers, not the code.
constexpr double kSteelE = 2.0e11, kSteelNu = 0.3, kSteelRho = 7800;
constexpr double kPerspexE = 3.3e9, kPerspexNu = 0.35;

// A column of ten touching spheres falling from near the lid: its bottom sphere is pressed into the
// floor beyond the two-body overlap the automatic stiffness is chosen for (target 4 % of d here).
inline std::string falling_column(const std::string& numerics) {
  std::string t =
      "[container]\nsize_m = [0.006, 0.006, 0.05]\n[drive]\namplitude_m = 0.0\nfrequency_hz = 40.0\ncycles = 8\n"
      "record_cycles = 0\n[particles]\nfill = \"explicit\"\n";
  for (int i = 0; i < 10; ++i) {
    char b[120];
    std::snprintf(b, sizeof b, "[[particles.explicit]]\nposition_m = [0.003, 0.003, %g]\n", 0.0305 + 0.002 * i);
    t += b;
  }
  return t + "[numerics]\noverlap_target_over_d = 0.04\n" + numerics;
}

}  // namespace rheomap::test
