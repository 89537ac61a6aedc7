// Coarse-graining against numbers known without the code: a lattice's packing fraction, the total
// mass, a uniform translation, and a velocity distribution of known variance.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "maps/analysis/cg_fields.hpp"

namespace rheomap::cg {
namespace {

constexpr double kRho = 7800, kD = 0.002;

// A simple cubic lattice of spacing d filling a 40 x 6 x 40 mm box (20 x 3 x 20 spheres).
struct Lattice {
  std::vector<float> pos, vel;
  std::vector<double> radius;
  Lattice() {
    for (int k = 0; k < 20; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 20; ++i) {
          pos.insert(pos.end(), {float(kD * (i + 0.5)), float(kD * (j + 0.5)), float(kD * (k + 0.5))});
          vel.insert(vel.end(), {0.f, 0.f, 0.f});
          radius.push_back(kD / 2);
        }
  }
  SphereFrame frame(double box_z = 0) const { return {pos.data(), vel.data(), radius.data(), radius.size(), box_z, kRho}; }
};

const PlaneCells kCells = cells_for_box(0.04, 0.006, 0.04, kD / 2);
const CoarseGrainer<GaussianKernel> kCg(kCells, GaussianKernel{kD / 2});

Fields grain(const std::vector<SphereFrame>& frames) {
  FieldSums s;
  s.resize(kCells.cells());
  for (const auto& f : frames) kCg.accumulate(f, s);
  return fields_from(kCells, s);
}

bool bulk(int i, int k) {  // more than 3 w = 1.5 d from every wall
  const double x = kCells.x_m(i), z = kCells.z_m(k);
  return x > 2 * kD && x < 0.04 - 2 * kD && z > 2 * kD && z < 0.04 - 2 * kD;
}

TEST(CoarseGraining, LatticeHasItsPackingFractionInTheBulk) {
  const Lattice L;
  const Fields f = grain({L.frame()});
  const double expected = std::numbers::pi / 6;  // spheres of diameter d on a cubic lattice of spacing d
  for (int k = 0; k < kCells.nz; ++k)
    for (int i = 0; i < kCells.nx; ++i)
      if (bulk(i, k)) {
        EXPECT_NEAR(f.packing_fraction[k * kCells.nx + i] / expected, 1.0, 0.01) << i << "," << k;
      }
}

TEST(CoarseGraining, DensityIntegratesToTheTotalMassWallsIncluded) {
  Lattice L;
  for (std::size_t p = 0; p < L.radius.size(); ++p) L.pos[3 * p + 2] += 0.003f;  // lab frame, box raised 3 mm
  const Fields f = grain({L.frame(0.003)});
  double mass = 0;
  for (double rho : f.density_kg_m3) mass += rho * kCells.cell_volume_m3();
  const double expected = L.radius.size() * kRho * std::numbers::pi / 6 * kD * kD * kD;
  EXPECT_NEAR(mass / expected, 1.0, 1e-3);
}

TEST(CoarseGraining, UniformTranslationHasThatVelocityAndNoTemperature) {
  Lattice L;
  for (std::size_t p = 0; p < L.radius.size(); ++p) L.vel[3 * p] = 0.3f, L.vel[3 * p + 2] = -0.2f;
  const Fields f = grain({L.frame()});
  for (int c = 0; c < kCells.cells(); ++c) {
    if (!(f.density_kg_m3[c] > 1.0)) continue;
    EXPECT_NEAR(f.vx_m_s[c], 0.3, 1e-6);
    EXPECT_NEAR(f.vz_m_s[c], -0.2, 1e-6);
    if (!std::isnan(f.temperature_m2_s2[c])) {
      EXPECT_NEAR(f.temperature_m2_s2[c], 0.0, 1e-9);
    }
  }
}

TEST(CoarseGraining, RandomVelocitiesGiveTheirVariance) {
  const double sigma = 0.05;  // m/s per component: T = sigma^2
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss(0.0, sigma);
  std::vector<Lattice> frames(20);
  std::vector<SphereFrame> views;
  for (auto& L : frames) {
    for (auto& v : L.vel) v = static_cast<float>(gauss(rng) + 0.1);  // a drift too: it must not count
    views.push_back(L.frame());
  }
  const Fields f = grain(views);
  double t = 0, w = 0;
  for (int k = 0; k < kCells.nz; ++k)
    for (int i = 0; i < kCells.nx; ++i)
      if (bulk(i, k))
        t += f.temperature_m2_s2[k * kCells.nx + i] * f.density_kg_m3[k * kCells.nx + i], w += f.density_kg_m3[k * kCells.nx + i];
  EXPECT_NEAR(t / w / (sigma * sigma), 1.0, 0.02);
}

// A slab bouncing in a shaken box (the box's floor at -A cos(theta), the slab B sin(theta) above its
// mean place in the box): the mean flow in the box's cells is nothing, as no sphere goes anywhere
// over a cycle. In the lab frame the upper cells, filled while the box rises, read nearly A omega
// up and the lower ones as much down: the drift a mass-weighted lab mean draws.
TEST(CoarseGraining, ABedBouncingInAShakenBoxHasNoMeanFlowInTheBox) {
  const double A = 0.002, B = 0.008, w = 2 * std::numbers::pi * 30;
  std::vector<Lattice> frames(64);
  std::vector<SphereFrame> views;
  for (int j = 0; j < 64; ++j) {
    Lattice& L = frames[j];
    const double theta = 2 * std::numbers::pi * j / 64, box_z = -A * std::cos(theta), box_vz = A * w * std::sin(theta);
    std::vector<float> pos, vel;
    std::vector<double> radius;
    for (std::size_t p = 0; p < L.radius.size(); ++p)
      if (L.pos[3 * p + 2] < 6 * kD) {  // the lattice's lowest six layers: a slab 12 mm thick, 16 mm up on average
        pos.insert(pos.end(), {L.pos[3 * p], L.pos[3 * p + 1], float(box_z + L.pos[3 * p + 2] + 0.010 + B * std::sin(theta))});
        vel.insert(vel.end(), {0.f, 0.f, float(box_vz + B * w * std::cos(theta))});
        radius.push_back(L.radius[p]);
      }
    L.pos = pos, L.vel = vel, L.radius = radius;
    SphereFrame f = L.frame(box_z);
    f.box_vz_m_s = box_vz;
    views.push_back(f);
  }
  const Fields f = grain(views);
  double top = 0;
  for (double rho : f.density_kg_m3) top = std::max(top, rho);
  int filled = 0;
  for (int c = 0; c < kCells.cells(); ++c) {
    if (!(f.density_kg_m3[c] > 0.01 * top)) continue;
    ++filled;
    EXPECT_LT(std::fabs(f.vz_m_s[c]), 1e-3 * B * w) << "cell " << c % kCells.nx << ", " << c / kCells.nx;
    EXPECT_LT(std::fabs(f.vx_m_s[c]), 1e-6);
  }
  EXPECT_GT(filled, kCells.cells() / 2);
}

// The kernel is a swappable part: Lucy's kernel (cutoff 3 d/2) keeps the mass and finds the
// lattice's packing fraction too.
TEST(CoarseGraining, AnotherKernelServesTheSameFields) {
  const CoarseGrainer<LucyKernel> lucy(kCells, LucyKernel{1.5 * kD});
  const Lattice L;
  FieldSums s;
  s.resize(kCells.cells());
  lucy.accumulate(L.frame(), s);
  const Fields f = fields_from(kCells, s);
  double mass = 0;
  for (double rho : f.density_kg_m3) mass += rho * kCells.cell_volume_m3();
  EXPECT_NEAR(mass / (L.radius.size() * kRho * std::numbers::pi / 6 * kD * kD * kD), 1.0, 1e-3);
  for (int k = 0; k < kCells.nz; ++k)
    for (int i = 0; i < kCells.nx; ++i)
      if (bulk(i, k)) {
        EXPECT_NEAR(f.packing_fraction[k * kCells.nx + i] / (std::numbers::pi / 6), 1.0, 0.01) << i << "," << k;
      }
}

}  // namespace
}  // namespace rheomap::cg
