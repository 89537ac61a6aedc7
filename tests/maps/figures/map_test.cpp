// rheomap map on a sweep folder written by hand (sweep.json and each point's summary): the
// ranking by psi, the side-by-side maps of a parameter study and the outlines of each value's
// high-damping region, checked where they must be.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include <gtest/gtest.h>

#include "render/image.hpp"

namespace fs = std::filesystem;

namespace {

std::string run_and_capture(const std::string& cmd, int& code) {
  std::string out;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int s = ::pclose(p);
  code = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return out;
}

// A 2 (gap) x 2 (A) x 2 (f) study. Leidenfrost: at gap 4 mm only in cell (A1, f1); at gap 6 mm
// in (A0, f1) and (A1, f1). psi = 1 + point number / 10, except where said.
fs::path make_study() {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_map_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  nlohmann::json sj;
  sj["axes"] = {{{"key", "container.size_m[1]"}, {"values", {0.004, 0.006}}},
                {{"key", "drive.amplitude_m"}, {"values", {0.001, 0.003}}},
                {{"key", "drive.frequency_hz"}, {"values", {20.0, 60.0}}}};
  for (int n = 0; n < 8; ++n) {
    const int gap = n / 4, a = (n / 2) % 2, f = n % 2;
    char folder[8];
    std::snprintf(folder, sizeof folder, "p%03d", n);
    sj["points"].push_back(
        {{"index", n}, {"folder", folder}, {"values", {gap ? 0.006 : 0.004, a ? 0.003 : 0.001, f ? 60.0 : 20.0}}});
    const bool leiden = f == 1 && (a == 1 || gap == 1);
    nlohmann::json s = {{"phase", leiden ? "leidenfrost" : "bouncing_bed"},
                        {"specific_damping_capacity", n == 5 ? 9.0 : 1.0 + n / 10.0},
                        {"gamma", 1.0},
                        {"amplitude_m", 0.001},
                        {"frequency_hz", 20.0},
                        {"status", "ok"}};
    fs::create_directories(dir / folder);
    std::ofstream(dir / folder / "summary.json") << s.dump();
  }
  std::ofstream(dir / "sweep.json") << sj.dump();
  return dir;
}

// Pixels of colour c (within 2 per channel) in [x0, x1) x [y0, y1) (y from the bottom): count and bounding box.
struct Found {
  int n = 0, x_min = 1 << 30, y_min = 1 << 30, x_max = -1, y_max = -1;
};
Found find_colour(const rheomap::render::Image& img, std::array<int, 3> c, int x0, int x1, int y0, int y1) {
  Found f;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = img.at(x, y);
      if (std::abs(p[0] - c[0]) <= 2 && std::abs(p[1] - c[1]) <= 2 && std::abs(p[2] - c[2]) <= 2) {
        ++f.n;
        f.x_min = std::min(f.x_min, x), f.x_max = std::max(f.x_max, x);
        f.y_min = std::min(f.y_min, y), f.y_max = std::max(f.y_max, y);
      }
    }
  return f;
}

TEST(Map, StudyRanksByPsiAndOutlinesEachValuesRegion) {
  const fs::path dir = make_study();
  int code = 0;
  const std::string out = run_and_capture(std::string(RHEOMAP_BINARY) + " map " + dir.string(), code);
  ASSERT_EQ(code, 0) << out;
  // The printed ranking: p005 (psi 9) first and marked as suspended, then by psi downwards.
  const auto first = out.find("   1  p005"), second = out.find("   2  p007"), last = out.find("   8  p000");
  ASSERT_NE(first, std::string::npos) << out;
  const std::string row = out.substr(first, out.find('\n', first) - first);
  EXPECT_TRUE(row.ends_with("  yes")) << row;
  EXPECT_TRUE(second != std::string::npos && last != std::string::npos && first < second && second < last) << out;
  // sweep.csv carries the rank and the suspended mark.
  std::ifstream csv(dir / "sweep.csv");
  std::string line, p005;
  while (std::getline(csv, line))
    if (line.starts_with("p005,")) p005 = line;
  EXPECT_NE(p005.find(",1,yes,"), std::string::npos) << p005;
  // One phase map per gap value, one under the other: side by side (2560 px) a screen would
  // show them at half size, their text under 11 px.
  const auto map = rheomap::render::read_png((dir / "phase_map.png").string());
  EXPECT_EQ(map.width, 1280);
  EXPECT_EQ(map.height, 2 * 800);
  // Each picture says what made it: the program's version and the command.
  std::map<std::string, std::string> text;
  for (const auto& [key, value] : rheomap::render::read_png_text((dir / "phase_map.png").string())) text[key] = value;
  EXPECT_TRUE(text["Software"].starts_with("rheomap 0.")) << text["Software"];
  EXPECT_EQ(text["Comment"], "rheomap map " + dir.string());
  // The study picture: a panel of 720 x 640 for Leidenfrost alone (the other high-damping phases
  // hold no point: no empty panels); its plot spans x 130..690, y 100..490, 2 x 2 cells of 195 px
  // centred at (410, 295).
  const auto study = rheomap::render::read_png((dir / "hdsp_regions.png").string());
  ASSERT_EQ(study.width, 720);
  const std::array<int, 3> blue{31, 119, 180}, red{214, 39, 40};  // gap 4 mm, gap 6 mm
  const Found b = find_colour(study, blue, 130, 690, 100, 500), r = find_colour(study, red, 130, 690, 100, 500);
  ASSERT_GT(b.n, 500);
  ASSERT_GT(r.n, 500);
  // Gap 4 mm: cell (1, 1) only, its outline shifted 0.025 cells down-left: x 405..600, y 290..485.
  EXPECT_NEAR(b.x_min, 405, 4);
  EXPECT_NEAR(b.x_max, 600, 4);
  EXPECT_NEAR(b.y_min, 290, 4);
  // Gap 6 mm: cells (0, 1) and (1, 1), shifted up-right: x 220..610.
  EXPECT_NEAR(r.x_min, 220, 4);
  EXPECT_NEAR(r.x_max, 610, 4);
  EXPECT_NEAR(r.y_min, 300, 4);
  // Every point a bouncing bed: no such picture (the earlier one removed), and the map says why.
  for (int n = 0; n < 8; ++n) {
    char folder[8];
    std::snprintf(folder, sizeof folder, "p%03d", n);
    std::ofstream(dir / folder / "summary.json")
        << nlohmann::json{{"phase", "bouncing_bed"}, {"specific_damping_capacity", 1.0 + n / 10.0}, {"gamma", 1.0}, {"status", "ok"}}.dump();
  }
  const std::string again = run_and_capture(std::string(RHEOMAP_BINARY) + " map " + dir.string(), code);
  ASSERT_EQ(code, 0) << again;
  EXPECT_FALSE(fs::exists(dir / "hdsp_regions.png"));
  EXPECT_NE(again.find("no point is in a high-damping suspended phase"), std::string::npos) << again;
  fs::remove_all(dir);
}

// A line of points (one axis, a search along f): their montage in one row and psi against Gamma,
// no plane maps. Each point's tile as a sweep keeps it (montage_tile.png), here one flat colour.
TEST(Map, ALineOfPointsGetsItsMontageInOneRowAndItsDamping) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_map_line_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  nlohmann::json sj;
  sj["axes"] = {{{"key", "drive.frequency_hz"}, {"values", {30.0, 60.0, 90.0}}}};
  rheomap::render::Image tile;
  tile.width = 336, tile.height = 200;  // the montage's tile size
  tile.rgb.assign(static_cast<std::size_t>(tile.width) * tile.height * 3, 0);
  for (std::size_t k = 0; k < tile.rgb.size(); k += 3) tile.rgb[k] = 10, tile.rgb[k + 1] = 200, tile.rgb[k + 2] = 10;
  for (int n = 0; n < 3; ++n) {
    const std::string folder = "p00" + std::to_string(n);
    sj["points"].push_back({{"index", n}, {"folder", folder}, {"values", {30.0 * (n + 1)}}});
    fs::create_directories(dir / folder);
    std::ofstream(dir / folder / "summary.json") << nlohmann::json{{"phase", "leidenfrost"},
                                                                   {"specific_damping_capacity", 0.3 - 0.05 * n},
                                                                   {"gamma", 20.0 * (n + 1)},
                                                                   {"amplitude_m", 0.004},
                                                                   {"frequency_hz", 30.0 * (n + 1)},
                                                                   {"status", "ok"}}
                                                        .dump();
    rheomap::render::write_png(tile, (dir / folder / "montage_tile.png").string());
  }
  std::ofstream(dir / "sweep.json") << sj.dump();
  int code = 0;
  const std::string out = run_and_capture(std::string(RHEOMAP_BINARY) + " map " + dir.string(), code);
  ASSERT_EQ(code, 0) << out;
  EXPECT_TRUE(fs::exists(dir / "damping_vs_gamma.png")) << out;
  EXPECT_FALSE(fs::exists(dir / "phase_map.png")) << "no plane to map";
  const auto montage = rheomap::render::read_png((dir / "montage.png").string());
  // The three tiles side by side on one row: three runs of their colour across the picture's middle band.
  int runs = 0, y_lo = montage.height, y_hi = 0;
  for (int y = 0; y < montage.height; ++y)
    for (int x = 0; x < montage.width; ++x)
      if (const unsigned char* p = montage.at(x, y); p[0] == 10 && p[1] == 200 && p[2] == 10) y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  ASSERT_LT(y_lo, y_hi) << "the tiles are drawn";
  const int y = (y_lo + y_hi) / 2;
  bool inside = false;
  for (int x = 0; x < montage.width; ++x) {
    const unsigned char* p = montage.at(x, y);
    const bool tile_colour = p[0] == 10 && p[1] == 200 && p[2] == 10;
    runs += tile_colour && !inside;
    inside = tile_colour;
  }
  EXPECT_EQ(runs, 3);
  // The picture as tall as its one row and the key need: the tiles fill a quarter of its height or
  // more (drawn at a full plane's height, most of it was white).
  EXPECT_LT(montage.height, 1000);
  EXPECT_GT(y_hi - y_lo, montage.height / 4);
  fs::remove_all(dir);
}

// A sweep.json written by someone else is read as untrusted: a folder out of the sweep, a negative
// index or an axis with no values is exit 2 naming the file, before anything reads with it.
TEST(Map, AHostileManifestIsRefusedBeforeAnythingIndexesWithIt) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_map_hostile_" + std::to_string(::getpid()));
  const std::vector<std::pair<std::string, nlohmann::json>> cases = {
      {"a folder outside the sweep", {{"axes", {{{"key", "drive.frequency_hz"}, {"values", {30.0}}}}},
                                      {"points", {{{"index", 0}, {"folder", "../elsewhere"}, {"values", {30.0}}}}}}},
      {"a negative index", {{"axes", {{{"key", "drive.frequency_hz"}, {"values", {30.0}}}}},
                            {"points", {{{"index", -3}, {"folder", "p000"}, {"values", {30.0}}}}}}},
      {"an axis without values", {{"axes", {{{"key", "drive.frequency_hz"}, {"values", nlohmann::json::array()}}}},
                                  {"points", {{{"index", 0}, {"folder", "p000"}, {"values", {30.0}}}}}}}};
  for (const auto& [what, manifest] : cases) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "sweep.json") << manifest.dump();
    int code = 0;
    const std::string out = run_and_capture(std::string(RHEOMAP_BINARY) + " map " + dir.string(), code);
    EXPECT_EQ(code, 2) << what << ": " << out;
    EXPECT_NE(out.find("sweep.json"), std::string::npos) << what << ": " << out;
  }
  fs::remove_all(dir);
}

TEST(Map, NotASweepFolderIsBadInput) {
  int code = 0;
  const std::string out = run_and_capture(std::string(RHEOMAP_BINARY) + " map " + fs::temp_directory_path().string(), code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("sweep.json"), std::string::npos) << out;
}

}  // namespace
