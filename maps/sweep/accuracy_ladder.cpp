#include "maps/sweep/accuracy_ladder.hpp"

#include <algorithm>
#include <filesystem>

#include "maps/analysis/accuracy.hpp"
#include "sim/time_step.hpp"

namespace rheomap {

std::vector<double> default_stiffness_ladder(const Scene& s) {
  const double a = automatic_stiffness_scale(s, drive_impact_speed_m_s(s));
  return 2 * a <= 1 ? std::vector<double>{a / 2, a, 2 * a} : std::vector<double>{a / 4, a / 2, a};
}

SweepSpec accuracy_study(const std::string& scene, const std::vector<std::string>& set, const std::vector<double>& stiffness,
                         const std::vector<double>& step, bool twin, std::size_t& ladder_points) {
  for (double k : stiffness)
    if (!(k > 0 && k <= 1)) throw SceneError("--stiffness: every scale must be in (0, 1], got " + std::to_string(k));
  for (double k : step)
    if (!(k > 0 && k <= 10)) throw SceneError("--step: every multiplier must be in (0, 10], got " + std::to_string(k));
  SweepSpec spec;
  spec.source = scene + " (accuracy ladder)";
  spec.base_path = std::filesystem::absolute(scene).lexically_normal().string();
  spec.axes = {{"numerics.step_scale", step, {}}, {"numerics.stiffness_scale", stiffness, {}}};
  spec.set = set;
  spec.set.push_back("output.analyze=true");
  if (stiffness.empty() || step.empty()) throw SceneError(scene + ": the ladders need at least one value each");
  expand_sweep(spec);
  ladder_points = spec.points.size();
  if (twin) {
    const double stiff = *std::max_element(stiffness.begin(), stiffness.end());
    const double fine = *std::min_element(step.begin(), step.end());
    SweepSpec t;
    t.source = spec.source + " (the reference's twin)";
    t.base_path = spec.base_path;
    t.axes = {{"numerics.step_scale", {fine * kTwinStepFactor}, {}}, {"numerics.stiffness_scale", {stiff}, {}}};
    t.set = spec.set;
    expand_sweep(t);
    SweepPoint p = t.points.front();
    p.index = static_cast<int>(ladder_points);
    p.folder = point_folder(ladder_points);
    spec.points.push_back(p);
  }
  return spec;
}

}  // namespace rheomap
