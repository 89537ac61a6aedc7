#include "maps/sweep/sweep_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "maps/sweep/refined_sweep.hpp"
#include "maps/sweep/sweep_manifest.hpp"
#include "maps/sweep/sweep_pool.hpp"

namespace rheomap {
namespace fs = std::filesystem;

bool SweepTable::Point::has_psi() const { return std::isfinite(psi); }

namespace {
// The points a refined map did not run read the label and psi of the cell around them.
void infer_points(SweepTable& t, const RefineSettings& s, const fs::path& dir) {
  t.refined = true;
  const int na = static_cast<int>(t.axes[0].values.size()), nb = static_cast<int>(t.axes[1].values.size());
  if (static_cast<int>(t.points.size()) != na * nb) return;
  std::vector<PlanePoint> known;
  for (const auto& q : t.points) known.push_back(plane_point(q.summary, q.replicas, point_done(dir / q.folder)));
  const auto at = [&](int i, int j) { return known.at(static_cast<std::size_t>(i) * nb + j); };
  const RefinedPlan plan = plan_refinement(na, nb, s, at);
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) {
      SweepTable::Point& q = t.points[static_cast<std::size_t>(i) * nb + j];
      if (q.summary || plan.leaf_of[static_cast<std::size_t>(i) * nb + j] < 0) continue;
      const InferredPoint p = infer(plan, i, j, at);
      q.inferred = true;
      q.phase = phase_from_name(p.label);
      q.psi = p.psi;
    }
}
}  // namespace

SweepTable read_sweep_table(const fs::path& dir) {
  const auto manifest = SweepManifest::read(dir);
  if (!manifest) throw std::runtime_error(dir.string() + ": no sweep.json (not a sweep folder)");
  SweepTable t;
  for (const auto& a : manifest->axes) t.axes.push_back({a.key, a.values, a.labels});
  for (const auto& p : manifest->points) {
    SweepTable::Point q;
    q.index = p.index;
    q.folder = p.folder;
    q.values = p.values;
    q.psi = std::numeric_limits<double>::quiet_NaN();
    q.summary = RunSummary::read(RunSummary::in(dir / q.folder));  // a summary being written: the point counts as not run
    if (q.summary) {
      q.failed = q.summary->failed();
      if (!q.failed) q.phase = q.summary->phase();
      if (const auto psi = q.summary->psi()) q.psi = *psi;
    }
    q.replicas = ReplicaPool::read(dir / q.folder);
    t.points.push_back(std::move(q));
  }
  if (manifest->refine && t.axes.size() == 2) infer_points(t, *manifest->refine, dir);
  return t;
}

std::vector<int> SweepTable::ranked_by_psi() const {
  std::vector<int> order;
  for (std::size_t q = 0; q < points.size(); ++q)
    if (points[q].has_psi() && !points[q].inferred) order.push_back(static_cast<int>(q));  // ranked: what was run
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return points[a].psi > points[b].psi; });
  return order;
}

namespace {
std::string number_text(const std::optional<double>& x) {
  if (!x) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", *x);
  return b;
}
}  // namespace

namespace {
// The order parameters as sweep.csv's columns: Gamma and S are columns of their own already, and the
// motion's period (the label's) is not run control's period of the wall work, which may differ.
struct OrderColumn {
  std::string name, column;
};
const std::vector<OrderColumn>& order_columns() {
  static const std::vector<OrderColumn> columns = [] {
    std::vector<OrderColumn> c;
    for (const auto& name : RunSummary::order_parameter_names()) {
      if (name == "gamma" || name == "shaking_strength") continue;
      c.push_back({name, name == "period_cycles" ? "motion_period_cycles" : name});
    }
    return c;
  }();
  return columns;
}
}  // namespace

void write_sweep_csv(const fs::path& dir, const SweepTable& t) {
  const std::vector<int> ranked = t.ranked_by_psi();
  std::vector<int> rank(t.points.size(), 0);
  for (std::size_t r = 0; r < ranked.size(); ++r) rank[ranked[r]] = static_cast<int>(r) + 1;
  std::ofstream csv(dir / (std::string(SweepTable::kCsvName) + ".tmp"));
  csv << "point";
  for (const auto& a : t.axes) csv << "," << a.key;
  // Gamma and S as measured, unless an axis is one already (its column holds them).
  const auto axis_is = [&](const char* key) {
    return std::any_of(t.axes.begin(), t.axes.end(), [&](const SweepTable::Axis& a) { return a.key == key; });
  };
  const bool gamma_column = !axis_is("gamma"), s_column = !axis_is("shaking_strength");
  if (gamma_column) csv << ",gamma";
  if (s_column) csv << ",shaking_strength";
  csv << ",phase,specific_damping_capacity,loss_factor,dissipated_per_cycle_J,"
         "energy_balance_residual,psi_rank,high_damping_suspended,wall_s,status,stiffness_scale,cycles,"
         "stationary_from_cycle,period_cycles,psi_stationary,psi_half_width_95,two_levels,stop_reason,psi_reported,"
         "replicas,psi_replicas_mean,psi_replicas_half_width_95,psi_replicas_spread,states,multistable,lid_contact,start";
  for (const auto& c : order_columns()) csv << "," << c.column;
  csv << "\n";
  const std::string no_order_parameters(order_columns().size(), ',');
  for (std::size_t q = 0; q < t.points.size(); ++q) {
    const auto& p = t.points[q];
    csv << p.folder;
    for (std::size_t a = 0; a < p.values.size(); ++a)
      if (t.axes[a].labels.empty())
        csv << "," << p.values[a];
      else
        csv << "," << t.axes[a].text(p.values[a]);
    if (!p.summary) {  // not run: a refined map's inferred phase and psi, or nothing yet
      csv << (gamma_column ? "," : "") << (s_column ? "," : "") << "," << (p.inferred && p.phase ? phase_name(*p.phase) : "") << ","
          << (p.inferred && p.has_psi() ? number_text(p.psi) : "") << ",,,," << (rank[q] ? std::to_string(rank[q]) : "") << ","
          << (is_high_damping_suspended(p.phase) ? "yes" : "no") << ",," << (p.inferred ? "inferred" : "missing") << ",,,,,,,,,"
          << (p.inferred && p.has_psi() ? number_text(p.psi) : "") << ",,,,,,,," << no_order_parameters << "\n";
      continue;
    }
    const RunSummary& j = *p.summary;
    const auto label = j.phase();
    if (gamma_column) csv << "," << number_text(j.gamma());
    if (s_column) csv << "," << number_text(j.shaking_strength());
    csv << "," << (label ? phase_name(*label) : "")
        << "," << number_text(j.psi()) << "," << number_text(j.loss_factor()) << "," << number_text(j.dissipated_per_cycle_J())
        << "," << number_text(j.energy_balance_residual()) << "," << (rank[q] ? std::to_string(rank[q]) : "") << ","
        << (is_high_damping_suspended(p.phase) ? "yes" : "no") << "," << number_text(j.wall_s()) << "," << j.status() << ","
        << number_text(j.stiffness_scale());
    if (const auto cs = j.cycle_series())
      csv << "," << cs->cycles << "," << cs->stationary_from_cycle << "," << cs->period_cycles << "," << number_text(cs->psi)
          << "," << number_text(cs->psi_half_width) << "," << (cs->levels.two_levels ? "yes" : "no");
    else
      csv << ",,,,,,";
    csv << "," << j.stop_reason() << "," << j.psi_reported();
    if (p.replicas) {
      const ReplicaPool& r = *p.replicas;
      csv << "," << r.beds.size() << "," << number_text(r.psi_mean) << ","
          << (r.psi_half_width_95 >= 0 ? number_text(r.psi_half_width_95) : "") << "," << number_text(r.psi_spread) << ",\""
          << r.states_text() << "\"," << (r.multistable() ? "yes" : "no");
    } else {
      csv << ",1,,,,,";
    }
    csv << "," << (j.lid_contact() ? "yes" : "no");
    // A warm start's point by its folder in the sweep (the run it began from), else the settled bed.
    const std::string from = j.started_from();
    const fs::path run_dir = fs::path(from).parent_path();
    csv << "," << (from.ends_with(".h5") && fs::exists(run_dir) ? fs::relative(run_dir, dir).string() : from);
    for (const auto& c : order_columns()) csv << "," << number_text(j.order_parameter(c.name));
    csv << "\n";
  }
  csv.close();
  fs::rename(dir / (std::string(SweepTable::kCsvName) + ".tmp"), dir / SweepTable::kCsvName);
}

bool is_drive_axis(const std::string& key) { return key.starts_with("drive.") || key == "gamma" || key == "shaking_strength"; }

bool design_sweep(const SweepTable& t) {
  return std::any_of(t.axes.begin(), t.axes.end(), [](const SweepTable::Axis& a) { return !is_drive_axis(a.key); });
}

SweepPlane sweep_plane(const SweepTable& t, int i3) {
  const int n = static_cast<int>(t.axes.size());
  if (n < 1 || n > 3) throw std::runtime_error("a map needs one to three grid axes");
  auto find = [&](const char* key) {
    for (int a = 0; a < n; ++a)
      if (t.axes[a].key == key) return a;
    return -1;
  };
  SweepPlane p;
  p.ax = 0, p.az = n == 1 ? -1 : 1;  // one axis: a line of points, one row
  if (const int a = find("drive.amplitude_m"), f = find("drive.frequency_hz"); a >= 0 && f >= 0)
    p.ax = a, p.az = f;
  else if (const int g = find("gamma"), s = find("shaking_strength"); g >= 0 && s >= 0)
    p.ax = g, p.az = s;
  if (n == 3) p.a3 = 3 - p.ax - p.az, p.i3 = i3;
  p.nx = static_cast<int>(t.axes[p.ax].values.size());
  p.nz = p.az < 0 ? 1 : static_cast<int>(t.axes[p.az].values.size());
  p.point.assign(static_cast<std::size_t>(p.nx) * p.nz, -1);
  // A point's grid indices from its number: the last axis varies fastest.
  for (std::size_t q = 0; q < t.points.size(); ++q) {
    int rest = t.points[q].index;
    std::vector<int> idx(n);
    for (int a = n; a-- > 0;) {
      const int size = static_cast<int>(t.axes[a].values.size());
      idx[a] = rest % size;
      rest /= size;
    }
    if (p.a3 >= 0 && idx[p.a3] != i3) continue;
    p.point[static_cast<std::size_t>(p.az < 0 ? 0 : idx[p.az]) * p.nx + idx[p.ax]] = static_cast<int>(q);
  }
  return p;
}

double axis_scale(const std::string& key) { return key.ends_with("_m") || key.find("_m[") != std::string::npos ? 1e3 : 1.0; }

std::string SweepTable::Axis::text(double v) const {
  const auto k = static_cast<std::size_t>(v);
  if (!labels.empty()) return k < labels.size() ? labels[k] : "?";
  char b[32];
  std::snprintf(b, sizeof b, axis_scale(key) != 1.0 ? "%.3g" : "%.6g", v * axis_scale(key));  // counts in full
  return b;
}

}  // namespace rheomap
