// The phase map and the damping contour drawn from a plane written by hand, looked at: every text
// legible and clear of every other, the phases' colours and human names in the legend, psi on each
// cell with its interval, and the contour's log scale with one band per 1-2-5 step.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "maps/figures/fields_pictures.hpp"
#include "maps/figures/frf_picture.hpp"
#include "maps/figures/plane_labels.hpp"
#include "maps/figures/sweep_pictures.hpp"
#include "maps/sweep/sweep_table.hpp"
#include "render/colour_map.hpp"

namespace fs = std::filesystem;
using rheomap::render::Image;
using rheomap::render::TextBox;

namespace {

// A 5 (A) x 5 (f) plane: solid at the lowest drive, bouncing beds, Leidenfrost, bidirectional
// Leidenfrost at the highest, one undulation point and one failed point; psi from 0.002 to 4 over
// the plane, its interval 2 % of it; the highest drive stopped at its maximum, not converged.
// narrow: every point a bouncing bed with psi 1.5-1.9 (a screening's candidates), none failed.
// interval: psi's 95 % half-width as a fraction of it.
// a, f: other axes; the phases and psi follow from each point's indices as above, the failed and
// the unconverged points only where the plane has a 13th and a 25th point.
fs::path make_plane(bool narrow = false, double interval = 0.02, const std::vector<double>& a = {0.001, 0.002, 0.003, 0.004, 0.005},
                    const std::vector<double>& f = {20, 40, 60, 80, 100}) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_pictures_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int na = static_cast<int>(a.size()), nf = static_cast<int>(f.size());
  nlohmann::json sj;
  sj["axes"] = {{{"key", "drive.amplitude_m"}, {"values", a}}, {{"key", "drive.frequency_hz"}, {"values", f}}};
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nf; ++j) {
      const int n = i * nf + j;
      char folder[8];
      std::snprintf(folder, sizeof folder, "p%03d", n);
      sj["points"].push_back({{"index", n}, {"folder", folder}, {"values", {a[i], f[j]}}});
      fs::create_directories(dir / folder);
      const double w = 2 * M_PI * f[j], gamma = a[i] * w * w / 9.81;
      if (n == 12 && !narrow) {
        std::ofstream(dir / folder / "summary.json") << nlohmann::json{{"status", "failed"}, {"error", "overlap"}}.dump();
        continue;
      }
      const std::string phase = narrow ? "bouncing_bed" : n == 0 ? "solid" : n == 6 ? "undulations" : i + j <= 3 ? "bouncing_bed"
                                                 : i + j <= 6                   ? "leidenfrost"
                                                                                : "bidirectional_leidenfrost";
      const double psi = narrow ? 1.5 + 0.05 * (i + j) : n == 0 ? 0.002 : 8.0 * std::pow(0.5, i + j);
      char reported[32];
      std::snprintf(reported, sizeof reported, "%.3g +- %.2g", psi, interval * psi);
      nlohmann::json psi_j = {{"value", psi}, {"half_width_95", n == 0 && !narrow ? nlohmann::json(nullptr) : nlohmann::json(interval * psi)},
                              {"upper_bound", n == 0 && !narrow ? nlohmann::json(0.005) : nlohmann::json(nullptr)},
                              {"reported", n == 0 && !narrow ? "< 0.005" : reported}};
      const nlohmann::json control = {{"stop_reason", n == 24 ? "maximum" : "converged"}};  // one point not converged
      std::ofstream(dir / folder / "summary.json") << nlohmann::json{{"status", "ok"},
                                                                     {"run_control", control},
                                                                     {"phase", phase},
                                                                     {"specific_damping_capacity", psi},
                                                                     {"psi", psi_j},
                                                                     {"gamma", gamma},
                                                                     {"amplitude_m", a[i]},
                                                                     {"frequency_hz", f[j]}}
                                                          .dump();
    }
  std::ofstream(dir / "sweep.json") << sj.dump();
  return dir;
}

bool intersect(const TextBox& u, const TextBox& v) {
  return u.left < v.right && v.left < u.right && u.bottom < v.top && v.bottom < u.top;
}

// Every text inside the picture, at least 11 px high, and clear of every other.
void expect_legible_text(const Image& img) {
  ASSERT_FALSE(img.texts.empty());
  for (std::size_t k = 0; k < img.texts.size(); ++k) {
    const TextBox& t = img.texts[k];
    EXPECT_GE(t.top - t.bottom, 11) << "\"" << t.text << "\"";
    EXPECT_TRUE(t.left >= 0 && t.bottom >= 0 && t.right <= img.width && t.top <= img.height) << "\"" << t.text << "\" leaves the picture";
    for (std::size_t m = k + 1; m < img.texts.size(); ++m)
      EXPECT_FALSE(intersect(t, img.texts[m])) << "\"" << t.text << "\" [" << t.left << ", " << t.right << "] x [" << t.bottom << ", "
                                               << t.top << "] covers \"" << img.texts[m].text << "\" [" << img.texts[m].left
                                               << ", " << img.texts[m].right << "] x [" << img.texts[m].bottom << ", "
                                               << img.texts[m].top << "]";
  }
}

int pixels_of(const Image& img, rheomap::render::Rgb c) {
  int n = 0;
  for (std::size_t k = 0; k < img.rgb.size(); k += 3)
    n += std::abs(img.rgb[k] - c.r) <= 2 && std::abs(img.rgb[k + 1] - c.g) <= 2 && std::abs(img.rgb[k + 2] - c.b) <= 2;
  return n;
}

bool has_text(const Image& img, const std::string& s) {
  return std::any_of(img.texts.begin(), img.texts.end(), [&](const TextBox& t) { return t.text == s; });
}

}  // namespace

// Packing fraction is coloured on one scale for every bed (0-0.65), so beds compare picture to
// picture; a gas below 0.15 (its 99th percentile) would be one dark shade there and gets the round
// top above its own: a 200-sphere gas of the paper's box (phi up to ~0.08) to 0.1.
TEST(Pictures, ADiluteBedsPackingFractionIsColouredToItsOwnTop) {
  std::vector<double> dense(1000), gas(1000);
  for (int k = 0; k < 1000; ++k) dense[k] = 0.6 * k / 999.0, gas[k] = 0.08 * k / 999.0;
  EXPECT_EQ(rheomap::packing_colour_top(dense), rheomap::kPackingColourTop);
  EXPECT_NEAR(rheomap::packing_colour_top(gas), 0.1, 1e-12);
  gas[999] = 0.5;  // one cell of a landing cluster does not set the scale
  EXPECT_NEAR(rheomap::packing_colour_top(gas), 0.1, 1e-12);
  for (double& v : gas) v *= 0.1;  // 0.008: to 0.01
  EXPECT_NEAR(rheomap::packing_colour_top(gas), 0.01, 1e-12);
  std::vector<double> edge(1000, 0.149);
  EXPECT_NEAR(rheomap::packing_colour_top(edge), 0.2, 1e-12);
  edge.assign(1000, 0.15);
  EXPECT_EQ(rheomap::packing_colour_top(edge), rheomap::kPackingColourTop);
}

// Temperature and speed take a log scale where their cells span more than two decades (a hot floor
// under a cold Leidenfrost cluster: linear, the cluster is one shade) or most of them lie far below
// the top (the median under a tenth of it), from the 1st percentile to
// the 99th but at most four decades down; an even field keeps 0 to its 99th percentile.
TEST(Pictures, AFieldSpanningDecadesIsColouredOnALogScale) {
  std::vector<double> even(1000), cluster(1000);
  for (int k = 0; k < 1000; ++k) even[k] = 0.01 + 0.01 * k / 999.0, cluster[k] = 1e-5 * std::pow(1e4, k / 999.0);
  const rheomap::FieldScale linear = rheomap::field_colour_scale(even);
  EXPECT_FALSE(linear.log);
  EXPECT_EQ(linear.lo, 0.0);
  EXPECT_NEAR(linear.hi, 0.0199, 1e-4);
  const rheomap::FieldScale log = rheomap::field_colour_scale(cluster);
  EXPECT_TRUE(log.log);
  EXPECT_NEAR(std::log10(log.hi), -1.04, 0.01);  // the 99th percentile, 10^(-5 + 4 x 0.99)
  EXPECT_NEAR(std::log10(log.lo), -4.96, 0.01);  // the 1st
  for (int k = 0; k <= 10; ++k) cluster[k] = 1e-12;  // the coldest cells, below its 1st percentile
  EXPECT_NEAR(rheomap::field_colour_scale(cluster).lo, rheomap::field_colour_scale(cluster).hi * 1e-4, 1e-12);  // four decades at most
  // Within two decades, but nine cells in ten within a thirtieth of the top: a cold core under a
  // hot rim, log too (linear, the core would be one shade).
  std::vector<double> core(1000);
  for (int k = 0; k < 1000; ++k) core[k] = k < 900 ? 0.02 + 0.01 * k / 899.0 : 0.3 + 0.7 * (k - 900) / 99.0;
  const rheomap::FieldScale cored = rheomap::field_colour_scale(core);
  EXPECT_TRUE(cored.log);
  EXPECT_LT(cored.hi / cored.lo, rheomap::kLogScaleSpan);
  EXPECT_NEAR(cored.lo, 0.02, 1e-3);
  // The demo bed's temperature: its median a seventh of the top, nine cells in ten in the bottom
  // fifth of a linear scale.
  for (int k = 0; k < 1000; ++k) core[k] = k < 900 ? 0.001 + 0.0015 * k / 899.0 : 0.003 + 0.0106 * (k - 900) / 99.0;
  EXPECT_TRUE(rheomap::field_colour_scale(core).log);
  std::vector<double> resting(1000, 0.0);
  resting[999] = 1;  // a resting bed's zeros: no log scale without a positive 1st percentile
  EXPECT_FALSE(rheomap::field_colour_scale(resting).log);
}

TEST(Pictures, ThePhaseMapNamesEveryPhaseInItsColourAndItsTextsAreLegibleAndApart) {
  const fs::path dir = make_plane();
  const rheomap::SweepTable t = rheomap::read_sweep_table(dir);
  const Image img = rheomap::phase_map_picture(t, rheomap::sweep_plane(t), "Phase map");
  expect_legible_text(img);
  for (const auto& [name, colour] : rheomap::category_colours()) {
    if (name.starts_with("buoyancy") || name == "gas") continue;  // not on this plane
    EXPECT_TRUE(has_text(img, name)) << name;
    EXPECT_GT(pixels_of(img, colour), 200) << name << ": its colour is not drawn";
  }
  for (const TextBox& b : img.texts) EXPECT_EQ(b.text.find('_'), std::string::npos) << "a code name: " << b.text;
  EXPECT_TRUE(has_text(img, "< 0.005"));  // the resting bed's bound, not a value
  EXPECT_TRUE(has_text(img, "4.00") && has_text(img, "±0.08"));  // psi and its 95 % half-width
  EXPECT_TRUE(has_text(img, "Γ = 10") || has_text(img, "Γ = 30") || has_text(img, "Γ = 100"));
  fs::remove_all(dir);
}

// A refined map's inferred cell is its phase's colour paled, so the key says what pale means in
// words (a grey swatch "pale: inferred" matched no cell: they are pale blue, pale red, ...).
TEST(Pictures, ARefinedPhaseMapSaysWhatAPaleCellIs) {
  const fs::path dir = make_plane();
  rheomap::SweepTable t = rheomap::read_sweep_table(dir);
  t.refined = true;
  for (int q : {7, 17}) t.points[q].inferred = true, t.points[q].summary.reset();
  const Image img = rheomap::phase_map_picture(t, rheomap::sweep_plane(t), "Phase map");
  expect_legible_text(img);
  EXPECT_TRUE(has_text(img, "pale cell, ~ψ: inferred from the"));
  EXPECT_FALSE(has_text(img, "pale: inferred, not run")) << "a swatch of no cell's colour";
  EXPECT_GT(pixels_of(img, rheomap::pale(rheomap::category_colours()[1].second)), 2000) << "the inferred bouncing bed's pale blue";
  fs::remove_all(dir);
}

// A slab thrown against the lid is a bouncing bed by its phase, and a different damper: a run's
// pictures say so in their titles (the a4f60 gallery run's read "bouncing bed" alone).
TEST(Pictures, ARunsTitleSaysWhereItsBedStrikesTheLid) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_phase_words_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const bool lid : {false, true}) {
    std::ofstream(dir / "summary.json") << nlohmann::json{{"status", "ok"}, {"phase", "bouncing_bed"}, {"lid_contact", lid}}.dump();
    const auto s = rheomap::RunSummary::read((dir / "summary.json").string());
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(rheomap::phase_words(*s), lid ? "bouncing bed, striking the lid" : "bouncing bed");
  }
  fs::remove_all(dir);
}

TEST(Pictures, TheDampingContourIsOnALogScaleWithABandPerStepAndNamesItsRegions) {
  const fs::path dir = make_plane();
  const rheomap::SweepTable t = rheomap::read_sweep_table(dir);
  const Image img = rheomap::damping_contour_picture(t, rheomap::sweep_plane(t), "Damping contour");
  expect_legible_text(img);
  // The moving beds' psi from 0.031 to 4: the 1-2-5 edges 0.02 ... 5, seven bands; the resting
  // bed's bound (< 0.005) is no band but its own grey, keyed as what it is.
  for (const char* edge : {"0.02", "0.05", "0.1", "0.2", "0.5", "1", "2", "5"}) EXPECT_TRUE(has_text(img, edge)) << "no band edge " << edge;
  EXPECT_FALSE(has_text(img, "10") || has_text(img, "0.01") || has_text(img, "≤ 0.005") || has_text(img, "≤ 0.02"));
  for (int b = 0; b < 7; ++b)
    EXPECT_GT(pixels_of(img, rheomap::render::map_colour(rheomap::render::ColourMap::Sequential, (b + 0.5) / 7)), 300)
        << "band " << b << " of 7 is not drawn";
  EXPECT_TRUE(has_text(img, "solid (resting): ψ < 0.005"));
  EXPECT_TRUE(has_text(img, "Leidenfrost"));  // a region named where it is
  EXPECT_TRUE(has_text(img, "solid"));        // short enough for its corner cell
  // The failed point's cell blanked (a whole cell of the 5 x 5 frame: ~ (520 / 4)^2 / 2 px), not interpolated.
  EXPECT_TRUE(has_text(img, "failed"));
  EXPECT_GT(pixels_of(img, {0, 0, 0}), 5000);  // black, as the phase map draws a failed point
  EXPECT_TRUE(has_text(img, "95 % intervals: ±2 % of ψ (median)"));
  fs::remove_all(dir);
}

// A resting bed's psi is a bound and its edge a phase transition: its cell is the phase map's
// grey up to the boundary (bilinear bands from 0.002 to the neighbours' 4 crossed it with most of
// the scale; a band of its own would look like the lowest moving bed's) and no iso-line or its
// label lies inside it.
TEST(Pictures, TheDampingContourDrawsARestingBedInThePhaseMapsGreyUpToItsBoundary) {
  const fs::path dir = make_plane();
  const rheomap::SweepTable t = rheomap::read_sweep_table(dir);
  const Image img = rheomap::damping_contour_picture(t, rheomap::sweep_plane(t), "Damping contour");
  const auto solid = std::find_if(img.texts.begin(), img.texts.end(), [](const TextBox& b) { return b.text == "solid"; });
  ASSERT_NE(solid, img.texts.end());
  // Around the name, inside the corner's quarter cell (120 px a cell here): the resting grey.
  const rheomap::render::Rgb grey = rheomap::category_colours()[0].second;
  ASSERT_EQ(rheomap::category_colours()[0].first.substr(0, 5), "solid");
  const int cx = (solid->left + solid->right) / 2, cy = (solid->bottom + solid->top) / 2;
  int same = 0, all = 0;
  for (int y = cy - 22; y <= cy + 22; ++y)
    for (int x = cx - 22; x <= cx + 22; ++x) {
      if (x >= solid->left - 3 && x <= solid->right + 3 && y >= solid->bottom - 3 && y <= solid->top + 3) continue;  // the name
      const unsigned char* p = img.at(x, y);
      ++all;
      same += std::abs(p[0] - grey.r) <= 2 && std::abs(p[1] - grey.g) <= 2 && std::abs(p[2] - grey.b) <= 2;
    }
  ASSERT_GT(all, 200);
  EXPECT_GT(same, 0.95 * all) << same << " of " << all << " pixels in the resting bed's grey";
  // Right of the grey, past the white boundary, the neighbour's band at once: no fringe of the
  // bands between its value and the resting bed's squeezed into the node spacing astride the edge.
  auto is = [&](int x, rheomap::render::Rgb c, int tol) {
    const unsigned char* p = img.at(x, cy);
    return std::abs(p[0] - c.r) <= tol && std::abs(p[1] - c.g) <= tol && std::abs(p[2] - c.b) <= tol;
  };
  int x = solid->right + 4;
  while (x < img.width && is(x, grey, 2)) ++x;
  while (x < img.width && !is(x, grey, 2) && std::min({img.at(x, cy)[0], img.at(x, cy)[1], img.at(x, cy)[2]}) > 200) ++x;  // the white line
  ASSERT_LT(x + 12, img.width);
  const unsigned char* band = img.at(x, cy);
  for (int k = 1; k <= 12; ++k)
    EXPECT_TRUE(is(x + k, {band[0], band[1], band[2]}, 6)) << "a fringe " << k << " px right of the boundary (x = " << x << ")";
  fs::remove_all(dir);
}

// A region whose only cell is a corner (a quarter cell inside the frame, too small for its name)
// is named right of the frame, at its height, with a leader to it.
TEST(Pictures, TheDampingContourNamesACornerRegionBesideTheFrame) {
  const fs::path dir = make_plane();
  nlohmann::json corner = nlohmann::json::parse(std::ifstream(dir / "p024" / "summary.json"));
  corner["phase"] = "undulations";  // the highest drive's cell alone in its phase
  std::ofstream(dir / "p024" / "summary.json") << corner.dump();
  const rheomap::SweepTable t = rheomap::read_sweep_table(dir);
  const Image img = rheomap::damping_contour_picture(t, rheomap::sweep_plane(t), "Damping contour");
  expect_legible_text(img);
  // The frame ends at the last column's middle (under the label "5"), the band bar's title beyond.
  auto text = [&](const std::string& s) {
    const auto at = std::find_if(img.texts.begin(), img.texts.end(), [&](const TextBox& b) { return b.text == s; });
    EXPECT_NE(at, img.texts.end()) << "no text \"" << s << "\"";
    return at == img.texts.end() ? TextBox{} : *at;
  };
  const int frame_right = (text("5").left + text("5").right) / 2, bar_left = text("ψ (log scale)").left;
  const auto beside = std::find_if(img.texts.begin(), img.texts.end(), [&](const TextBox& b) {
    return b.text == "undulations" && b.left > frame_right && b.right < bar_left;
  });
  ASSERT_NE(beside, img.texts.end()) << "the corner's region is not named beside the frame";
  // The longest name too, where it fits before the key (bidirectional Leidenfrost at the top right).
  EXPECT_TRUE(std::any_of(img.texts.begin(), img.texts.end(), [&](const TextBox& b) {
    return b.text == "bidirectional Leidenfrost" && b.left > frame_right && b.right < bar_left;
  }));
  // At the top row's height: between the rows f = 80 Hz and f = 100 Hz (its label the frame's top).
  const int middle = (beside->bottom + beside->top) / 2;
  EXPECT_GT(middle, (text("80").bottom + text("80").top) / 2);
  EXPECT_LT(middle, (text("100").bottom + text("100").top) / 2);
  fs::remove_all(dir);
}

TEST(Pictures, TheDampingContourOfANarrowRangeStepsEvenlyOnALinearScale) {
  const fs::path dir = make_plane(true);
  const rheomap::SweepTable t = rheomap::read_sweep_table(dir);
  const Image img = rheomap::damping_contour_picture(t, rheomap::sweep_plane(t), "Damping contour");
  expect_legible_text(img);
  EXPECT_TRUE(has_text(img, "ψ (linear scale)"));
  // psi 1.5-1.9: the log scale's 1-2 would be one band; steps of 0.1 give four.
  for (const char* edge : {"1.5", "1.6", "1.7", "1.8", "1.9"}) EXPECT_TRUE(has_text(img, edge)) << "no band edge " << edge;
  for (int b = 0; b < 4; ++b)
    EXPECT_GT(pixels_of(img, rheomap::render::map_colour(rheomap::render::ColourMap::Sequential, (b + 0.5) / 4)), 300)
        << "band " << b << " of 4 is not drawn";
  EXPECT_FALSE(rheomap::damping_vs_gamma_picture(t).rgb.empty());  // Gamma varies over this plane
  const std::string finer = "wider than a band: the bands\ndo not tell the points apart";
  EXPECT_FALSE(has_text(img, finer));  // intervals of +- 0.03-0.04 against steps of 0.1
  fs::remove_all(dir);
  const fs::path wide = make_plane(true, 0.1);  // +- 0.15-0.19: the bands are finer than what is known
  const rheomap::SweepTable w = rheomap::read_sweep_table(wide);
  EXPECT_TRUE(has_text(rheomap::damping_contour_picture(w, rheomap::sweep_plane(w), "Damping contour"), finer));
  fs::remove_all(wide);
}

// White pixels ringed by `colour` on all four sides within r px: an open square's hole.
int holes_ringed_by(const Image& img, rheomap::render::Rgb colour, int r) {
  auto is = [&](int x, int y, rheomap::render::Rgb c) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return false;
    const std::size_t k = 3 * (static_cast<std::size_t>(y) * img.width + x);
    return std::abs(img.rgb[k] - c.r) <= 2 && std::abs(img.rgb[k + 1] - c.g) <= 2 && std::abs(img.rgb[k + 2] - c.b) <= 2;
  };
  auto ringed = [&](int x, int y, int dx, int dy) {
    for (int s = 1; s <= r; ++s)
      if (is(x + s * dx, y + s * dy, colour)) return true;
    return false;
  };
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      n += is(x, y, {255, 255, 255}) && ringed(x, y, 1, 0) && ringed(x, y, -1, 0) && ringed(x, y, 0, 1) && ringed(x, y, 0, -1);
  return n;
}

TEST(Pictures, TheDampingChartsMarkThePointNotConvergedOpenAndColourAmplitudesApartFromPhases) {
  const fs::path dir = make_plane();
  const rheomap::SweepTable t = rheomap::read_sweep_table(dir);
  const Image gamma = rheomap::damping_vs_gamma_picture(t);
  expect_legible_text(gamma);
  EXPECT_TRUE(has_text(gamma, "not converged") && has_text(gamma, "□"));
  EXPECT_TRUE(has_text(gamma, "▼") && has_text(gamma, "a bound: ψ lies below it")) << "the resting bed's bound keyed";
  EXPECT_TRUE(has_text(gamma, "bidirectional Leidenfrost"));
  const auto purple = rheomap::category_colours()[5].second;  // bidirectional Leidenfrost, where the open point is
  ASSERT_EQ(rheomap::category_colours()[5].first, "bidirectional Leidenfrost");
  EXPECT_GT(holes_ringed_by(gamma, purple, 6), 4) << "the point not converged is not drawn open";

  const Image curves = rheomap::damping_curves_picture(t, rheomap::sweep_plane(t));
  expect_legible_text(curves);
  for (const char* a : {"A = 1 mm", "A = 3 mm", "A = 5 mm", "not converged", "▼"}) EXPECT_TRUE(has_text(curves, a)) << a;
  EXPECT_FALSE(has_text(curves, "↓")) << "the key's glyphs are the marks drawn";
  // The f axis ticked at the frequencies swept (a 1-2-5 axis would say 50 and none of 40-80).
  for (const char* f : {"20", "40", "60", "80", "100"}) EXPECT_TRUE(has_text(curves, f)) << "no tick at f = " << f;
  EXPECT_FALSE(has_text(curves, "50"));
  EXPECT_GT(holes_ringed_by(curves, rheomap::render::map_colour(rheomap::render::ColourMap::Sequential, 0.9), 6), 4);
  for (const auto& [name, colour] : rheomap::category_colours()) {  // no amplitude in a phase's hue (greys are ink)
    if (colour.r != colour.g || colour.g != colour.b) {
      EXPECT_LT(pixels_of(curves, colour), 20) << name;
    }
  }
  fs::remove_all(dir);
}

// A design axis (wall friction) is not on the psi-Gamma chart: each point carries its value there,
// the title says which axis the labels are, and the drive no axis varies.
TEST(Pictures, PsiAgainstGammaNamesEachPointsDesignValue) {
  const fs::path dir = fs::temp_directory_path() / ("rheomap_pictures_design_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  nlohmann::json sj;
  sj["axes"] = {{{"key", "contact.wall.friction"}, {"values", {0.0, 0.6}}}, {{"key", "drive.frequency_hz"}, {"values", {60.0, 90.0}}}};
  for (int n = 0; n < 4; ++n) {
    const double mu = n / 2 ? 0.6 : 0.0, f = n % 2 ? 90.0 : 60.0, w = 2 * M_PI * f, psi = (n / 2 ? 0.4 : 0.15) * (n % 2 ? 0.7 : 1.0);
    const std::string folder = "p00" + std::to_string(n);
    sj["points"].push_back({{"index", n}, {"folder", folder}, {"values", {mu, f}}});
    fs::create_directories(dir / folder);
    std::ofstream(dir / folder / "summary.json") << nlohmann::json{{"status", "ok"},
                                                                   {"phase", "leidenfrost"},
                                                                   {"specific_damping_capacity", psi},
                                                                   {"psi", {{"value", psi}, {"half_width_95", 0.01 * psi}}},
                                                                   {"gamma", 0.004 * w * w / 9.81},
                                                                   {"amplitude_m", 0.004},
                                                                   {"frequency_hz", f}}
                                                        .dump();
  }
  std::ofstream(dir / "sweep.json") << sj.dump();
  const rheomap::SweepTable t = rheomap::read_sweep_table(dir);
  // The title as `rheomap map` writes it: long enough to need its second line.
  const Image img = rheomap::damping_vs_gamma_picture(t, " at A = 4 mm (sweep convection_search_friction)");
  expect_legible_text(img);
  int zeros = 0, sixes = 0;
  for (const auto& tb : img.texts) zeros += tb.text == "0", sixes += tb.text == "0.6";
  EXPECT_GE(zeros, 2) << "the two frictionless points named (beside any tick labelled 0)";
  EXPECT_EQ(sixes, 2);
  EXPECT_TRUE(std::any_of(img.texts.begin(), img.texts.end(), [](const TextBox& tb) {
    return tb.text.find("at A = 4 mm") != std::string::npos && tb.text.find("labelled by wall friction μ_w") != std::string::npos;
  }));
  fs::remove_all(dir);
}

// A line of constant Gamma through a plane of uneven steps (f = 20, 30, 60 Hz) crosses the row
// centres without a kink: the axis's mapping from cell coordinate to value is smooth and monotone
// through the centres; on even steps it stays straight (the paper's map drawn as before).
// A plane draws its points a cell apart: an axis whose values are not in even steps says so.
TEST(Pictures, AnAxisNotToScaleSaysSo) {
  EXPECT_EQ(rheomap::axis_spacing_note({15, 30, 45, 60}), "");
  EXPECT_EQ(rheomap::axis_spacing_note({0.001, 0.01, 0.1}), " (log scale)");
  EXPECT_EQ(rheomap::axis_spacing_note({20, 30, 60}), " (points evenly spaced, not to scale)");  // the gap study's f
  EXPECT_EQ(rheomap::axis_spacing_note({0.5, 2, 5}), " (points evenly spaced, not to scale)");   // the quick map's A
  EXPECT_EQ(rheomap::axis_spacing_note({20, 30}), "");  // two points: one step, nothing between to misread
}

// The damping contour's bands run between the points, so it places them by value: even steps a
// cell apart as before, uneven ones to scale (by their logarithm where they span a factor of 4 or
// more: the quick map's A = 0.5, 2, 5 mm and f = 15, 45, 120 Hz were drawn evenly spaced).
TEST(Pictures, TheDampingContourPlacesUnevenPointsByValue) {
  using rheomap::place_by_value;
  EXPECT_EQ(place_by_value({15, 30, 45, 60}).at, (std::vector<double>{0.5, 1.5, 2.5, 3.5}));
  EXPECT_EQ(place_by_value({15, 30, 45, 60}).note, "");
  const auto log = place_by_value({0.0005, 0.002, 0.005});
  EXPECT_NEAR(log.at[1], 0.5 + 2 * std::log10(4.0), 1e-12);
  EXPECT_EQ(log.note, " (log scale)");
  EXPECT_NEAR(place_by_value({20, 30, 60}).at[1], 1.0, 1e-12);  // a factor of 3: linear, 30 Hz a quarter of the way
  EXPECT_EQ(place_by_value({20, 30, 60}).note, "");
  EXPECT_EQ(place_by_value({60, 30, 20}).at, (std::vector<double>{0.5, 1.5, 2.5}));  // not increasing: a cell apart, and said
  EXPECT_EQ(place_by_value({60, 30, 20}).note, " (points evenly spaced, not to scale)");

  const fs::path dir = make_plane(false, 0.02, {0.0005, 0.002, 0.005}, {15, 45, 120});
  const rheomap::SweepTable t = rheomap::read_sweep_table(dir);
  const Image img = rheomap::damping_contour_picture(t, rheomap::sweep_plane(t), "Damping contour");
  expect_legible_text(img);
  auto centre_of = [&](const std::string& s) {
    const auto b = std::find_if(img.texts.begin(), img.texts.end(), [&](const TextBox& b) { return b.text == s; });
    EXPECT_NE(b, img.texts.end()) << s;
    return b == img.texts.end() ? 0.0 : (b->left + b->right) / 2.0;
  };
  const double x05 = centre_of("0.5"), x2 = centre_of("2"), x5 = centre_of("5");
  EXPECT_NEAR((x2 - x05) / (x5 - x05), std::log10(4.0), 0.02) << "A = 2 mm where log A puts it";
  EXPECT_TRUE(has_text(img, "A [mm] (log scale)") && has_text(img, "f [Hz] (log scale)"));
  for (const char* f : {"15", "45", "120"}) EXPECT_TRUE(has_text(img, f)) << "f = " << f << " unlabelled";  // the lowest beside A's first
  fs::remove_all(dir);
}

TEST(Pictures, AnUnevenAxisMapsCellsToValuesSmoothlyThroughTheCentres) {
  const std::vector<double> f{20, 30, 60}, even{15, 30, 45, 60};
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(rheomap::axis_value_at(f, k + 0.5), f[k]);
  const double h = 1e-6;
  auto slope = [&](double c) { return (rheomap::axis_value_at(f, c + h) - rheomap::axis_value_at(f, c - h)) / (2 * h); };
  // At the middle centre the slope is the same from both sides (straight pieces: 10 below, 30 above).
  EXPECT_NEAR(slope(1.5 - 1e-3), slope(1.5 + 1e-3), 0.2);
  EXPECT_NEAR(slope(1.5), 15.0, 1e-3);  // the harmonic mean of 10 and 30
  double last = -1e300;
  for (double c = 0; c <= 3; c += 0.01) {
    const double v = rheomap::axis_value_at(f, c);
    EXPECT_GT(v, last) << "not increasing at " << c;
    last = v;
    EXPECT_NEAR(rheomap::axis_cell_coordinate(f, v), c, 1e-9);
  }
  for (double c = 0; c <= 4; c += 0.125) EXPECT_NEAR(rheomap::axis_value_at(even, c), 15 * (c + 0.5), 1e-9);
}

// Designs on one host: each design's runs over its own mass held rigid (what its reduction is read
// against: a paler curve of its colour), the empty host's curve, and a key to the marks, the open
// one only where a run still drifts.
TEST(Pictures, TheDesignsResponseDrawsEachDesignOverItsMassHeldRigid) {
  rheomap::HostSpec h;
  h.mass_kg = 0.5, h.natural_frequency_hz = 30, h.damping_ratio = 0.02, h.force_amplitude_N = 1;
  std::vector<rheomap::DesignResponse> designs;
  for (const double m : {0.03, 0.13}) {
    std::vector<rheomap::MeasuredResponse> runs;
    for (int k = 0; k < 9; ++k) {
      rheomap::MeasuredResponse q;
      q.frequency_hz = 24 + k;
      q.amplitude_m = 0.6 * rheomap::steady_response(h, h.mass_kg + m, q.frequency_hz).amplitude_m;
      q.amplitude_half_width_m = 0.01 * q.amplitude_m, q.stationary = !(m > 0.1 && k == 4);
      runs.push_back(q);
    }
    designs.push_back({"particles.count = " + std::to_string(m > 0.1 ? 2000 : 500), rheomap::frequency_response(h, m, runs)});
  }
  const Image img = rheomap::frf_designs_picture(designs);
  expect_legible_text(img);
  for (const char* t : {"particles.count = 500: 40.0 %", "particles.count = 2000: 40.0 %", "particles.count = 500, held rigid (exact)",
                        "particles.count = 2000, held rigid (exact)", "empty host (exact)", "bar: 95 % interval of X (inside the mark where unseen)",
                        "amplitude still drifting"})
    EXPECT_TRUE(has_text(img, t)) << "no \"" << t << "\"";
  const int n = 2;
  for (int d = 0; d < n; ++d) {  // the runs' colour and the paler rigid curve's, as frf_picture.cpp draws them
    const auto c = rheomap::render::map_colour(rheomap::render::ColourMap::Sequential, 0.85 * d / (n - 1));
    EXPECT_GT(pixels_of(img, c), 200) << "design " << d;
    EXPECT_GT(pixels_of(img, rheomap::pale(c)), 200) << "design " << d << ": no rigid-mass curve";
  }
}
