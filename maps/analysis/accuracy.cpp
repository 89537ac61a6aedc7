#include "maps/analysis/accuracy.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "maps/analysis/fields_file.hpp"
#include "maps/analysis/run_summary.hpp"
#include "sim/h5.hpp"
#include "sim/run_control.hpp"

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
  const double peak = r.phi_profile.empty() ? 0 : *std::max_element(r.phi_profile.begin(), r.phi_profile.end());
  for (auto& x : s) {
    if (!x.ok) continue;
    x.psi_error = r.psi != 0 ? std::fabs(x.psi - r.psi) / std::fabs(r.psi) : std::fabs(x.psi);
    x.phase_changed = x.phase != r.phase;
    if (x.profile_kept || r.profile_kept) {  // only the kept errors stand, where they were taken against this reference
      if (x.kept_reference != r.folder) x.height_error = x.profile_error = std::nan("");  // unknown: no tolerance accepts it
      continue;
    }
    x.height_error = std::fabs(x.mean_height_m - r.mean_height_m) / r.mean_height_m;
    double sum = 0;
    const std::size_t n = std::min(x.phi_profile.size(), r.phi_profile.size());
    for (std::size_t k = 0; k < n; ++k) sum += std::pow(x.phi_profile[k] - r.phi_profile[k], 2);
    x.profile_error = n && peak > 0 ? std::sqrt(sum / n) / peak : 0;
  }
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Within: return "within";
    case Verdict::Outside: return "outside";
    case Verdict::Unresolved: return "unresolved";
    case Verdict::Failed: return "failed";
  }
  return "failed";
}

AccuracyRule judge_settings(std::vector<AccuracySetting>& s, int reference, double tol, double psi_floor, int replica_beds,
                            double replica_spread) {
  AccuracyRule rule;
  if (reference < 0) return rule;
  const AccuracySetting& r = s[reference];
  RunControlSpec rc;
  rc.tolerance = tol, rc.psi_floor = psi_floor;
  rule.psi_tolerance = psi_tolerance(rc, r.psi);
  if (replica_beds >= 2) {
    rule.bed_spread = replica_spread, rule.spread_beds = replica_beds;
  } else {
    for (const auto& x : s)
      if (x.twin && x.ok) rule.bed_spread = std::fabs(x.psi - r.psi) / std::sqrt(2.0), rule.spread_beds = 2;
  }
  for (auto& x : s) {
    if (!x.ok)
      x.verdict = Verdict::Failed;
    else if (!rule.resolved())
      x.verdict = Verdict::Unresolved;
    else
      x.verdict =
          std::fabs(x.psi - r.psi) <= rule.psi_tolerance && x.height_error <= tol && x.profile_error <= tol && !x.phase_changed
              ? Verdict::Within
              : Verdict::Outside;
  }
  return rule;
}

int cheapest_within(const std::vector<AccuracySetting>& s) {
  int best = -1;
  for (int k = 0; k < static_cast<int>(s.size()); ++k) {
    const auto& x = s[k];
    if (x.twin || x.verdict != Verdict::Within) continue;
    if (best < 0 || x.steps < s[best].steps) best = k;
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

AccuracySetting read_accuracy_setting(const std::filesystem::path& dir, double stiffness, double step, const KeptProfiles& kept) {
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
  a.cpu_s = j->process_cpu_s().value_or(-1.0);
  a.steps = j->steps().value_or(0.0);
  a.dt_s = j->dt_s().value_or(0.0);
  a.max_overlap_over_d = j->max_overlap_over_d().value_or(0.0), a.residual = j->energy_balance_residual().value_or(0.0);
  const auto same = [](double u, double v) { return std::fabs(u - v) <= 1e-5 * std::fabs(v); };  // the table's %g
  if (const auto row = kept.by_folder.find(a.folder);  // what stands where the reference's profile is not here
      row != kept.by_folder.end() && same(row->second.stiffness_scale, stiffness) && same(row->second.step_scale, step)) {
    a.mean_height_m = row->second.mean_height_m, a.height_error = row->second.height_error;
    a.profile_error = row->second.profile_error, a.kept_reference = kept.reference;
    if (!std::filesystem::exists(FieldsFile::in(dir))) {
      a.profile_kept = a.ok = true;
      return a;
    }
  }
  try {
    const FieldsFile f = FieldsFile::read(FieldsFile::in(dir));
    a.phi_profile = f.profiles.at("packing_fraction");
    a.mean_height_m = profile_centroid_m(a.phi_profile, f.dz_m);
  } catch (const h5::Error&) {
    a.failure = kNoProfile;
    return a;
  }
  a.ok = true;
  return a;
}

namespace {
// accuracy.csv's columns, in order: the writer's header and the names the reader looks up.
constexpr const char* kColumns[] = {"stiffness_scale", "step_scale", "dt_s", "wall_s", "psi", "psi_standard_error", "psi_error",
                                    "mean_height_mm", "height_error", "profile_error", "phase", "phase_changed",
                                    "max_overlap_over_d", "energy_balance_residual", "folder", "role", "verdict", "cpu_s", "steps"};
constexpr const char* kReferenceRole = "reference";  // the role column's word for the reference
enum Column { kStiffness = 0, kStep = 1, kHeight = 7, kHeightError = 8, kProfileError = 9, kFolder = 14, kRole = 15, kVerdict = 16 };
}  // namespace

void write_accuracy_csv(const std::filesystem::path& file, const std::vector<AccuracySetting>& s, int ref) {
  std::ofstream csv(file.string() + ".tmp");
  for (const char* c : kColumns) csv << (c == kColumns[0] ? "" : ",") << c;
  csv << "\n";
  for (const auto& x : s) {
    const char* role = x.twin ? "twin" : &x == &s[ref] ? kReferenceRole : "ladder";
    char cpu_b[32] = "";
    if (x.cpu_s >= 0) std::snprintf(cpu_b, sizeof cpu_b, "%.4g", x.cpu_s);
    const std::string cpu = cpu_b;
    char b[512];
    std::snprintf(b, sizeof b, "%g,%g,%.6g,%.4g,%.6g,%.3g,%.4g,%.5g,%.4g,%.4g,%s,%s,%.4g,%.3g,%s,%s,%s,%s,%.0f\n", x.stiffness_scale,
                  x.step_scale, x.dt_s, x.wall_s, x.psi, x.psi_standard_error, x.psi_error, 1e3 * x.mean_height_m, x.height_error,
                  x.profile_error, x.ok ? phase_name(x.phase).c_str() : "failed", x.phase_changed ? "yes" : "no",
                  x.max_overlap_over_d, x.residual, x.folder.c_str(), role, verdict_name(x.verdict),
                  cpu.c_str(), x.steps);
    csv << b;
  }
  csv.close();
  std::filesystem::rename(file.string() + ".tmp", file);
}

KeptProfiles read_kept_profiles(const std::filesystem::path& file) {
  KeptProfiles out;
  std::ifstream csv(file);
  std::string line;
  if (!std::getline(csv, line)) return out;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    return cells;
  };
  const std::vector<std::string> header = split(line);
  auto column = [&](Column c) {
    const auto at = std::find(header.begin(), header.end(), kColumns[c]);
    return at == header.end() ? -1 : static_cast<int>(at - header.begin());
  };
  const int stiffness = column(kStiffness), step = column(kStep), height = column(kHeight), height_error = column(kHeightError),
            profile_error = column(kProfileError), folder = column(kFolder), role = column(kRole), verdict = column(kVerdict);
  if (std::min({stiffness, step, height, height_error, profile_error, folder}) < 0) return out;
  const int last = std::max({stiffness, step, height, height_error, profile_error, folder, role, verdict});
  auto number = [](const std::string& cell, double& v) {  // the whole cell, a finite number
    const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
    return error == std::errc() && end == cell.data() + cell.size() && std::isfinite(v);
  };
  while (std::getline(csv, line)) {
    const std::vector<std::string> row = split(line);
    if (static_cast<int>(row.size()) <= last || (verdict >= 0 && row[verdict] == verdict_name(Verdict::Failed))) continue;
    KeptProfile k;
    double height_mm = 0;
    if (!number(row[stiffness], k.stiffness_scale) || !number(row[step], k.step_scale) || !number(row[height], height_mm) ||
        !number(row[height_error], k.height_error) || !number(row[profile_error], k.profile_error))
      continue;
    k.mean_height_m = 1e-3 * height_mm;
    out.by_folder[row[folder]] = k;
    if (role >= 0 && row[role] == kReferenceRole) out.reference = row[folder];
  }
  return out;
}

}  // namespace rheomap
