#include "maps/sweep/refined_sweep.hpp"

#include "maps/sweep/sweep_pool.hpp"

namespace rheomap {

PlanePoint plane_point(const std::optional<RunSummary>& summary, const std::optional<ReplicaPool>& replicas, bool done) {
  PlanePoint p;
  if (!summary || !done) return p;
  p.done = true;
  p.failed = summary->failed();
  if (p.failed) return p;
  if (const auto ph = summary->phase()) p.label = phase_name(*ph);
  if (const auto psi = summary->psi()) p.psi = *psi;
  p.psi_half_width = summary->psi_half_width().value_or(0);
  p.multistable = summary->switches_level() || (replicas && replicas->multistable());
  return p;
}

RefinedPlan folder_plan(const RefineSettings& s, int na, int nb, const std::filesystem::path& out,
                        const std::vector<std::string>& folders) {
  std::vector<PlanePoint> known;
  known.reserve(folders.size());
  for (const auto& f : folders)
    known.push_back(plane_point(RunSummary::read(RunSummary::in(out / f)), ReplicaPool::read(out / f), point_done(out / f)));
  return plan_refinement(na, nb, s, [&](int i, int j) { return known.at(static_cast<std::size_t>(i) * nb + j); });
}

}  // namespace rheomap
