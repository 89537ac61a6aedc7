// The pair list against brute force, in the paper's box and in one 50 times longer (the 100k
// scene's), where the cells go along the long axis so that a sphere's neighbours sit a few slots
// away, not a whole layer of cells (the layer-by-layer order put them up to 3671 slots away here).
#include "sim/neighbour_list.hpp"

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include <gtest/gtest.h>

namespace rheomap {
namespace {

constexpr double kR = 1e-3, kSkin = 0.2e-3;

// n spheres at random in the bottom `bed_m` of a box (overlaps do not matter to the list).
Particles random_bed(std::size_t n, Vec3 box, double bed_m, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(kR, box.x - kR), uy(kR, box.y - kR), uz(kR, bed_m);
  Particles p;
  p.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    p.x[k] = ux(rng), p.y[k] = uy(rng), p.z[k] = uz(rng);
    p.radius[k] = kR, p.id[k] = static_cast<int>(k);
  }
  return p;
}

struct ListCheck {
  std::size_t missing = 0, extra = 0, pairs = 0;
  long largest_slot_gap = 0;
};

ListCheck check_against_brute_force(Vec3 box, std::size_t n) {
  Particles p = random_bed(n, box, 0.02, 3);
  NeighbourList list;
  list.skin_m = kSkin;
  list.build(p, box, 0.0, false);
  std::set<std::pair<int, int>> listed;  // by id
  ListCheck c;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = list.start[i]; k < list.start[i + 1]; ++k) {
      const int j = list.j[k];
      EXPECT_GT(j, static_cast<int>(i));
      listed.insert(std::minmax(p.id[i], p.id[j]));
      c.largest_slot_gap = std::max(c.largest_slot_gap, static_cast<long>(j) - static_cast<long>(i));
    }
  const double reach = 2 * kR + kSkin;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      const double dx = p.x[a] - p.x[b], dy = p.y[a] - p.y[b], dz = p.z[a] - p.z[b];
      if (dx * dx + dy * dy + dz * dz >= reach * reach) continue;
      ++c.pairs;
      if (!listed.count(std::minmax(p.id[a], p.id[b]))) ++c.missing;
    }
  c.extra = listed.size() - (c.pairs - c.missing);
  return c;
}

TEST(NeighbourList, ThePaperBoxListsEveryPairWithinTheSkinOnce) {
  const ListCheck c = check_against_brute_force({0.1, 0.006, 0.05}, 2000);
  EXPECT_GT(c.pairs, 1000u);  // a bed, not a gas: the check has pairs to miss
  EXPECT_EQ(c.missing, 0u);
  EXPECT_EQ(c.extra, 0u);
}

TEST(NeighbourList, ALongBoxListsEveryPairAndKeepsNeighboursClose) {
  const ListCheck c = check_against_brute_force({5.0, 0.006, 0.05}, 20000);
  EXPECT_GT(c.pairs, 10000u);
  EXPECT_EQ(c.missing, 0u);
  EXPECT_EQ(c.extra, 0u);
  // Cells along x: a neighbour is at most the next slab of cells away (2 x 22 cells; 21 slots
  // here); layer by layer it was up to a whole layer (4540 cells; 3671 slots).
  EXPECT_LT(c.largest_slot_gap, 200);
}

}  // namespace
}  // namespace rheomap
