#pragma once
// The particle picture: spheres coloured by one scalar (or one colour), a colour bar with the
// quantity and its unit, the container outline where it is now, a title and a scale bar. The
// camera, colour map and range are fixed when it is made, so every frame of a movie (and every
// run drawn with the same settings) is comparable.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/plane_view.hpp"

namespace rheomap::render {

struct SnapshotStyle {
  double box_width_m = 0.1, box_height_m = 0.05;  // the container's inner x and z size
  double travel_m = 0;                            // the container moves in [-travel, +travel]
  std::string quantity;                           // colour-bar title, e.g. "speed [m/s]"; empty: one colour
  ColourMap map = ColourMap::Sequential;
  double lo = 0, hi = 1;
  Rgb single_colour{70, 110, 180};
  bool clipped = false;  // some values lie beyond [lo, hi] (a robust range): the bar says so
  bool thumbnail = false;  // the box filling the picture: no title, colour bar or scale bar (a montage's tile)
};

class SnapshotRenderer {
 public:
  SnapshotRenderer(HeadlessContext& ctx, const SnapshotStyle& style);
  // x, z (lab frame) and radius in m; value per sphere (ignored for one colour); box_z the
  // container's floor height now.
  Image draw(const std::vector<float>& x, const std::vector<float>& z, const std::vector<float>& radius,
             const std::vector<float>& value, double box_z_m, const std::string& title);
  const PlaneView& view() const { return *view_; }

 private:
  SnapshotStyle style_;
  std::unique_ptr<PlaneView> view_;
  int outline_ = 0, title_ = 0;
};

}  // namespace rheomap::render
