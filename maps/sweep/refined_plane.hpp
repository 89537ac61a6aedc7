#pragma once
// A refined map: a plane of na x nb grid points run from a coarse grid, refining only the cells
// whose corners disagree (docs/design.md section 5.3). A cell is split at its middle index along
// an axis (wider than one step) across which its corners carry different phase labels; along both
// where a corner failed or is multistable; and, where the labels agree, along an axis on which psi
// bends more than bilinear interpolation can follow to the tolerance (the second difference of psi
// through the cell's corner lines, beyond what the points' intervals can resolve). What is not
// run is inferred from the smallest cell that holds it.
// Stateless: the plan follows from the points run so far, so a killed refined sweep resumes.
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace rheomap {

struct RefineSettings {
  int coarse_a = 4, coarse_b = 4;  // points of the first grid along each axis (the ends included)
  double psi_tolerance = 0.1;      // interpolated psi may miss by max(psi_tolerance |psi|, psi_floor)
  double psi_floor = 0.005;
  bool operator==(const RefineSettings&) const = default;
};

// What the plan knows of one grid point.
struct PlanePoint {
  bool done = false;         // finished (analysed, or failed)
  bool failed = false;       // no label: its cells are refined
  bool multistable = false;  // its series switches level, or its replicas found two states
  std::string label;         // the phase
  double psi = std::numeric_limits<double>::quiet_NaN();
  double psi_half_width = 0;  // 95 %; 0 where there is no interval
};

// Grid indices [i0, i1] x [j0, j1]: a cell whose four corners are points to run.
struct PlaneCell {
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
};

struct RefinedPlan {
  int na = 0, nb = 0;
  std::vector<int> wanted;        // points (i * nb + j) the map needs; run or not yet
  std::vector<int> missing;       // of those, the ones not yet done
  std::vector<PlaneCell> leaves;  // cells with every corner done and nothing to split
  std::vector<int> leaf_of;       // per point not run: the leaf that holds it (-1: none, or run or wanted)
  bool complete() const { return missing.empty(); }
};

// The indices of `count` points spread evenly over 0 .. n-1, both ends included.
std::vector<int> coarse_indices(int n, int count);

// The plan for a plane of na x nb points (the first axis slowest: point i * nb + j) given what is
// known of each.
RefinedPlan plan_refinement(int na, int nb, const RefineSettings& s, const std::function<PlanePoint(int i, int j)>& at);

// What a point that is not run reads on the map: the label of its leaf's corners (of the edge it
// lies on, where they differ across a one-step axis) and psi interpolated bilinearly between them.
struct InferredPoint {
  std::string label;
  double psi = std::numeric_limits<double>::quiet_NaN();
};
InferredPoint infer(const RefinedPlan& plan, int i, int j, const std::function<PlanePoint(int i, int j)>& at);

}  // namespace rheomap
