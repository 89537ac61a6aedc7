#pragma once
// A run at the automatic stiffness that an overlap stopped runs again stiffer: by how much.
#include "sim/run.hpp"

namespace rheomap {

// The numerics.stiffness_raise for the rerun of a run an overlap stopped: the factor that brings the
// larger of the overlap that stopped it and Hertz's overlap at the fastest impact it saw to the
// automatic target (overlaps go as scale^-2/5), at least kLeastStiffnessRaise, rounded up to two
// figures, at most numerics.max_stiffness_raise and the real moduli. 0: no rerun (another failure,
// a scale set by hand, the real moduli already, or the raise at its cap).
constexpr double kLeastStiffnessRaise = 2;
double stiffness_raise_for_rerun(const Scene& s, const RunResult& r);

}  // namespace rheomap
