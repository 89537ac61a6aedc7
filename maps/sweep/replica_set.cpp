#include "maps/sweep/replica_set.hpp"

#include "maps/analysis/replica_pool.hpp"
#include "maps/analysis/run_summary.hpp"

namespace rheomap {
namespace fs = std::filesystem;

std::vector<SweepPoint> replica_points(const SweepPoint& p, int first_index) {
  std::vector<SweepPoint> out;
  for (int k = 1; k < p.replicas; ++k) {
    SweepPoint r = p;
    r.index = first_index + k - 1;
    r.folder = ReplicaPool::replica_dir(p.folder, k).string();
    r.overrides.push_back("particles.seed=" + std::to_string(p.seed + static_cast<std::uint64_t>(k)));
    r.replicas = 1;
    out.push_back(r);
  }
  return out;
}

std::vector<SweepPoint> first_round(const std::vector<SweepPoint>& points) {
  std::vector<SweepPoint> out = points;
  for (std::size_t k = 0; k < out.size(); ++k) out[k].index = static_cast<int>(k);
  for (const auto& p : points)
    if (!p.replicate_multistable)
      for (auto& r : replica_points(p, static_cast<int>(out.size()))) out.push_back(r);
  return out;
}

std::vector<SweepPoint> multistable_candidates(const std::vector<SweepPoint>& points) {
  std::vector<SweepPoint> out;
  for (const auto& p : points)
    if (p.replicate_multistable)
      for (auto& r : replica_points(p, static_cast<int>(out.size()))) out.push_back(r);
  return out;
}

std::vector<int> multistable_wanted(const std::vector<SweepPoint>& candidates, const fs::path& out) {
  std::vector<int> wanted;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const fs::path point = (out / candidates[k].folder).parent_path();
    const auto s = RunSummary::read(RunSummary::in(point));
    if (s && s->switches_level()) wanted.push_back(static_cast<int>(k));
  }
  return wanted;
}

void pool_replicas(const std::vector<SweepPoint>& points, const fs::path& out) {
  for (const auto& p : points)  // a point not run yet (a sweep of chosen points) has nothing to pool
    if (p.replicas > 1 && fs::exists(out / p.folder)) ReplicaPool::of(out / p.folder, p.replicas).write(out / p.folder);
}

}  // namespace rheomap
