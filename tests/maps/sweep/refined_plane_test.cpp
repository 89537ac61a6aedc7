// The refined map's plan on synthetic planes whose every point is known: it must find every
// boundary at the full grid's resolution, interpolate psi to its tolerance where it does not run,
// and run few points where the plane is plain.
#include "maps/sweep/refined_plane.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace rheomap {
namespace {

using Truth = std::function<PlanePoint(int, int)>;

// Runs the plan's missing points batch by batch (as a sweep would) until it is complete.
struct Refined {
  RefinedPlan plan;
  std::vector<char> run;
  int batches = 0;
  Truth at;  // what is known: the truth where run
};

Refined refine(int na, int nb, const RefineSettings& s, const Truth& truth) {
  Refined r;
  r.run.assign(static_cast<std::size_t>(na) * nb, 0);
  r.at = [&r, truth, nb](int i, int j) {
    if (!r.run[i * nb + j]) return PlanePoint{};
    PlanePoint p = truth(i, j);
    p.done = true;
    return p;
  };
  for (;;) {
    r.plan = plan_refinement(na, nb, s, r.at);
    if (r.plan.complete()) break;
    for (int k : r.plan.missing) r.run[k] = 1;
    ++r.batches;
  }
  return r;
}

int points_run(const Refined& r) { return static_cast<int>(std::count(r.run.begin(), r.run.end(), 1)); }

PlanePoint point(const std::string& label, double psi, double half_width = 0) {
  PlanePoint p;
  p.label = label;
  p.psi = psi;
  p.psi_half_width = half_width;
  return p;
}

TEST(RefinedPlane, CoarseIndicesSpanTheAxisEndToEnd) {
  EXPECT_EQ(coarse_indices(10, 4), (std::vector<int>{0, 3, 6, 9}));
  EXPECT_EQ(coarse_indices(10, 2), (std::vector<int>{0, 9}));
  EXPECT_EQ(coarse_indices(5, 9), (std::vector<int>{0, 1, 2, 3, 4}));  // more than the axis: all of it
  EXPECT_EQ(coarse_indices(7, 1), (std::vector<int>{0, 6}));           // both ends at least
}

TEST(RefinedPlane, APlainPlaneRunsOnlyTheCoarseGridAndInterpolatesPsiExactly) {
  const Truth truth = [](int i, int j) { return point("leidenfrost", 0.2 + 0.03 * i + 0.01 * j); };
  const Refined r = refine(10, 10, {}, truth);
  EXPECT_EQ(points_run(r), 16);
  EXPECT_EQ(r.batches, 1);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      if (!r.run[i * 10 + j]) {
        const InferredPoint p = infer(r.plan, i, j, r.at);
        EXPECT_EQ(p.label, "leidenfrost");
        EXPECT_NEAR(p.psi, truth(i, j).psi, 1e-12) << i << "," << j;
      }
}

// A boundary along a line of constant A^2 f^2 (shaking strength), as the paper's are.
TEST(RefinedPlane, EveryPointBesideACurvedBoundaryIsRunAndNoInferredLabelIsWrong) {
  const Truth truth = [](int i, int j) {
    const double s = (i + 1.0) * (i + 1.0) * (j + 1.0) * (j + 1.0);
    return point(s < 400 ? "bouncing_bed" : "leidenfrost", s < 400 ? 1.0 : 0.2);
  };
  const Refined r = refine(10, 10, {}, truth);
  int wrong = 0, pairs = 0, pairs_run = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const std::string l = truth(i, j).label;
      if (!r.run[i * 10 + j]) wrong += infer(r.plan, i, j, r.at).label != l;
      for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{0, 1}})  // neighbours on either side of the boundary
        if (i + di < 10 && j + dj < 10 && truth(i + di, j + dj).label != l)
          ++pairs, pairs_run += r.run[i * 10 + j] && r.run[(i + di) * 10 + j + dj];
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(pairs, 5);
  EXPECT_EQ(pairs_run, pairs);    // the boundary found to the grid's own resolution
  EXPECT_LT(points_run(r), 100);  // the plain regions away from the boundary are not run
  std::printf("curved boundary: %d of 100 points run in %d batches\n", points_run(r), r.batches);
}

TEST(RefinedPlane, AnIslandInsideACoarseCellIsMissedOnlyWhereNoCornerSeesIt) {
  // One odd point strictly inside a coarse cell: the corners agree, so the plan cannot see it.
  // This is the limit the map states: an island smaller than a coarse cell needs a finer start.
  const Truth truth = [](int i, int j) { return point(i == 4 && j == 4 ? "undulations" : "leidenfrost", 0.3); };
  const Refined coarse = refine(10, 10, {}, truth);
  EXPECT_FALSE(coarse.run[44]);
  EXPECT_EQ(infer(coarse.plan, 4, 4, coarse.at).label, "leidenfrost");
  RefineSettings fine;
  fine.coarse_a = fine.coarse_b = 10;
  EXPECT_TRUE(refine(10, 10, fine, truth).run[44]);
}

// A cell whose corners agree is still split when a neighbour's split ran a point on their shared
// edge that disagrees: the label that point shows reaches into the cell.
TEST(RefinedPlane, APointRunOnASharedEdgeThatDisagreesSplitsTheCellBesideIt) {
  const Truth truth = [](int i, int j) {
    if (i == 6 && j == 0) return point("solid", 0.3);                    // splits [3, 6] x [0, 3]
    if (i == 4 && (j == 3 || j == 4)) return point("undulations", 0.3);  // on its top edge, and above
    return point("leidenfrost", 0.3);
  };
  const Refined r = refine(10, 10, {}, truth);
  ASSERT_TRUE(r.run[4 * 10 + 3]) << "the lower cell's split runs the shared edge's middle";
  EXPECT_TRUE(r.run[4 * 10 + 4]) << "so the upper cell splits too";
  EXPECT_EQ(r.run[4 * 10 + 4] ? "undulations" : infer(r.plan, 4, 4, r.at).label, "undulations");
}

TEST(RefinedPlane, PsiThatBendsIsRefinedUntilInterpolationMeetsTheTolerance) {
  const Truth truth = [](int i, int j) { return point("bouncing_bed", 0.2 + 0.04 * (i - 4.5) * (i - 4.5) + 0.01 * j); };
  RefineSettings s;
  s.psi_tolerance = 0.05;
  const Refined r = refine(10, 10, s, truth);
  EXPECT_GT(points_run(r), 16);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      if (!r.run[i * 10 + j]) {
        const double want = truth(i, j).psi;
        EXPECT_LE(std::abs(infer(r.plan, i, j, r.at).psi - want), std::max(s.psi_tolerance * want, s.psi_floor) * 1.5)
            << i << "," << j;
      }
  s.psi_tolerance = 10;  // a tolerance no bend exceeds: the coarse grid alone
  EXPECT_EQ(points_run(refine(10, 10, s, truth)), 16);
}

TEST(RefinedPlane, ScatterWithinThePointsIntervalsDoesNotRefine) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 1);
  std::vector<double> psi(100);
  const double half_width = 0.1;  // 95 %: sigma = half_width / 1.96
  for (auto& v : psi) v = 0.3 + noise(rng) * half_width / 1.96;
  const Truth truth = [&](int i, int j) { return point("leidenfrost", psi[i * 10 + j], half_width); };
  RefineSettings s;
  s.psi_tolerance = 0.03;
  EXPECT_EQ(points_run(refine(10, 10, s, truth)), 16);
  // The same scatter with no interval given reads as bending: the intervals are what hold it back.
  const Truth bare = [&](int i, int j) { return point("leidenfrost", psi[i * 10 + j]); };
  EXPECT_GT(points_run(refine(10, 10, s, bare)), 16);
}

TEST(RefinedPlane, AFailedOrMultistableCornerRefinesTheCellsAroundIt) {
  for (const bool failed : {true, false}) {
    const Truth truth = [failed](int i, int j) {
      PlanePoint p = point("leidenfrost", 0.3);
      if (i == 3 && j == 3) (failed ? p.failed : p.multistable) = true;
      return p;
    };
    const Refined r = refine(10, 10, {}, truth);
    EXPECT_TRUE(r.run[2 * 10 + 2] || r.run[1 * 10 + 1]) << (failed ? "failed" : "multistable");
    EXPECT_TRUE(r.run[4 * 10 + 4]) << (failed ? "failed" : "multistable");
  }
}

TEST(RefinedPlane, APlanWaitsForACellsCornersAndResumesFromWhatIsDone) {
  const Truth truth = [](int i, int) { return point(i < 5 ? "bouncing_bed" : "leidenfrost", 0.3); };
  std::vector<char> run(100, 0);
  const Truth at = [&](int i, int j) {
    if (!run[i * 10 + j]) return PlanePoint{};
    PlanePoint p = truth(i, j);
    p.done = true;
    return p;
  };
  const RefinedPlan first = plan_refinement(10, 10, {}, at);
  EXPECT_EQ(first.missing.size(), 16u);  // nothing done: the coarse grid
  for (int k : first.missing) run[k] = 1;
  run[0] = 0;  // one corner still running: its cell waits, the others refine
  const RefinedPlan second = plan_refinement(10, 10, {}, at);
  EXPECT_NE(std::find(second.missing.begin(), second.missing.end(), 0), second.missing.end());
  EXPECT_GT(second.missing.size(), 1u);
}

}  // namespace
}  // namespace rheomap
