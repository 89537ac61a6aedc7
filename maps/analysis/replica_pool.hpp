#pragma once
// replicas.json (docs/design.md section 5): a point's independent beds (the run in the point's folder
// and its replica_K folders, insertion seeds seed + K) pooled: psi over the beds with its spread, and
// the states found, by phase label and by psi where two clusters are clearly apart, each with its
// fraction. The one place that names its keys.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rheomap {

class RunSummary;

struct ReplicaPool {
  static constexpr const char* kFileName = "replicas.json";
  static std::filesystem::path in(const std::filesystem::path& point_dir) { return point_dir / kFileName; }
  // Replica k's folder (k >= 1; replica 0 is the point's own run): replica_01, replica_02, ...
  static std::filesystem::path replica_dir(const std::filesystem::path& point_dir, int k);

  struct Bed {
    std::string folder;  // relative to the point's
    std::string phase;
    double psi = 0, psi_half_width = -1;  // -1: no interval
    std::string stop_reason;
    int cycles = 0;
  };
  struct State {
    std::string name;  // a phase label, or "psi ~ 0.234"
    int beds = 0;
    double fraction = 0;
    double psi_mean = 0, psi_spread = 0;  // over its beds
  };
  int asked = 1;  // run_control.replicas
  std::vector<Bed> beds;
  double psi_mean = 0, psi_spread = 0;  // over the beds (spread: standard deviation, 0 for one)
  double psi_half_width_95 = -1;        // t s / sqrt(n), -1 below two beds
  std::vector<State> phases;            // by label, the most frequent first
  std::vector<State> psi_states;        // two when the beds' psi fall in two clusters clearly apart, else one
  bool multistable() const { return phases.size() > 1 || psi_states.size() > 1; }
  std::string states_text() const;  // "bouncing_bed 0.67; leidenfrost 0.33 | psi 0.234 0.67; 1.29 0.33"

  // Pools the finished beds of the point folder (its own summary and replica_01 .. replica_{asked-1}).
  static ReplicaPool of(const std::filesystem::path& point_dir, int asked);
  static std::optional<ReplicaPool> read(const std::filesystem::path& point_dir);
  void write(const std::filesystem::path& point_dir) const;  // atomically
};

// Two clusters of psi clearly apart: the widest gap between the sorted values exceeds 4 x the larger
// of the clusters' own spread and the beds' largest 95 % half-width. Returns the cut (values below
// it are the low state), or nullopt.
std::optional<double> psi_cluster_cut(const std::vector<ReplicaPool::Bed>& beds);

}  // namespace rheomap
