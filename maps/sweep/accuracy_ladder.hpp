#pragma once
// The accuracy study as a sweep: the scene over a ladder of time-step multipliers and stiffness
// scales (the grid of the two), and the reference's twin (stiffest, finest, at kTwinStepFactor x
// its step) as one point more.
#include <string>
#include <vector>

#include "maps/sweep/sweep_spec.hpp"

namespace rheomap {

// Half, one and two times the scene's automatic stiffness scale, or a quarter, a half and one
// where twice would pass the real moduli.
std::vector<double> default_stiffness_ladder(const Scene& s);

// Throws SceneError (bad scene, a ladder empty or out of range). The points are the ladder's
// (axes step_scale, stiffness_scale), then the twin's if asked for; `ladder_points` says how many
// are the ladder's.
SweepSpec accuracy_study(const std::string& scene, const std::vector<std::string>& set, const std::vector<double>& stiffness,
                         const std::vector<double>& step, bool twin, std::size_t& ladder_points);

}  // namespace rheomap
