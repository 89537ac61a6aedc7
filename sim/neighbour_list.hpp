#pragma once
// Cell grid with a Verlet skin: a half pair list (j > i) in CSR form over
// particles sorted by cell. Tangential springs live in flat arrays parallel to
// the pair list and are carried over, through the re-sort, when the list is rebuilt.
#include <cstdint>
#include <vector>

#include "sim/particles.hpp"

namespace rheomap {

struct NeighbourList {
  std::vector<int> start;  // pairs of i: [start[i], start[i+1])
  std::vector<int> j;
  std::vector<TangentialSpring> spring;  // of each pair (zero when not touching)
  // 1 while the pair's spring is live: the force loop reads springs only of pairs in contact.
  std::vector<std::uint8_t> live;
  std::vector<double> x0, y0, z0;  // container-frame positions at the last build
  double skin_m = 0;
  long builds = 0;  // how often the list was rebuilt (in summary.json)

  // Sort particles by cell (permuting p) and rebuild pairs within r_i + r_j + skin.
  void build(Particles& p, Vec3 box_size_m, double box_z_m, bool keep_history);
  // True when some particle moved more than half the skin relative to the container.
  bool stale(const Particles& p, double box_z_m) const;
  // The displacement test alone (the list must match p in size).
  bool moved_beyond_skin(const Particles& p, double box_z_m) const;

 private:
  // The last list while the next is built (its springs carried over), and each old slot's new one.
  std::vector<int> old_start_, old_j_, new_slot_;
  std::vector<TangentialSpring> old_spring_;
};

}  // namespace rheomap
