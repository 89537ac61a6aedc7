#pragma once
// Fields from spheres by coarse-graining (after Weinhart et al. 2012, MercuryCG): kernel,
// coordinates and fields are independent parts. Accumulate frames, then read the averages.
#include <string>
#include <vector>

#include "maps/analysis/cg_grid.hpp"
#include "maps/analysis/cg_kernel.hpp"

namespace rheomap::cg {

// The sums one frame adds to each cell: mass, solid volume, momentum and kinetic energy densities.
struct FieldSums {
  std::vector<double> mass, volume, px, pz, py;
  std::vector<double> fluct;  // sum m |v - V_frame|^2 phi: about each frame's own local mean velocity
  // sum over frames of (W - sum w^2 / W), w = m phi, W = sum w: the weight left once each frame's
  // local mean is estimated from the same spheres (reliability-weights correction of the variance).
  std::vector<double> dof_mass;
  double frames = 0;
  void resize(int cells);
  void add(const FieldSums& o);
};

struct SphereFrame {
  const float* position;  // N x 3, lab frame
  const float* velocity;  // N x 3
  const double* radius;   // N
  std::size_t n;
  double box_z_m;  // container floor, lab frame
  double density_kg_m3;
  // The container's velocity: the cells move with it, so their flow is the spheres' relative to it
  // (a lab-frame mean over a cycle would credit each cell with the box's speed when the bed is there).
  double box_vz_m_s = 0;
};

// Kernel (any type with weight(r2) and cutoff_m()), coordinates (PlaneCells) and fields
// (FieldSums) are independent parts.
template <class Kernel>
class CoarseGrainer {
 public:
  CoarseGrainer(PlaneCells cells, Kernel kernel) : cells_(cells), kernel_(kernel) {}
  // Adds one frame's sums into `out` (sized to the grid).
  void accumulate(const SphereFrame& f, FieldSums& out) const;
  const PlaneCells& cells() const { return cells_; }
  const Kernel& kernel() const { return kernel_; }

 private:
  PlaneCells cells_;
  Kernel kernel_;
};

// One frame of spheres into per-cell sums, each sphere's weights normalised over the cells in the box.
void accumulate_frame(const PlaneCells& c, double reach_m, double (*weight)(const void*, double), const void* kernel,
                      const SphereFrame& f, FieldSums& out);

template <class Kernel>
void CoarseGrainer<Kernel>::accumulate(const SphereFrame& f, FieldSums& out) const {
  accumulate_frame(
      cells_, kernel_.cutoff_m(), [](const void* k, double r2) { return static_cast<const Kernel*>(k)->weight(r2); }, &kernel_, f,
      out);
}

// Averages over the frames a FieldSums holds, per cell (NaN where there is no mass).
struct Fields {
  PlaneCells cells;
  std::vector<double> density_kg_m3, packing_fraction, vx_m_s, vz_m_s, temperature_m2_s2;
};
// Granular temperature T = sum m |v - V|^2 phi / (D rho), D = 3, with V the local mean velocity
// of each frame: fluctuations about the bed's own motion, not the bed's oscillation. V is
// estimated from the same few spheres (about 5 at w = d/2), which would bias T low by 1/N_eff;
// rho is therefore replaced by rho - sum w^2 / rho (unbiased for independent velocities).
Fields fields_from(const PlaneCells& cells, const FieldSums& s);

// Vertical profiles: averages over x of a field (weighted by density where it is a mean per mass).
std::vector<double> profile_over_x(const PlaneCells& cells, const std::vector<double>& field,
                                   const std::vector<double>* weight = nullptr);

}  // namespace rheomap::cg
