#pragma once
// sweep.json (docs/design.md section 5): what a sweep folder holds, its base scene, the overrides
// of every point, its axes and its points. Written before any point runs; a folder resumes only the
// sweep it names. The one place that reads and writes it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "maps/sweep/sweep_spec.hpp"

namespace rheomap {

struct SweepManifest {
  static constexpr const char* kFileName = "sweep.json";
  static std::filesystem::path in(const std::filesystem::path& sweep_dir) { return sweep_dir / kFileName; }

  struct Axis {
    std::string key;
    std::vector<double> values;
    std::vector<std::string> labels;  // a list of words (materials): values are 0, 1, ...
    bool operator==(const Axis&) const = default;
  };
  struct Point {
    int index = 0;
    std::string folder;
    std::vector<double> values;  // one per axis
    bool operator==(const Point&) const = default;
  };
  std::string base;
  std::vector<std::string> set;
  std::vector<Axis> axes;
  std::vector<Point> points;
  std::optional<RefineSettings> refine;      // a refined map's settings (none: the full grid)
  std::optional<SweepWarmStart> warm_start;  // points started from their neighbour's end (none: cold)

  static SweepManifest of(const SweepSpec& spec);
  // nullopt when the folder has no sweep.json; throws std::runtime_error when it is unreadable.
  static std::optional<SweepManifest> read(const std::filesystem::path& sweep_dir);
  void write(const std::filesystem::path& sweep_dir) const;  // atomically
  bool operator==(const SweepManifest&) const = default;
  // The same points with the same keys and starts: a folder may go on under other refine settings
  // (or the full grid), since every point it holds stays valid.
  bool same_points(const SweepManifest& o) const {
    return base == o.base && set == o.set && axes == o.axes && points == o.points && warm_start == o.warm_start;
  }
};

}  // namespace rheomap
