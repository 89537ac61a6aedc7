#pragma once
// A refined sweep (SweepSpec::refine) as its folder holds it: what each grid point's summary and
// replicas tell the plan, and the plan that follows.
#include <filesystem>
#include <optional>
#include <vector>

#include "maps/analysis/replica_pool.hpp"
#include "maps/analysis/run_summary.hpp"
#include "maps/sweep/refined_plane.hpp"

namespace rheomap {

// What the plan knows of a point from its summary (none: not run) and replicas; `done`: finished.
PlanePoint plane_point(const std::optional<RunSummary>& summary, const std::optional<ReplicaPool>& replicas, bool done);

// The plan of a sweep folder whose two axes hold na x nb points (folders in sweep order).
RefinedPlan folder_plan(const RefineSettings& s, int na, int nb, const std::filesystem::path& out,
                        const std::vector<std::string>& folders);

}  // namespace rheomap
