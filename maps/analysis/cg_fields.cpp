#include "maps/analysis/cg_fields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace rheomap::cg {

PlaneCells cells_for_box(double lx, double ly, double lz, double target) {
  PlaneCells c;
  c.nx = std::max(1, static_cast<int>(std::lround(lx / target)));
  c.nz = std::max(1, static_cast<int>(std::lround(lz / target)));
  c.dx = lx / c.nx;
  c.dz = lz / c.nz;
  c.depth_m = ly;
  return c;
}

void FieldSums::resize(int n) {
  for (auto* v : {&mass, &volume, &px, &pz, &py, &fluct, &dof_mass}) v->assign(n, 0.0);
  frames = 0;
}

void FieldSums::add(const FieldSums& o) {
  for (std::size_t k = 0; k < mass.size(); ++k) {
    mass[k] += o.mass[k];
    volume[k] += o.volume[k];
    px[k] += o.px[k];
    py[k] += o.py[k];
    pz[k] += o.pz[k];
    fluct[k] += o.fluct[k];
    dof_mass[k] += o.dof_mass[k];
  }
  frames += o.frames;
}

// The kernel is called through one function pointer per sphere-cell pair: this runs once per
// recorded frame in the analysis, not in the force loop.
void accumulate_frame(const PlaneCells& c, double reach, double (*weight)(const void*, double), const void* kernel,
                      const SphereFrame& f, FieldSums& out) {
  const double inv_volume = 1.0 / c.cell_volume_m3();
  std::vector<double> w;
  std::vector<int> idx;
  // This frame's sums; the fluctuation needs the frame's own mean velocity in each cell.
  const std::size_t n = c.cells();
  std::vector<double> mass(n, 0.0), px(n, 0.0), py(n, 0.0), pz(n, 0.0), ke2(n, 0.0), w2(n, 0.0);
  for (std::size_t p = 0; p < f.n; ++p) {
    const double x = f.position[3 * p], z = f.position[3 * p + 2] - f.box_z_m;
    const double r = f.radius[p];
    const double m = f.density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double vol = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const int i0 = std::max(0, static_cast<int>(std::floor((x - reach) / c.dx))),
              i1 = std::min(c.nx - 1, static_cast<int>(std::floor((x + reach) / c.dx)));
    const int k0 = std::max(0, static_cast<int>(std::floor((z - reach) / c.dz))),
              k1 = std::min(c.nz - 1, static_cast<int>(std::floor((z + reach) / c.dz)));
    w.clear();
    idx.clear();
    double total = 0;
    for (int k = k0; k <= k1; ++k)
      for (int i = i0; i <= i1; ++i) {
        const double ddx = c.x_m(i) - x, ddz = c.z_m(k) - z;
        const double wk = weight(kernel, ddx * ddx + ddz * ddz);
        if (wk > 0) {
          w.push_back(wk);
          idx.push_back(k * c.nx + i);
          total += wk;
        }
      }
    if (total <= 0) continue;  // a sphere outside the grid (cannot happen inside the box)
    const double v[3] = {f.velocity[3 * p], f.velocity[3 * p + 1], f.velocity[3 * p + 2] - f.box_vz_m_s};  // in the box's frame
    const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];  // for sum m |v|^2 phi
    for (std::size_t q = 0; q < w.size(); ++q) {
      // Weights normalised over the cells in the box: each sphere's mass lands inside it, whole.
      const double phi = w[q] / total * inv_volume;
      const int cell = idx[q];
      mass[cell] += m * phi;
      out.volume[cell] += vol * phi;
      px[cell] += m * v[0] * phi;
      py[cell] += m * v[1] * phi;
      pz[cell] += m * v[2] * phi;
      ke2[cell] += m * v2 * phi;
      w2[cell] += m * phi * m * phi;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    out.mass[k] += mass[k];
    out.px[k] += px[k];
    out.py[k] += py[k];
    out.pz[k] += pz[k];
    if (mass[k] > 0) {
      out.fluct[k] += std::max(0.0, ke2[k] - (px[k] * px[k] + py[k] * py[k] + pz[k] * pz[k]) / mass[k]);
      out.dof_mass[k] += mass[k] - w2[k] / mass[k];
    }
  }
  out.frames += 1;
}

Fields fields_from(const PlaneCells& c, const FieldSums& s) {
  Fields f;
  f.cells = c;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = c.cells();
  for (auto* v : {&f.density_kg_m3, &f.packing_fraction, &f.vx_m_s, &f.vz_m_s, &f.temperature_m2_s2}) v->assign(n, nan);
  const double frames = std::max(1.0, s.frames);
  for (std::size_t k = 0; k < n; ++k) {
    f.density_kg_m3[k] = s.mass[k] / frames;
    f.packing_fraction[k] = s.volume[k] / frames;
    if (s.mass[k] <= 0) continue;
    f.vx_m_s[k] = s.px[k] / s.mass[k];  // mass-weighted over the frames
    f.vz_m_s[k] = s.pz[k] / s.mass[k];
    // A cell seen by one sphere at a time has no fluctuation to measure: left empty.
    if (s.dof_mass[k] > 1e-9 * s.mass[k]) f.temperature_m2_s2[k] = s.fluct[k] / (3.0 * s.dof_mass[k]);
  }
  return f;
}

std::vector<double> profile_over_x(const PlaneCells& c, const std::vector<double>& field, const std::vector<double>* weight) {
  std::vector<double> out(c.nz, std::numeric_limits<double>::quiet_NaN());
  for (int k = 0; k < c.nz; ++k) {
    double s = 0, ws = 0;
    for (int i = 0; i < c.nx; ++i) {
      const double v = field[k * c.nx + i];
      const double wt = weight ? (*weight)[k * c.nx + i] : 1.0;
      if (std::isnan(v) || !(wt > 0)) continue;
      s += v * wt;
      ws += wt;
    }
    if (ws > 0) out[k] = s / ws;
  }
  return out;
}

}  // namespace rheomap::cg
