#pragma once
// A point's replicas (run_control.replicas): independent beds of the same scene with insertion
// seeds seed + 1, seed + 2, ..., run as points of their own in the point's replica_KK folders, all at
// once ("always") or only where the point's own run switches between two levels ("multistable"),
// and pooled into the point's replicas.json (maps/analysis/replica_pool.hpp).
#include <filesystem>
#include <vector>

#include "maps/sweep/sweep_spec.hpp"

namespace rheomap {

// Replicas 1 .. replicas-1 of p: folder p.folder/replica_KK, p's overrides then particles.seed =
// seed + k (the launcher runs every point as one bed). `index`: from first_index on.
std::vector<SweepPoint> replica_points(const SweepPoint& p, int first_index = 0);

// The first round of a set of points: the points themselves and the replicas of those that always
// replicate, indexed 0, 1, ... in that order.
std::vector<SweepPoint> first_round(const std::vector<SweepPoint>& points);
// Every replica of the points that replicate where multistable, indexed 0, 1, ...: the candidates of
// the second round.
std::vector<SweepPoint> multistable_candidates(const std::vector<SweepPoint>& points);
// Of the candidates, those whose point (the folder above) has finished with a per-cycle series
// that switches level: indices into `candidates`.
std::vector<int> multistable_wanted(const std::vector<SweepPoint>& candidates, const std::filesystem::path& out);

// Writes replicas.json into the folder of every point with replicas > 1.
void pool_replicas(const std::vector<SweepPoint>& points, const std::filesystem::path& out);

}  // namespace rheomap
