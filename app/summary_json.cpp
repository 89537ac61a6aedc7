#include "summary_json.hpp"

#include <unistd.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

namespace rheomap {

nlohmann::json summary_json(const Scene& s, const RunResult& r) {
  using nlohmann::json;
  const double g = norm(s.gravity_m_s2);
  const double omega = 2 * std::numbers::pi * s.frequency_hz;
  const double d = s.mean_diameter_m();
  json j;
  j["scene"] = s.source;
  j["version"] = kVersion;
  j["status"] = r.status;
  if (r.status != "ok") j["error"] = r.error;
  j["amplitude_m"] = s.amplitude_m;
  j["frequency_hz"] = s.frequency_hz;
  j["gamma"] = g > 0 ? s.amplitude_m * omega * omega / g : 0.0;
  j["shaking_strength"] = g > 0 ? std::pow(s.amplitude_m * omega, 2) / (g * d) : 0.0;
  j["particles"] = r.particles;
  j["threads"] = r.threads;
  j["total_mass_kg"] = r.total_mass_kg;
  j["dt_s"] = r.time_step.dt_s;
  j["time_step"] = {{"rayleigh_time_s", r.time_step.rayleigh_s},
                    {"hertz_contact_time_s", r.time_step.hertz_contact_s},
                    {"design_impact_speed_m_s", r.time_step.impact_speed_m_s},
                    {"limited_by", r.time_step.limited_by}};
  j["stiffness"] = {{"scale", s.stiffness_scale},
                    {"automatic", s.stiffness_automatic},
                    {"fill_scale", s.fill_stiffness_scale},
                    {"overlap_target_over_d", s.overlap_target_over_d},
                    {"max_overlap_over_d", s.max_overlap_over_d}};
  j["steps"] = r.steps;
  j["frames"] = r.frames;
  j["neighbour_list_builds"] = r.neighbour_list_builds;
  j["wall_s"] = r.wall_s;
  j["drive_wall_s"] = r.drive_wall_s;
  j["particle_steps_per_s"] = r.particle_steps_per_s;
  j["energy_balance_residual"] = r.energy_balance_residual;
  j["max_overlap_over_d"] = r.max_overlap_over_d;
  j["max_running_residual"] = {{"value", r.max_running_residual}, {"t_s", r.max_running_residual_t_s}};
  j["hertz_overlap_over_d"] = r.hertz_overlap_over_d;
  j["hertz_overlap_real_over_d"] = r.hertz_overlap_real_over_d;
  j["overlap_by_contact"] = {{"pair_max_over_d", r.max_pair_overlap_over_d},
                             {"pair_hertz_over_d", r.hertz_pair_overlap_over_d},
                             {"wall_max_over_d", r.max_wall_overlap_over_d},
                             {"wall_hertz_over_d", r.hertz_wall_overlap_over_d}};
  j["max_impact_speed_m_s"] = {{"pair", r.totals.max_pair_impact_m_s}, {"wall", r.totals.max_wall_impact_m_s}};
  j["dissipated_per_cycle_J"] = r.dissipated_per_cycle_J;
  j["energy_J"] = {{"wall_work", r.totals.wall_work_J},
                   {"normal_damping", r.totals.normal_damping_J},
                   {"tangential_damping", r.totals.tangential_damping_J},
                   {"sliding", r.totals.sliding_J},
                   {"rolling", r.totals.rolling_J},
                   {"stiffening", r.totals.tangential_stiffening_J},
                   {"dissipated", r.totals.dissipated_J()},
                   {"stored_start", r.stored_start.total_J()},
                   {"stored_end", r.stored_end.total_J()},
                   {"kinetic_end", r.stored_end.kinetic_J},
                   {"rotational_end", r.stored_end.rotational_J},
                   {"gravitational_end", r.stored_end.gravitational_J},
                   {"elastic_end", r.stored_end.elastic_J}};
  j["fill"] = {{"kind", s.fill},
               {"from_cache", r.fill.from_cache},
               {"cache_file", r.fill.cache_file},
               {"settle_time_s", r.fill.settle_time_s},
               {"settled", r.fill.settled},
               {"insertion", r.fill.lattice_insertion ? "lattice" : "random"},
               {"final_energy_ratio", r.fill.final_energy_ratio}};
  j["active"] = r.active;
  std::vector<std::string> warnings;
  if (!r.fill.settled) warnings.push_back("the bed had not settled at particles.settle_max_s");
  // Real spheres overlap as Hertz says for the real moduli: beyond that (and 1 % of d) the
  // reduced stiffness shows in the results.
  const double overlap_bound = std::max(0.01, 1.25 * r.hertz_overlap_real_over_d);
  j["overlap_warning_over_d"] = overlap_bound;
  if (r.max_overlap_over_d > overlap_bound) {
    char b[256];
    std::snprintf(b, sizeof b,
                  "largest overlap %.2f %% of d, above %.2f %% (the larger of 1 %% and 1.25 x Hertz for the real materials): "
                  "results depend on the reduced stiffness (raise numerics.stiffness_scale)",
                  100 * r.max_overlap_over_d, 100 * overlap_bound);
    warnings.push_back(b);
  }
  j["warnings"] = warnings;
  return j;
}

void write_json_atomically(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    if (!out) throw std::runtime_error(path + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace rheomap
