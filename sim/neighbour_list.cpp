#include "sim/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

namespace rheomap {
namespace {
// Two layers of this many cells, a sphere each, fit a core's L2 cache (~200 B of state a sphere).
constexpr int kCellsPerLayerInCache = 2048;

}  // namespace

void NeighbourList::build(Particles& p, Vec3 box, double box_z, bool keep_history) {
  const std::size_t n = p.n;
  // The old list and its springs, carried over below through the re-sort's permutation.
  const bool carry = keep_history && start.size() == n + 1;
  if (carry) {
    old_start_.swap(start);
    old_j_.swap(j);
    old_spring_.swap(spring);
  }

  double r_max = 0;
  for (std::size_t i = 0; i < n; ++i) r_max = std::max(r_max, p.radius[i]);
  const double cell = 2 * r_max + skin_m;
  const int nx = std::max(1, static_cast<int>(box.x / cell));
  const int ny = std::max(1, static_cast<int>(box.y / cell));
  const int nz = std::max(1, static_cast<int>(box.z / cell));
  const double sx = nx / box.x, sy = ny / box.y, sz = nz / box.z;
  // Clamped before the cast: a sphere flung far (or to NaN) by a blown-up run must not overflow an int.
  auto index = [](double q, int cells) { return static_cast<int>(std::fmin(std::fmax(q, 0.0), cells - 1.0)); };
  auto cell_of = [&](std::size_t i, int& cx, int& cy, int& cz) {
    cx = index(p.x[i] * sx, nx);
    cy = index(p.y[i] * sy, ny);
    cz = index((p.z[i] - box_z) * sz, nz);
  };

  // Counting sort by cell, so neighbours sit close in memory. Cells go layer by layer (z slowest)
  // while a layer is short; in a long box the spheres of the layer above would sit a whole layer
  // away, out of the cache (the 100k paper scene: 4540 cells), so there the long axis goes slowest.
  const bool by_layer = nx * ny <= kCellsPerLayerInCache;
  const int stride_x = by_layer ? 1 : (nx >= ny ? ny * nz : 1);
  const int stride_y = by_layer ? nx : (nx >= ny ? 1 : nx * nz);
  const int stride_z = by_layer ? nx * ny : (nx >= ny ? ny : nx);
  const int ncell = nx * ny * nz;
  std::vector<int> cell_start(ncell + 1, 0), cell_index(n), cxs(n), cys(n), czs(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of(i, cxs[i], cys[i], czs[i]);
    cell_index[i] = czs[i] * stride_z + cys[i] * stride_y + cxs[i] * stride_x;
    ++cell_start[cell_index[i] + 1];
  }
  for (int c = 0; c < ncell; ++c) cell_start[c + 1] += cell_start[c];
  std::vector<int> order(n), fill(cell_start.begin(), cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[fill[cell_index[i]]++] = static_cast<int>(i);
  p.permute(order);

  // Sorted by cell, a sphere's partners m > i sit later in its own cell or in the neighbour cells
  // numbered after its own: only those are searched (half the stencil, no m > i test per pair),
  // and each cell's list of them is made once for all its spheres.
  start.assign(n + 1, 0);
  j.clear();
  int later[13];
  for (int c = 0; c < ncell; ++c) {
    if (cell_start[c] == cell_start[c + 1]) continue;
    const int first = order[cell_start[c]];  // the cell's grid coordinates, from one of its spheres
    const int cx = cxs[first], cy = cys[first], cz = czs[first];
    int nlater = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int kx = cx + dx, ky = cy + dy, kz = cz + dz;
          if (kx < 0 || kx >= nx || ky < 0 || ky >= ny || kz < 0 || kz >= nz) continue;
          const int k = kz * stride_z + ky * stride_y + kx * stride_x;
          if (k > c && cell_start[k] < cell_start[k + 1]) later[nlater++] = k;
        }
    for (int q = 1; q < nlater; ++q)  // ascending, so that each row comes out sorted (a long box's order is not the loop's)
      for (int r = q; r > 0 && later[r - 1] > later[r]; --r) std::swap(later[r - 1], later[r]);
    for (int i = cell_start[c]; i < cell_start[c + 1]; ++i) {
      const double xi = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i];
      auto search = [&](int from, int to) {
        for (int m = from; m < to; ++m) {
          const double ddx = xi - p.x[m], ddy = yi - p.y[m], ddz = zi - p.z[m];
          const double reach = ri + p.radius[m] + skin_m;  // summed as ever: a borderline pair stays where it was
          if (ddx * ddx + ddy * ddy + ddz * ddz < reach * reach) j.push_back(m);
        }
      };
      search(i + 1, cell_start[c + 1]);
      for (int q = 0; q < nlater; ++q) search(cell_start[later[q]], cell_start[later[q] + 1]);
      start[i + 1] = static_cast<int>(j.size());
    }
  }
  spring.assign(j.size(), TangentialSpring{});
  live.assign(j.size(), 0);
  if (carry) {
    // Each touching pair's spring goes to where its two spheres now sit: the new row of the one
    // now first, scanned for the other (rows are short and sorted; no search over all springs).
    new_slot_.resize(n);
    for (std::size_t k = 0; k < n; ++k) new_slot_[order[k]] = static_cast<int>(k);
    for (std::size_t oi = 0; oi < n; ++oi)
      for (int k = old_start_[oi]; k < old_start_[oi + 1]; ++k) {
        if (!(old_spring_[k].stiffness > 0)) continue;
        const int a = new_slot_[oi], b = new_slot_[old_j_[k]];
        const int row = std::min(a, b), partner = std::max(a, b);
        for (int q = start[row]; q < start[row + 1]; ++q)
          if (j[q] == partner) {
            spring[q] = old_spring_[k], live[q] = 1;
            break;
          }
      }
  }

  x0 = p.x;
  y0 = p.y;
  z0.resize(n);
  for (std::size_t i = 0; i < n; ++i) z0[i] = p.z[i] - box_z;
  ++builds;
}

bool NeighbourList::stale(const Particles& p, double box_z) const {
  return start.size() != p.n + 1 || moved_beyond_skin(p, box_z);
}

bool NeighbourList::moved_beyond_skin(const Particles& p, double box_z) const {
  const double limit2 = 0.25 * skin_m * skin_m;
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  const double* __restrict ox = x0.data();
  const double* __restrict oy = y0.data();
  const double* __restrict oz = z0.data();
  int moved = 0;  // an integer OR, so the loop vectorises and needs no early exit
  for (std::size_t i = 0; i < p.n; ++i) {
    const double dx = x[i] - ox[i], dy = y[i] - oy[i], dz = z[i] - box_z - oz[i];
    moved |= dx * dx + dy * dy + dz * dz > limit2;
  }
  return moved != 0;
}

}  // namespace rheomap
