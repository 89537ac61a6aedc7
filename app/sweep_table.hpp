#pragma once
// A finished (or partly finished) sweep as the maps read it: sweep.json's grid and each point's
// summary; which two axes make a map's plane, and the phases' colours shared by every map.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "colour_map.hpp"
#include "plane_view.hpp"

namespace rheomap {

struct SweepTable {
  struct Axis {
    std::string key;
    std::vector<double> values;
    std::vector<std::string> labels;  // a list of words (materials): values are 0, 1, ...
    std::string text(double v) const;  // the value as the maps write it (mm for metres)
  };
  struct Point {
    int index = 0;
    std::string folder;
    std::vector<double> values;  // one per axis
    nlohmann::json summary;      // {} when the point has not run
    std::string phase;           // the label, "failed", or "" (not run)
    double psi = 0;              // NaN when undefined or not run
    bool has_psi() const;
  };
  std::vector<Axis> axes;
  std::vector<Point> points;
};

// Throws std::runtime_error when DIR has no readable sweep.json.
SweepTable read_sweep_table(const std::filesystem::path& dir);

// A map's plane: axis `ax` across, `az` up; with a third axis, the points with its index `i3`.
struct SweepPlane {
  int ax = 0, az = 1, a3 = -1, i3 = 0;
  int nx = 0, nz = 0;
  std::vector<int> point;  // per cell (k * nx + i): index into SweepTable::points, or -1
};
// The plane's axes: A across and f up when both are swept (or gamma across, S up), else the first two;
// a third axis, if any, is the study parameter. Needs 2 or 3 axes.
SweepPlane sweep_plane(const SweepTable& t, int i3 = 0);

// The phases in the order of their colours (the legend's order), "failed" last.
const std::vector<std::pair<std::string, render::Rgb>>& phase_colours();
int phase_index(const std::string& phase);  // into phase_colours(), -1 for none
// The three high-damping suspended phases (the paper's HDSPs).
bool is_high_damping_suspended(const std::string& phase);

std::string axis_title(const std::string& key);  // "A [mm]", "f [Hz]", "Gamma", ... or the key
double axis_scale(const std::string& key);       // metres shown in mm

// Under each column and beside each row of the plane's cells (cell (i, k) spans [i cw, (i+1) cw) x
// [k ch, (k+1) ch) in the view): the axis values, and the axes' titles.
// inset: the frame's margin inside the cells' extent, in cells (the damping contour's frame ends at
// the cells' middles); the axes are labelled along the frame.
void label_plane(render::PlaneView& view, const SweepTable& t, const SweepPlane& p, double cw, double ch, int font,
                 double inset = 0);

}  // namespace rheomap
