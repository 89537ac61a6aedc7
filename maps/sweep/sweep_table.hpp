#pragma once
// A finished (or partly finished) sweep as the maps read it: sweep.json's grid and each point's
// summary, which two axes make a map's plane, and sweep.csv, a row per point. The one place that
// writes sweep.csv.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "maps/analysis/phase.hpp"
#include "maps/analysis/replica_pool.hpp"
#include "maps/analysis/run_summary.hpp"

namespace rheomap {

struct SweepTable {
  static constexpr const char* kCsvName = "sweep.csv";

  struct Axis {
    std::string key;
    std::vector<double> values;
    std::vector<std::string> labels;   // a list of words (materials): values are 0, 1, ...
    std::string text(double v) const;  // the value as the maps write it (mm for metres)
  };
  struct Point {
    int index = 0;
    std::string folder;
    std::vector<double> values;           // one per axis
    std::optional<RunSummary> summary;    // none when the point has not run (or is being written)
    bool failed = false;                  // the run failed
    std::optional<Phase> phase;           // the label, none when not run, failed or not analysed
    std::optional<ReplicaPool> replicas;  // its replicas.json, where the point has replicas
    double psi = 0;                       // NaN when undefined or not run
    // A refined map's point that was not run: its phase and psi are read from the cell around it
    // (maps/sweep/refined_plane.hpp), and it has no summary.
    bool inferred = false;
    bool has_psi() const;
  };
  std::vector<Axis> axes;
  std::vector<Point> points;
  bool refined = false;  // a refined map ([refine]): the points not run are inferred where they can be

  // The points with a psi, the largest first.
  std::vector<int> ranked_by_psi() const;
};

// Throws std::runtime_error when DIR has no readable sweep.json.
SweepTable read_sweep_table(const std::filesystem::path& dir);
// DIR/sweep.csv: a row per point with its axes, drive, phase, damping, psi rank and status; psi's
// interval, run control's stop, the replicas pooled with the states found, and the order parameters.
void write_sweep_csv(const std::filesystem::path& dir, const SweepTable& t);

// A map's plane: axis `ax` across, `az` up; with a third axis, the points with its index `i3`.
struct SweepPlane {
  int ax = 0, az = 1, a3 = -1, i3 = 0;
  int nx = 0, nz = 0;
  std::vector<int> point;  // per cell (k * nx + i): index into SweepTable::points, or -1
};
// The plane's axes: A across and f up when both are swept (or gamma across, S up), else the first two;
// a third axis, if any, is the study parameter; one axis alone is a row of points (az = -1).
SweepPlane sweep_plane(const SweepTable& t, int i3 = 0);

double axis_scale(const std::string& key);  // metres shown in mm
// An axis of the drive: A, f, or Gamma and S (which set both).
bool is_drive_axis(const std::string& key);
// A design sweep varies the damper (container, fill, material), not only the drive.
bool design_sweep(const SweepTable& t);

}  // namespace rheomap
