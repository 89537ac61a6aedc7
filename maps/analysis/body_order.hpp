#pragma once
// A body or a gas (docs/phases.md): how much of the bed's kinetic energy is the motion of its
// centre of mass, and how dense the diameter next to the floor and the lid gets,
// read from the spheres themselves (a kernel reaching 1.5 d fills in a thin gas cushion).
#include <cmath>
#include <vector>

#include "sim/run_reader.hpp"

namespace rheomap {

// The volume of a sphere (radius r, centre at height c) between the planes z = a and z = b.
double sphere_slab_volume_m3(double r, double c, double a, double b);

class BodyOrderSums {
 public:
  // radius_m in the frames' order; the box's length along x, its height and floor area; `bins`
  // phase bins over the period.
  BodyOrderSums(const std::vector<double>& radius_m, double length_m, double height_m, double floor_area_m2, int bins);
  // One frame, in phase bin `bin` of the period.
  void add(const RunFrame& f, int bin);
  // <1/2 M |V_cm|^2> / <1/2 sum m |v - V_cm|^2> over the frames, in the lab: > 1 for a body thrown
  // as one piece, ~0.03 for a cluster floating on a gas, which stays put while the box moves about
  // it (against the box, that cluster moves at the box's speed: every moving bed reads 5-30 there).
  double collective_motion() const;
  // The packing fraction of the first (last) diameter above the floor (under the lid), the mean of
  // each phase bin's frames, the densest bin: a bed that touches down at some phase of its period
  // reads dense there; a cluster floating at every phase does not.
  double floor_layer_phi() const { return densest(floor_); }
  // Columns moving against each other: each frame's vertical velocity averaged over columns 2 d
  // wide along x, about its mean over them, its largest Fourier mode 1-4; the rms over the frames,
  // in m/s. A bed whose halves land in turn (a standing wave) reads of the order of the box's
  // speed; a flat bed, or a cluster's random agitation averaged over a column, far less.
  double column_wave_m_s() const { return frames_ > 0 ? std::sqrt(wave2_ / frames_) : 0.0; }
  double lid_layer_phi() const { return densest(lid_); }

 private:
  struct Layer {
    std::vector<double> sum;
    std::vector<int> frames;
  };
  static double densest(const Layer& l);
  std::vector<double> radius_, mass_;  // mass in units of the density (r^3 4 pi / 3)
  double total_mass_ = 0, length_m_, height_m_, area_m2_, d_m_ = 0;
  double wave2_ = 0;
  int frames_ = 0;
  double collective_J_ = 0, fluctuation_J_ = 0;
  Layer floor_, lid_;
};

}  // namespace rheomap
