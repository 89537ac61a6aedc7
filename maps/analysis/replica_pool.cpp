#include "maps/analysis/replica_pool.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "maps/analysis/damping.hpp"
#include "maps/analysis/json_file.hpp"
#include "maps/analysis/phase.hpp"
#include "maps/analysis/run_summary.hpp"
#include "sim/cycle_statistics.hpp"

namespace rheomap {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
void mean_and_spread(const std::vector<double>& x, double& mean, double& spread) {
  const MeanSpread m = rheomap::mean_spread(x);
  mean = m.mean, spread = m.spread;
}

ReplicaPool::State state_of(std::string name, const std::vector<double>& psi, std::size_t total) {
  ReplicaPool::State s;
  s.name = std::move(name);
  s.beds = static_cast<int>(psi.size());
  s.fraction = total ? static_cast<double>(psi.size()) / static_cast<double>(total) : 0.0;
  mean_and_spread(psi, s.psi_mean, s.psi_spread);
  return s;
}

std::string psi_name(double psi) {
  char b[48];
  std::snprintf(b, sizeof b, "psi ~ %.3g", psi);
  return b;
}
}  // namespace

fs::path ReplicaPool::replica_dir(const fs::path& point_dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "replica_%02d", k);
  return point_dir / name;
}

std::optional<double> psi_cluster_cut(const std::vector<ReplicaPool::Bed>& beds) {
  if (beds.size() < 2) return std::nullopt;
  std::vector<double> psi;
  double widest_interval = 0;
  for (const auto& b : beds) psi.push_back(b.psi), widest_interval = std::max(widest_interval, b.psi_half_width);
  std::sort(psi.begin(), psi.end());
  std::size_t gap_at = 1;
  for (std::size_t k = 1; k < psi.size(); ++k)
    if (psi[k] - psi[k - 1] > psi[gap_at] - psi[gap_at - 1]) gap_at = k;
  double m_lo, s_lo, m_hi, s_hi;
  mean_and_spread({psi.begin(), psi.begin() + static_cast<long>(gap_at)}, m_lo, s_lo);
  mean_and_spread({psi.begin() + static_cast<long>(gap_at), psi.end()}, m_hi, s_hi);
  const double gap = psi[gap_at] - psi[gap_at - 1];
  // Apart by more than what is measured: with single beds and no intervals there is nothing to compare.
  const double scale = std::max({s_lo, s_hi, widest_interval});
  if (!(scale > 0 && gap > 4 * scale)) return std::nullopt;
  return 0.5 * (psi[gap_at] + psi[gap_at - 1]);
}

ReplicaPool ReplicaPool::of(const fs::path& point_dir, int asked) {
  ReplicaPool p;
  p.asked = asked;
  for (int k = 0; k < asked; ++k) {
    const fs::path dir = k == 0 ? point_dir : replica_dir(point_dir, k);
    const auto s = RunSummary::read(RunSummary::in(dir));
    if (!s || s->failed() || !s->analysed() || !s->psi()) continue;
    Bed b;
    b.folder = k == 0 ? "." : dir.filename().string();
    b.phase = s->phase() ? phase_name(*s->phase()) : "";
    b.psi = *s->psi();
    b.psi_half_width = s->psi_half_width().value_or(-1.0);
    b.stop_reason = s->stop_reason();
    b.cycles = s->cycles_run();
    p.beds.push_back(b);
  }
  std::vector<double> psi;
  for (const auto& b : p.beds) psi.push_back(b.psi);
  mean_and_spread(psi, p.psi_mean, p.psi_spread);
  if (psi.size() >= 2)
    p.psi_half_width_95 =
        student_t_975(static_cast<int>(psi.size()) - 1) * p.psi_spread / std::sqrt(static_cast<double>(psi.size()));
  std::map<std::string, std::vector<double>> by_phase;
  for (const auto& b : p.beds) by_phase[b.phase].push_back(b.psi);
  for (const auto& [name, v] : by_phase) p.phases.push_back(state_of(name, v, p.beds.size()));
  std::stable_sort(p.phases.begin(), p.phases.end(), [](const State& a, const State& b) { return a.beds > b.beds; });
  if (const auto cut = psi_cluster_cut(p.beds)) {
    std::vector<double> lo, hi;
    for (double v : psi) (v < *cut ? lo : hi).push_back(v);
    State l = state_of("", lo, psi.size()), h = state_of("", hi, psi.size());
    l.name = psi_name(l.psi_mean), h.name = psi_name(h.psi_mean);
    p.psi_states = {l, h};
  } else if (!psi.empty()) {
    p.psi_states = {state_of(psi_name(p.psi_mean), psi, psi.size())};
  }
  return p;
}

std::string ReplicaPool::states_text() const {
  std::string t;
  char b[96];
  for (const auto& s : phases) {
    std::snprintf(b, sizeof b, "%s%s %.2g", t.empty() ? "" : "; ", s.name.c_str(), s.fraction);
    t += b;
  }
  if (psi_states.size() > 1) {
    t += " | ";
    for (std::size_t k = 0; k < psi_states.size(); ++k) {
      std::snprintf(b, sizeof b, "%s%s %.2g", k ? "; " : "", psi_states[k].name.c_str(), psi_states[k].fraction);
      t += b;
    }
  }
  return t;
}

namespace {
json state_json(const ReplicaPool::State& s) {
  return {{"name", s.name}, {"beds", s.beds}, {"fraction", s.fraction}, {"psi_mean", s.psi_mean}, {"psi_spread", s.psi_spread}};
}
ReplicaPool::State state_from(const json& j) {
  ReplicaPool::State s;
  s.name = j.value("name", ""), s.beds = j.value("beds", 0), s.fraction = j.value("fraction", 0.0);
  s.psi_mean = j.value("psi_mean", 0.0), s.psi_spread = j.value("psi_spread", 0.0);
  return s;
}
}  // namespace

void ReplicaPool::write(const fs::path& point_dir) const {
  json j;
  j["replicas_asked"] = asked;
  j["replicas_pooled"] = beds.size();
  j["beds"] = json::array();
  for (const auto& b : beds)
    j["beds"].push_back({{"folder", b.folder},
                         {"phase", b.phase},
                         {"psi", b.psi},
                         {"psi_half_width_95", b.psi_half_width >= 0 ? json(b.psi_half_width) : json(nullptr)},
                         {"stop_reason", b.stop_reason},
                         {"cycles", b.cycles}});
  j["psi"] = {{"mean", psi_mean},
              {"spread", psi_spread},
              {"half_width_95", psi_half_width_95 >= 0 ? json(psi_half_width_95) : json(nullptr)}};
  j["states_by_phase"] = json::array();
  for (const auto& s : phases) j["states_by_phase"].push_back(state_json(s));
  j["states_by_psi"] = json::array();
  for (const auto& s : psi_states) j["states_by_psi"].push_back(state_json(s));
  j["multistable"] = multistable();
  j["states"] = states_text();
  write_json_atomically(in(point_dir), j);
}

std::optional<ReplicaPool> ReplicaPool::read(const fs::path& point_dir) {
  const auto j = read_json_file(in(point_dir));
  if (!j || !j->is_object()) return std::nullopt;
  ReplicaPool p;
  p.asked = j->value("replicas_asked", 1);
  if (j->contains("beds"))
    for (const auto& b : (*j)["beds"]) {
      Bed d;
      d.folder = b.value("folder", ""), d.phase = b.value("phase", ""), d.psi = b.value("psi", 0.0);
      d.psi_half_width =
          b.contains("psi_half_width_95") && b["psi_half_width_95"].is_number() ? b["psi_half_width_95"].get<double>() : -1;
      d.stop_reason = b.value("stop_reason", ""), d.cycles = b.value("cycles", 0);
      p.beds.push_back(d);
    }
  if (j->contains("psi")) {
    const json& s = (*j)["psi"];
    p.psi_mean = s.value("mean", 0.0), p.psi_spread = s.value("spread", 0.0);
    p.psi_half_width_95 = s.contains("half_width_95") && s["half_width_95"].is_number() ? s["half_width_95"].get<double>() : -1;
  }
  if (j->contains("states_by_phase"))
    for (const auto& s : (*j)["states_by_phase"]) p.phases.push_back(state_from(s));
  if (j->contains("states_by_psi"))
    for (const auto& s : (*j)["states_by_psi"]) p.psi_states.push_back(state_from(s));
  return p;
}

}  // namespace rheomap
