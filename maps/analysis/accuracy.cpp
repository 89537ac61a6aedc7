#include "maps/analysis/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "maps/analysis/fields_file.hpp"
#include "maps/analysis/run_summary.hpp"
#include "sim/h5.hpp"

namespace rheomap {

int accuracy_reference(const std::vector<AccuracySetting>& s) {
  int best = -1;
  for (int k = 0; k < static_cast<int>(s.size()); ++k) {
    if (!s[k].ok || s[k].twin) continue;
    if (best < 0 || s[k].stiffness_scale > s[best].stiffness_scale ||
        (s[k].stiffness_scale == s[best].stiffness_scale && s[k].step_scale < s[best].step_scale))
      best = k;
  }
  return best;
}

void compare_to_reference(std::vector<AccuracySetting>& s, int reference) {
  if (reference < 0) return;
  const AccuracySetting& r = s[reference];
  const double peak = *std::max_element(r.phi_profile.begin(), r.phi_profile.end());
  for (auto& x : s) {
    if (!x.ok) continue;
    x.psi_error = r.psi != 0 ? std::fabs(x.psi - r.psi) / std::fabs(r.psi) : std::fabs(x.psi);
    x.height_error = std::fabs(x.mean_height_m - r.mean_height_m) / r.mean_height_m;
    double sum = 0;
    const std::size_t n = std::min(x.phi_profile.size(), r.phi_profile.size());
    for (std::size_t k = 0; k < n; ++k) sum += std::pow(x.phi_profile[k] - r.phi_profile[k], 2);
    x.profile_error = n && peak > 0 ? std::sqrt(sum / n) / peak : 0;
    x.phase_changed = x.phase != r.phase;
  }
}

int cheapest_within(const std::vector<AccuracySetting>& s, double tol) {
  int best = -1;
  for (int k = 0; k < static_cast<int>(s.size()); ++k) {
    const auto& x = s[k];
    if (!x.ok || x.twin || x.phase_changed || x.psi_error > tol || x.height_error > tol || x.profile_error > tol) continue;
    if (best < 0 || x.wall_s < s[best].wall_s) best = k;
  }
  return best;
}

double run_to_run_spread(const std::vector<AccuracySetting>& s) {
  for (const auto& x : s)
    if (x.twin && x.ok) return x.psi_error;
  return -1;
}

double profile_centroid_m(const std::vector<double>& phi, double dz_m) {
  double m = 0, mz = 0;
  for (std::size_t k = 0; k < phi.size(); ++k)
    if (std::isfinite(phi[k])) m += phi[k], mz += phi[k] * (k + 0.5) * dz_m;
  return m > 0 ? mz / m : 0;
}

AccuracySetting read_accuracy_setting(const std::filesystem::path& dir, double stiffness, double step) {
  AccuracySetting a;
  a.stiffness_scale = stiffness, a.step_scale = step, a.folder = dir.filename().string();
  if (!std::filesystem::exists(RunSummary::in(dir))) {
    a.failure = "no summary.json";
    return a;
  }
  const auto j = RunSummary::read(RunSummary::in(dir));
  if (!j) return a;
  if (j->failed()) {
    a.failure = j->error();
    a.max_overlap_over_d = j->max_overlap_over_d().value_or(0.0);
    return a;
  }
  if (!j->analysed() || !j->psi() || !j->phase()) {
    a.failure = "not analysed (no phase or psi in summary.json)";
    return a;
  }
  a.psi = *j->psi();
  const MeanSpread de = j->dissipated_over_cycles();
  a.psi_standard_error = de.mean != 0 ? std::fabs(a.psi) * de.spread / std::fabs(de.mean) / std::sqrt(de.cycles) : 0;
  a.phase = *j->phase();
  a.wall_s = j->drive_wall_s().value_or(j->wall_s().value_or(0.0));  // settling is cached: not a cost per run
  a.dt_s = j->dt_s().value_or(0.0);
  a.max_overlap_over_d = j->max_overlap_over_d().value_or(0.0), a.residual = j->energy_balance_residual().value_or(0.0);
  try {
    const FieldsFile f = FieldsFile::read(FieldsFile::in(dir));
    a.phi_profile = f.profiles.at("packing_fraction");
    a.mean_height_m = profile_centroid_m(a.phi_profile, f.dz_m);
  } catch (const h5::Error&) {
    return a;
  }
  a.ok = true;
  return a;
}

void write_accuracy_csv(const std::filesystem::path& file, const std::vector<AccuracySetting>& s, int ref) {
  std::ofstream csv(file.string() + ".tmp");
  csv << "stiffness_scale,step_scale,dt_s,wall_s,psi,psi_standard_error,psi_error,mean_height_mm,height_error,"
         "profile_error,phase,phase_changed,max_overlap_over_d,energy_balance_residual,folder,role\n";
  for (const auto& x : s) {
    const char* role = x.twin ? "twin" : &x == &s[ref] ? "reference" : "ladder";
    char b[512];
    std::snprintf(b, sizeof b, "%g,%g,%.6g,%.4g,%.6g,%.3g,%.4g,%.5g,%.4g,%.4g,%s,%s,%.4g,%.3g,%s,%s\n", x.stiffness_scale,
                  x.step_scale, x.dt_s, x.wall_s, x.psi, x.psi_standard_error, x.psi_error, 1e3 * x.mean_height_m, x.height_error,
                  x.profile_error, x.ok ? phase_name(x.phase).c_str() : "failed", x.phase_changed ? "yes" : "no",
                  x.max_overlap_over_d, x.residual, x.folder.c_str(), role);
    csv << b;
  }
  csv.close();
  std::filesystem::rename(file.string() + ".tmp", file);
}

}  // namespace rheomap
