#pragma once
// A sweep: a base scene, a grid over scene keys, overrides for every point (docs/design.md section 5).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "maps/sweep/refined_plane.hpp"
#include "sim/scene.hpp"

namespace rheomap {

// The dimensionless drive axes: not scene keys, but with the other drive key or each other they
// fix A and f for each point (Gamma = A w^2 / g, S = A^2 w^2 / (g d), d the mean diameter).
inline constexpr const char* kGammaAxis = "gamma";
inline constexpr const char* kShakingStrengthAxis = "shaking_strength";
// The most points a sweep may hold (on an axis, or all its axes together): at the paper scene's
// few hundred core-seconds a point, 10^5 points are a core-century; a count beyond it is a slip,
// and would be allocated before anything ran.
inline constexpr std::size_t kMostSweepPoints = 100000;

struct SweepAxis {
  std::string key;  // a scene key, e.g. "drive.amplitude_m", an element "container.size_m[1]", or gamma / shaking_strength
  std::vector<double> values;       // for a list of words (materials): 0, 1, 2, ...
  std::vector<std::string> labels;  // the words, or empty for a numeric axis
};

struct SweepPoint {
  int index = 0;
  std::string folder;                  // "p000" ...
  std::vector<double> values;          // one per axis
  std::vector<std::string> overrides;  // the [set] ones, then the axes' ones (gamma / S as A and f)
  double driven_steps = 0;             // time steps of its drive (cycles / f / dt)
  double cost = 0;                     // what it costs, roughly: driven_steps x dense_step_weight(Gamma)
  // Its scene's run_control.replicas, replicate = "multistable" and insertion seed (maps/sweep/replica_set.hpp).
  int replicas = 1;
  bool replicate_multistable = false;
  std::uint64_t seed = 1;
};

// What a step of a bed driven at Gamma costs, in steps of a bed in flight: every sphere of a bed
// resting on the floor is in contact (a step costs ~6.5 x), and the share of the cycle a bed rests
// falls as 1/Gamma. Measured on bench/sweep_scaling.toml's nine points (us a step, against ~45 in
// flight): Gamma 0.45, 283 (6.3 x); 1.8, 117 (2.6 x); 4.1-4.5, 67-71 (1.5 x); >= 16, 44-48 (1.0 x).
double dense_step_weight(double gamma);

// A point's folder in the sweep's: "p000", "p001", ...
std::string point_folder(std::size_t index);

// [warm_start]: each point starts from the final state of its neighbour along one axis (an
// up-sweep from the axis's first value, a down-sweep from its last), the first of each line from
// the settled bed: how hysteresis shows.
struct SweepWarmStart {
  std::string along;  // a grid axis
  bool up = true;
  bool operator==(const SweepWarmStart&) const = default;
};

struct SweepSpec {
  std::string source;
  std::string base_path;  // resolved against the sweep file's folder
  std::vector<SweepAxis> axes;
  std::vector<std::string> set;    // "key=value" for every point
  std::vector<SweepPoint> points;  // the grid, the last axis varying fastest
  // [refine]: run a plane of two numeric axes from a coarse grid, refined where it changes
  // (maps/sweep/refined_plane.hpp); none: every point.
  std::optional<RefineSettings> refine;
  std::optional<SweepWarmStart> warm_start;
};

// Parses and checks everything a run would (every point's scene is loaded): throws SceneError
// naming the file and the key before anything runs.
SweepSpec load_sweep(const std::string& path);
// The same checks and the points, for a sweep built in code (source, base_path, axes and set given).
void expand_sweep(SweepSpec& s);

}  // namespace rheomap
