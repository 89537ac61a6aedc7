// A body or a gas from the spheres themselves: the centre of mass's share of the kinetic energy and
// the packing of the diameter next to the floor and the lid, on frames whose answers are known.
#include "maps/analysis/body_order.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace rheomap {
namespace {

constexpr double kR = 0.001;  // spheres of d = 2 mm in a 20 x 6 x 30 mm box
constexpr double kLx = 0.02, kLy = 0.006, kLz = 0.03;

// A simple-square monolayer of 10 x 3 spheres resting at height z0 (centres at z0 + r).
RunFrame layer(double z0, const std::function<Vec3(int)>& velocity) {
  RunFrame f;
  for (int k = 0; k < 30; ++k) {
    f.position.insert(f.position.end(), {static_cast<float>(kR + 2 * kR * (k % 10)), static_cast<float>(kR + 2 * kR * (k / 10)),
                                         static_cast<float>(z0 + kR)});
    const Vec3 v = velocity(k);
    f.velocity.insert(f.velocity.end(), {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)});
  }
  return f;
}

TEST(BodyOrder, ASphereInASlabHasTheVolumeOfItsSegment) {
  const double whole = 4.0 / 3.0 * std::numbers::pi * std::pow(kR, 3);
  EXPECT_NEAR(sphere_slab_volume_m3(kR, 0.0, -1.0, 1.0), whole, 1e-18);
  EXPECT_NEAR(sphere_slab_volume_m3(kR, 0.0, 0.0, 1.0), whole / 2, 1e-18);
  EXPECT_EQ(sphere_slab_volume_m3(kR, 0.0, 2 * kR, 1.0), 0.0);
  // A cap of height h = r / 2: pi h^2 (3 r - h) / 3.
  const double h = kR / 2;
  EXPECT_NEAR(sphere_slab_volume_m3(kR, 0.0, kR - h, 1.0), std::numbers::pi * h * h * (3 * kR - h) / 3, 1e-18);
}

TEST(BodyOrder, ABodyMovesAsOneAGasDoesNot) {
  std::vector<double> radius(30, kR);
  // The layer thrown up as one piece, a little jitter on each sphere: the centre of mass carries it all.
  BodyOrderSums body(radius, kLx, kLz, kLx * kLy, 1);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> jitter(0.0, 0.01);
  for (int j = 0; j < 10; ++j) body.add(layer(0.005, [&](int) { return Vec3{jitter(rng), jitter(rng), 0.3 + jitter(rng)}; }), 0);
  EXPECT_GT(body.collective_motion(), 100);
  // The same spheres flying every way at 0.3 m/s with no common motion: a gas.
  BodyOrderSums gas(radius, kLx, kLz, kLx * kLy, 1);
  std::normal_distribution<double> thermal(0.0, 0.3);
  for (int j = 0; j < 10; ++j) gas.add(layer(0.005, [&](int) { return Vec3{thermal(rng), thermal(rng), thermal(rng)}; }), 0);
  EXPECT_LT(gas.collective_motion(), 0.1);
  // Flat: every column moves alike; the gas's columns average its agitation out.
  EXPECT_LT(body.column_wave_m_s(), 0.01);
  EXPECT_LT(gas.column_wave_m_s(), 0.3);
  // A standing wave: the left half rises at 0.5 m/s while the right half falls.
  BodyOrderSums wave(radius, kLx, kLz, kLx * kLy, 1);
  wave.add(layer(0.005, [](int k) { return Vec3{0, 0, k % 10 < 5 ? 0.5 : -0.5}; }), 0);
  // A square wave of +-0.5 over 5 columns (the middle one holds both halves): its first mode is
  // 0.5 x 4/pi in the limit of many columns, 0.707 here; of the order of the halves' speed.
  EXPECT_GT(wave.column_wave_m_s(), 0.5);
  EXPECT_LT(wave.column_wave_m_s(), 1.0);
}

TEST(BodyOrder, TheFloorLayerIsDenseInTheBinWhereTheBedLands) {
  std::vector<double> radius(30, kR);
  BodyOrderSums s(radius, kLx, kLz, kLx * kLy, 4);
  const auto still = [](int) { return Vec3{}; };
  // On the floor in bin 0, 8 d up in bins 1-3, at the lid in bin 3's second frame.
  s.add(layer(0.0, still), 0);
  s.add(layer(0.016, still), 1);
  s.add(layer(0.016, still), 2);
  s.add(layer(0.016, still), 3);
  s.add(layer(kLz - 2 * kR, still), 3);
  // 30 spheres in a 20 x 6 x 2 mm slab: 30 (4/3 pi r^3) / (20 x 6 x 2 mm^3) = pi / 6.
  EXPECT_NEAR(s.floor_layer_phi(), std::numbers::pi / 6, 1e-6) << "bin 0, undiluted by the bins in flight";
  EXPECT_NEAR(s.lid_layer_phi(), std::numbers::pi / 12, 1e-6) << "bin 3: one frame of two at the lid";
}

// An empty box (a host run alone) has no bed: every measure reads nothing, not NaN, and no column
// width is made from a diameter of 0 (an inf cast to int: this fails under UBSan, scripts/sanitize,
// where `rheomap frf` of an empty box stopped; a release build happened to read 4 columns).
TEST(BodyOrder, AnEmptyBoxMeasuresNothing) {
  BodyOrderSums s({}, kLx, kLz, kLx * kLy, 2);
  RunFrame f;
  f.box_z_m = 0.001, f.box_vz_m_s = 0.2;
  for (int bin : {0, 1, 0}) s.add(f, bin);
  EXPECT_EQ(s.collective_motion(), 0.0);
  EXPECT_EQ(s.column_wave_m_s(), 0.0);
  EXPECT_EQ(s.floor_layer_phi(), 0.0);
  EXPECT_EQ(s.lid_layer_phi(), 0.0);
}

}  // namespace
}  // namespace rheomap
