#pragma once
// Coordinates: a regular grid of cells on the container's (x, z) plane (container frame),
// every field averaged over the thin y depth.
namespace rheomap::cg {

struct PlaneCells {
  int nx = 0, nz = 0;
  double dx = 0, dz = 0;  // cell size, m
  double depth_m = 0;     // L_y: the fields are per volume of a cell of this depth
  double x_m(int i) const { return (i + 0.5) * dx; }
  double z_m(int k) const { return (k + 0.5) * dz; }
  int cells() const { return nx * nz; }
  double cell_volume_m3() const { return dx * dz * depth_m; }
};

// Cells of about `target_m` (sizes divide the box exactly).
PlaneCells cells_for_box(double lx_m, double ly_m, double lz_m, double target_m);

}  // namespace rheomap::cg
