// Insertion: polydisperse diameters as asked, every sphere inside the box, none overlapping (at
// random, or on a loose lattice for dense fills);
// the fill cache key follows the bed's inputs and ignores the drive; a damaged cache is never used.
#include "sim/fill.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "sim/fill_cache.hpp"
#include "sim/h5.hpp"
#include "tests/sim/test_support.hpp"

namespace rheomap::test {
namespace {

void expect_inside_and_apart(const Scene& s, const std::vector<SphereState>& sp) {
  for (std::size_t a = 0; a < sp.size(); ++a) {
    const double r = sp[a].diameter_m / 2;
    const Vec3 c = sp[a].position_m;
    ASSERT_TRUE(c.x >= r && c.y >= r && c.z >= r && c.x <= s.container.size_m.x - r && c.y <= s.container.size_m.y - r &&
                c.z <= s.container.size_m.z - r);
    for (std::size_t b = a + 1; b < sp.size(); ++b) {
      const double rr = r + sp[b].diameter_m / 2;
      ASSERT_GE(norm2(c - sp[b].position_m), rr * rr) << a << " overlaps " << b;
    }
  }
}

TEST(Fill, UniformRangeOfDiameters) {
  const Scene s = scene_from("[particles]\ncount = 1500\ndiameter_range_m = [0.0015, 0.0025]\n");
  const auto sp = random_insertion(s);
  ASSERT_EQ(sp.size(), 1500u);
  double mean = 0, lo = 1, hi = 0;
  for (const auto& p : sp) mean += p.diameter_m / sp.size(), lo = std::min(lo, p.diameter_m), hi = std::max(hi, p.diameter_m);
  EXPECT_GE(lo, 0.0015);
  EXPECT_LE(hi, 0.0025);
  EXPECT_NEAR(mean, 0.002, 0.002 * 0.03);  // uniform: mean (lo + hi) / 2
  EXPECT_LT(lo, 0.00155);                  // and the whole range is used
  EXPECT_GT(hi, 0.00245);
  expect_inside_and_apart(s, sp);
}

TEST(Fill, ListOfDiametersTakenInTurn) {
  const Scene s = scene_from("[particles]\ncount = 300\ndiameter_list_m = [0.001, 0.002, 0.003]\n");
  const auto d = sphere_diameters(s);
  for (std::size_t k = 0; k < d.size(); ++k) EXPECT_DOUBLE_EQ(d[k], 0.001 * (k % 3 + 1));
  expect_inside_and_apart(s, random_insertion(s));
}

TEST(Fill, TooFullForInsertionIsABadInputNamingTheCount) {
  // Below the 0.6 volume bound, above what random insertion reaches (~0.38).
  const Scene s = scene_from("[container]\nsize_m = [0.02, 0.02, 0.02]\n[particles]\ncount = 950\n");
  try {
    random_insertion(s);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("particles.count"), std::string::npos);
  }
}

TEST(Fill, DenseFillsStartOnALooseLattice) {
  // 0.42 of the box: beyond random insertion, within the lattice's 841 sites.
  const Scene dense = scene_from("[container]\nsize_m = [0.02, 0.02, 0.02]\n[particles]\ncount = 800\n");
  bool lattice = false;
  const auto sp = random_insertion(dense, &lattice);
  EXPECT_TRUE(lattice);
  ASSERT_EQ(sp.size(), 800u);
  expect_inside_and_apart(dense, sp);
  // Filled from the floor up: nothing higher than the layers 800 spheres need (10 of 11).
  for (const auto& p : sp) EXPECT_LT(p.position_m.z, 0.001 + 9.5 * 1.02 * 0.002 * std::sqrt(3.0) / 2 + 0.001);
  // A fill random insertion manages stays random.
  const Scene loose = scene_from("[container]\nsize_m = [0.02, 0.02, 0.02]\n[particles]\ncount = 300\n");
  random_insertion(loose, &lattice);
  EXPECT_FALSE(lattice);
}

TEST(Fill, CacheKeyIgnoresTheDriveAndFollowsTheBed) {
  const std::string base = "[particles]\ncount = 100\n";
  const std::string k = fill_cache_key(scene_from(base));
  EXPECT_EQ(k, fill_cache_key(scene_from(base, {"drive.amplitude_m=0.004", "drive.frequency_hz=90"})));
  EXPECT_NE(k, fill_cache_key(scene_from(base, {"particles.seed=2"})));
  EXPECT_NE(k, fill_cache_key(scene_from(base, {"contact.friction=0.5"})));
  EXPECT_NE(k, fill_cache_key(scene_from(base, {"numerics.stiffness_scale=1e-2"})));
}

// A cached fill is used only when whole: a changed value (its checksum fails) or a cut file is set
// aside (kept, renamed .damaged), said in the fill's record, and the bed settles afresh to the same
// spheres, cached again.
TEST(Fill, ADamagedCacheIsSetAsideAndTheBedSettlesAfresh) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("rheomap_fill_cache_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Scene s = scene_from("[container]\nsize_m = [0.01, 0.006, 0.02]\n[particles]\ncount = 20\nseed = 5\n");
  FillOptions opt;
  opt.cache_dir = dir.string();
  FillInfo made;
  const auto settled = initial_spheres(s, opt, made);
  ASSERT_FALSE(made.from_cache);
  ASSERT_TRUE(fs::exists(made.cache_file));
  FillInfo used;
  EXPECT_EQ(initial_spheres(s, opt, used).at(7).position_m.z, settled.at(7).position_m.z);
  EXPECT_TRUE(used.from_cache);
  EXPECT_TRUE(used.cache_set_aside.empty());

  // One height changed, the file otherwise as written.
  {
    std::vector<SphereState> read;
    FillInfo info;
    std::string why;
    ASSERT_EQ(read_fill_cache(made.cache_file, 20, read, info, why), FillCacheRead::kUsed);
    const h5::Handle f = h5::open_file_write(made.cache_file);
    auto x = h5::read_doubles(f, "position");
    x[3 * 7 + 2] += 1e-3;
    ASSERT_GE(H5Ldelete(f, "position", H5P_DEFAULT), 0);
    h5::write_array(f, "position", x, {20, 3});
  }
  std::vector<SphereState> read;
  FillInfo info;
  std::string why;
  EXPECT_EQ(read_fill_cache(made.cache_file, 20, read, info, why), FillCacheRead::kDamaged);
  EXPECT_NE(why.find("checksum"), std::string::npos) << why;
  EXPECT_EQ(read_fill_cache(made.cache_file, 21, read, info, why), FillCacheRead::kDamaged);  // another count
  FillInfo again;
  const auto resettled = initial_spheres(s, opt, again);
  EXPECT_FALSE(again.from_cache);
  EXPECT_NE(again.cache_set_aside.find("checksum"), std::string::npos) << again.cache_set_aside;
  EXPECT_NE(again.cache_set_aside.find("settled afresh"), std::string::npos);
  EXPECT_TRUE(fs::exists(made.cache_file + ".damaged"));
  EXPECT_EQ(resettled.at(7).position_m.z, settled.at(7).position_m.z);
  EXPECT_EQ(read_fill_cache(made.cache_file, 20, read, info, why), FillCacheRead::kUsed);  // cached again

  // Cut in half: unreadable, set aside the same way.
  const auto size = fs::file_size(made.cache_file);
  fs::resize_file(made.cache_file, size / 2);
  EXPECT_EQ(read_fill_cache(made.cache_file, 20, read, info, why), FillCacheRead::kDamaged);
  EXPECT_NE(why.find("unreadable"), std::string::npos) << why;
  FillInfo cut;
  EXPECT_EQ(initial_spheres(s, opt, cut).at(7).position_m.z, settled.at(7).position_m.z);
  EXPECT_NE(cut.cache_set_aside.find("unreadable"), std::string::npos) << cut.cache_set_aside;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rheomap::test
