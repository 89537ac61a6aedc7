#include "maps/sweep/refined_plane.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace rheomap {
namespace {

struct Planner {
  int na, nb;
  const RefineSettings& s;
  const std::function<PlanePoint(int, int)>& at;
  std::set<int> wanted;

  bool known(int i, int j) const {
    if (i < 0 || j < 0 || i >= na || j >= nb) return false;
    const PlanePoint p = at(i, j);
    return p.done && !p.failed && std::isfinite(p.psi);
  }

  // How far bilinear interpolation may miss psi across the cell along one axis: on each corner
  // line, the second divided difference through the cell's two corners and the nearest run point
  // of the same phase beyond either, times w^2 / 4 (a parabola's largest miss over a chord of
  // width w), less three standard deviations of what the points' intervals leave unresolved
  // (half-widths are 1.96 sigma), so that scatter alone rarely refines over a map's many triples.
  // 0 where no such triple exists.
  double bend(const PlaneCell& c, bool along_a) const {
    const int a0 = along_a ? c.i0 : c.j0, a1 = along_a ? c.i1 : c.j1, n = along_a ? na : nb;
    const std::string& label = at(c.i0, c.j0).label;
    double worst = 0;
    for (int line : along_a ? std::vector<int>{c.j0, c.j1} : std::vector<int>{c.i0, c.i1}) {
      auto get = [&](int x) { return along_a ? at(x, line) : at(line, x); };
      auto usable = [&](int x) { return (along_a ? known(x, line) : known(line, x)) && get(x).label == label; };
      if (!usable(a0) || !usable(a1)) continue;
      std::vector<int> outer;
      for (int x = a0 - 1; x >= 0; --x)
        if (usable(x)) {
          outer.push_back(x);
          break;
        }
      for (int x = a1 + 1; x < n; ++x)
        if (usable(x)) {
          outer.push_back(x);
          break;
        }
      for (int o : outer) {
        const int x[3] = {o, a0, a1};
        double f2 = 0, var = 0;
        for (int k = 0; k < 3; ++k) {
          double w = 1;  // the divided difference's weight on point k: 1 / prod (x_k - x_m)
          for (int m = 0; m < 3; ++m)
            if (m != k) w /= x[k] - x[m];
          const PlanePoint p = get(x[k]);
          f2 += w * p.psi;
          var += w * w * p.psi_half_width * p.psi_half_width;
        }
        const double width = a1 - a0;
        worst = std::max(worst, (std::abs(f2) - 1.5 * std::sqrt(var)) * width * width / 4);
      }
    }
    return worst;
  }

  // Which axes the cell must be split along: A where the corners differ across A (or psi bends
  // along A), f likewise; both where a corner failed or may hold two states.
  struct Split {
    bool a = false, b = false;
  };
  Split needs_splitting(const PlaneCell& c) const {
    const PlanePoint p00 = at(c.i0, c.j0), p10 = at(c.i1, c.j0), p01 = at(c.i0, c.j1), p11 = at(c.i1, c.j1);
    Split sp;
    for (const PlanePoint* p : {&p00, &p10, &p01, &p11})
      if (p->failed || p->multistable) sp.a = sp.b = true;
    sp.a |= p00.label != p10.label || p01.label != p11.label;
    sp.b |= p00.label != p01.label || p10.label != p11.label;
    const double mean_psi = (std::abs(p00.psi) + std::abs(p10.psi) + std::abs(p01.psi) + std::abs(p11.psi)) / 4;
    const double tol = std::max(s.psi_tolerance * mean_psi, s.psi_floor);
    if (!sp.a && !sp.b && std::isfinite(mean_psi)) {  // no psi (an undriven plane): labels alone
      sp.a = bend(c, true) > tol;
      sp.b = bend(c, false) > tol;
    }
    // Points already run inside the cell or on its edges (a neighbour's split put them there): one
    // whose label differs from the corners', that failed or is multistable, or whose psi the
    // corners' interpolation misses beyond the tolerance (and its interval), splits the cell across
    // the axis it lies inside of.
    for (int i = c.i0; i <= c.i1; ++i)
      for (int j = c.j0; j <= c.j1; ++j) {
        const bool inside_a = i > c.i0 && i<c.i1, inside_b = j> c.j0 && j < c.j1;
        if (!inside_a && !inside_b) continue;  // a corner
        const PlanePoint q = at(i, j);
        if (!q.done) continue;
        const double u = static_cast<double>(i - c.i0) / (c.i1 - c.i0), v = static_cast<double>(j - c.j0) / (c.j1 - c.j0);
        const double interpolated = (1 - u) * (1 - v) * p00.psi + u * (1 - v) * p10.psi + (1 - u) * v * p01.psi + u * v * p11.psi;
        const bool odd =
            q.failed || q.multistable || q.label != p00.label || std::abs(q.psi - interpolated) - 1.5 * q.psi_half_width > tol;
        if (!odd) continue;
        sp.a |= inside_a;
        sp.b |= inside_b;
      }
    sp.a &= c.i1 - c.i0 > 1;
    sp.b &= c.j1 - c.j0 > 1;
    return sp;
  }
};

std::vector<int> split(int lo, int hi) {
  if (hi - lo <= 1) return {lo, hi};
  return {lo, (lo + hi) / 2, hi};
}

}  // namespace

std::vector<int> coarse_indices(int n, int count) {
  if (n < 1) throw std::invalid_argument("coarse_indices: an empty axis");
  count = std::clamp(count, std::min(n, 2), n);  // both ends at least
  std::vector<int> out;
  for (int k = 0; k < count; ++k) {
    const int i = count == 1 ? 0 : static_cast<int>(std::lround(static_cast<double>(k) * (n - 1) / (count - 1)));
    if (out.empty() || out.back() != i) out.push_back(i);
  }
  return out;
}

RefinedPlan plan_refinement(int na, int nb, const RefineSettings& s, const std::function<PlanePoint(int, int)>& at) {
  if (na < 2 || nb < 2) throw std::invalid_argument("plan_refinement: a plane needs two points along each axis");
  Planner pl{na, nb, s, at, {}};
  const auto ia = coarse_indices(na, s.coarse_a), ib = coarse_indices(nb, s.coarse_b);
  for (int i : ia)
    for (int j : ib) pl.wanted.insert(i * nb + j);
  std::vector<PlaneCell> cells;
  for (std::size_t a = 0; a + 1 < ia.size(); ++a)
    for (std::size_t b = 0; b + 1 < ib.size(); ++b) cells.push_back({ia[a], ia[a + 1], ib[b], ib[b + 1]});
  RefinedPlan plan;
  plan.na = na, plan.nb = nb;
  // Each pass refines the cells whose corners are done; a cell waiting for a corner waits. The
  // psi test reads neighbours that later passes may add, so the plan is settled only when a pass
  // adds nothing.
  for (bool added = true; added;) {
    added = false;
    plan.leaves.clear();
    std::vector<PlaneCell> todo = cells;
    while (!todo.empty()) {
      const PlaneCell c = todo.back();
      todo.pop_back();
      const bool corners_done = at(c.i0, c.j0).done && at(c.i1, c.j0).done && at(c.i0, c.j1).done && at(c.i1, c.j1).done;
      if (!corners_done) continue;
      const Planner::Split sp = pl.needs_splitting(c);
      if (!sp.a && !sp.b) {
        plan.leaves.push_back(c);
        continue;
      }
      const auto si = sp.a ? split(c.i0, c.i1) : std::vector<int>{c.i0, c.i1};
      const auto sj = sp.b ? split(c.j0, c.j1) : std::vector<int>{c.j0, c.j1};
      for (int i : si)
        for (int j : sj) added |= pl.wanted.insert(i * nb + j).second;
      for (std::size_t a = 0; a + 1 < si.size(); ++a)
        for (std::size_t b = 0; b + 1 < sj.size(); ++b) todo.push_back({si[a], si[a + 1], sj[b], sj[b + 1]});
    }
  }
  plan.wanted.assign(pl.wanted.begin(), pl.wanted.end());
  for (int k : plan.wanted)
    if (!at(k / nb, k % nb).done) plan.missing.push_back(k);
  plan.leaf_of.assign(static_cast<std::size_t>(na) * nb, -1);
  // A point on the edge of two leaves reads the smaller: the larger first, the smaller over it.
  std::stable_sort(plan.leaves.begin(), plan.leaves.end(), [](const PlaneCell& a, const PlaneCell& b) {
    return (a.i1 - a.i0) * (a.j1 - a.j0) > (b.i1 - b.i0) * (b.j1 - b.j0);
  });
  for (std::size_t l = 0; l < plan.leaves.size(); ++l) {
    const PlaneCell& c = plan.leaves[l];
    for (int i = c.i0; i <= c.i1; ++i)
      for (int j = c.j0; j <= c.j1; ++j)
        if (!pl.wanted.count(i * nb + j) && !at(i, j).done) plan.leaf_of[i * nb + j] = static_cast<int>(l);
  }
  return plan;
}

InferredPoint infer(const RefinedPlan& plan, int i, int j, const std::function<PlanePoint(int, int)>& at) {
  const int l = plan.leaf_of.at(static_cast<std::size_t>(i) * plan.nb + j);
  if (l < 0) return {};
  const PlaneCell& c = plan.leaves[l];
  const double u = c.i1 > c.i0 ? static_cast<double>(i - c.i0) / (c.i1 - c.i0) : 0;
  const double v = c.j1 > c.j0 ? static_cast<double>(j - c.j0) / (c.j1 - c.j0) : 0;
  const PlanePoint p00 = at(c.i0, c.j0), p10 = at(c.i1, c.j0), p01 = at(c.i0, c.j1), p11 = at(c.i1, c.j1);
  InferredPoint out;
  out.psi = (1 - u) * (1 - v) * p00.psi + u * (1 - v) * p10.psi + (1 - u) * v * p01.psi + u * v * p11.psi;
  // A leaf's corners agree, or differ only across an axis one step wide: then the point lies on
  // one of the two edges along the other axis, whose ends agree.
  if (u == 0 || u == 1)
    out.label = (u == 0 ? p00 : p10).label;
  else
    out.label = (v == 0 || v == 1 ? (v == 0 ? p00 : p01) : p00).label;
  return out;
}

}  // namespace rheomap
