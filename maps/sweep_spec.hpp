#pragma once
// A sweep: a base scene, a grid over scene keys, overrides for every point (DESIGN.md section 5).
#include <string>
#include <vector>

#include "scene.hpp"

namespace rheomap {

struct SweepAxis {
  std::string key;  // a scene key, e.g. "drive.amplitude_m"
  std::vector<double> values;
};

struct SweepPoint {
  int index = 0;
  std::string folder;                  // "p000" ...
  std::vector<double> values;          // one per axis
  std::vector<std::string> overrides;  // the [set] ones, then the axes' ones
};

struct SweepSpec {
  std::string source;
  std::string base_path;  // resolved against the sweep file's folder
  std::vector<SweepAxis> axes;
  std::vector<std::string> set;  // "key=value" for every point
  std::vector<SweepPoint> points() const;
};

// Parses and checks everything a run would (every point's scene is loaded): throws SceneError
// naming the file and the key before anything runs.
SweepSpec load_sweep(const std::string& path);

}  // namespace rheomap
