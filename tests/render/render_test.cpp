// Rendering looks at its pixels: known spheres at known places in known colours, background
// elsewhere; fields give their colours; EGL and OSMesa agree; nothing is blank.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "render/chart.hpp"
#include "render/colour_map.hpp"
#include "render/plane_view.hpp"
#include "render/snapshot.hpp"

namespace rheomap::render {
namespace {

int channel_distance(const unsigned char* p, Rgb c) {
  return std::max({std::abs(p[0] - c.r), std::abs(p[1] - c.g), std::abs(p[2] - c.b)});
}

struct Sphere {
  float x, z, r;
  Rgb c;
};
const Sphere kSpheres[] = {
    {0.02f, 0.015f, 0.004f, {220, 30, 30}}, {0.05f, 0.030f, 0.005f, {30, 200, 40}}, {0.08f, 0.020f, 0.003f, {40, 60, 230}}};

// The context outlives the view that draws into it (members are destroyed in reverse order).
struct Drawn {
  std::unique_ptr<HeadlessContext> ctx;
  std::unique_ptr<PlaneView> view;
  Image img;
};

Drawn draw_spheres(GlBackend gl) {
  Drawn d;
  d.ctx = std::make_unique<HeadlessContext>(gl, 400, 240);
  d.view = std::make_unique<PlaneView>(*d.ctx, WorldRect{0, 0, 0.1, 0.05}, PixelRect{20, 20, 380, 220});
  std::vector<float> x, z, r;
  std::vector<Rgb> c;
  for (const auto& s : kSpheres) x.push_back(s.x), z.push_back(s.z), r.push_back(s.r), c.push_back(s.c);
  d.view->set_spheres(x, z, r, c);
  d.img = d.view->render();
  return d;
}

TEST(Render, SpheresAppearInTheirColoursAtTheirPlaces) {
  for (GlBackend gl : {GlBackend::Egl, GlBackend::OsMesa}) {
    const Drawn d = draw_spheres(gl);
    const Image& img = d.img;
    const PlaneView* v = d.view.get();
    ASSERT_EQ(img.width, 400);
    ASSERT_EQ(img.height, 240);
    EXPECT_NEAR(v->px_per_m(), 3600.0, 1e-9);  // 360 px for 0.1 m (width-limited)
    for (const auto& s : kSpheres) {
      const int cx = static_cast<int>(std::lround(v->px_x(s.x))), cy = static_cast<int>(std::lround(v->px_y(s.z)));
      const double r_px = s.r * v->px_per_m();
      EXPECT_LE(channel_distance(img.at(cx, cy), s.c), 12) << "centre of a sphere";
      // Inside the rim: the sphere's hue, darker by the shading; outside: background.
      const unsigned char* in = img.at(cx + static_cast<int>(0.7 * r_px), cy);
      EXPECT_GT(channel_distance(in, {255, 255, 255}), 60) << "inside the disc";
      EXPECT_EQ(channel_distance(img.at(cx + static_cast<int>(1.25 * r_px) + 1, cy), {255, 255, 255}), 0) << "outside";
    }
    EXPECT_EQ(channel_distance(img.at(5, 5), {255, 255, 255}), 0);
    EXPECT_EQ(channel_distance(img.at(200, 60), {255, 255, 255}), 0);  // below the middle sphere
  }
}

TEST(Render, EglAndOsMesaGiveTheSamePicture) {
  const Image a = draw_spheres(GlBackend::Egl).img;
  const Image b = draw_spheres(GlBackend::OsMesa).img;
  ASSERT_EQ(a.rgb.size(), b.rgb.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.rgb.size(); ++k) differ += std::abs(a.rgb[k] - b.rgb[k]) > 8;
  EXPECT_LT(static_cast<double>(differ) / a.rgb.size(), 0.001);
}

TEST(Render, ScalarFieldAndArrowsShowTheirValues) {
  HeadlessContext ctx(GlBackend::Egl, 400, 240);
  PlaneView v(ctx, WorldRect{0, 0, 0.1, 0.05}, PixelRect{20, 20, 380, 220});
  const PlaneGrid g{10, 5, 0, 0, 0.01, 0.01};
  std::vector<double> f(50), vx(50, 0), vz(50, 0);
  for (int k = 0; k < 5; ++k)
    for (int i = 0; i < 10; ++i) f[k * 10 + i] = i < 5 ? 0.0 : 2.0;  // left low, right high
  vz[2 * 10 + 2] = 1.0;                                              // one arrow, up, in cell (2, 2)
  v.add_scalar_field(g, f, ColourMap::Sequential, 0.0, 2.0);
  v.add_arrows(g, vx, vz, 0.02, {0, 0, 0});
  const Image img = v.render();
  const int left = static_cast<int>(v.px_x(0.015)), right = static_cast<int>(v.px_x(0.085));
  const int mid = static_cast<int>(v.px_y(0.045));
  EXPECT_LE(channel_distance(img.at(left, mid), map_colour(ColourMap::Sequential, 0.0)), 3);
  EXPECT_LE(channel_distance(img.at(right, mid), map_colour(ColourMap::Sequential, 1.0)), 3);
  // The arrow: black along its shaft above the centre of cell (2, 2).
  const int ax = static_cast<int>(std::lround(v.px_x(0.025))), ay = static_cast<int>(std::lround(v.px_y(0.025 + 0.008)));
  EXPECT_LE(channel_distance(img.at(ax, ay), {0, 0, 0}), 40);
  EXPECT_LE(channel_distance(img.at(5, 5), {255, 255, 255}), 0);  // outside the field
}

TEST(Render, SnapshotIsNotBlankAndHasItsColourBar) {
  HeadlessContext ctx(GlBackend::Egl, 640, 360);
  SnapshotStyle st;
  st.box_width_m = 0.1;
  st.box_height_m = 0.05;
  st.travel_m = 0.002;
  st.quantity = "speed [m/s]";
  st.lo = 0;
  st.hi = 1;
  SnapshotRenderer r(ctx, st);
  std::vector<float> x, z, rad, val;
  for (int i = 0; i < 40; ++i)
    for (int k = 0; k < 10; ++k)
      x.push_back(0.002f + 0.0025f * i), z.push_back(0.001f + 0.002f * k), rad.push_back(0.001f), val.push_back(k / 9.0f);
  const Image img = r.draw(x, z, rad, val, 0.0, "test");
  EXPECT_GT(img.non_background_fraction(), 0.05);
  // The colour bar's top and bottom carry the map's ends (its swatches sample just inside them); it
  // stands right of the plot, in the picture's last quarter.
  bool low = false, high = false;
  for (int y = 0; y < img.height; ++y)
    for (int xx = img.width * 3 / 4; xx < img.width; ++xx) {
      low |= channel_distance(img.at(xx, y), map_colour(ColourMap::Sequential, 0.0)) <= 10;
      high |= channel_distance(img.at(xx, y), map_colour(ColourMap::Sequential, 1.0)) <= 10;
    }
  EXPECT_TRUE(low && high);
}

}  // namespace
}  // namespace rheomap::render

#include "render/field_picture.hpp"

namespace rheomap::render {
namespace {

// A synthetic bed: packing fraction falling linearly with height, and a single convection roll.
TEST(Render, FieldPictureShowsTheFieldItsBarAndArrows) {
  HeadlessContext ctx(GlBackend::Egl, 800, 450);
  const PlaneGrid g{20, 10, 0, 0, 0.005, 0.005};
  std::vector<double> phi(200), vx(200), vz(200);
  for (int k = 0; k < 10; ++k)
    for (int i = 0; i < 20; ++i) {
      const double x = (i + 0.5) * 0.005 - 0.05, z = (k + 0.5) * 0.005 - 0.025;
      phi[k * 20 + i] = 0.6 * (1.0 - (k + 0.5) / 10.0);
      vx[k * 20 + i] = -z;
      vz[k * 20 + i] = x;
    }
  FieldStyle st;
  st.quantity = "packing fraction [-]";
  st.lo = 0;
  st.hi = 0.6;
  st.title = "synthetic";
  const Image with = draw_field(ctx, g, phi, vx, vz, st);
  const Image without = draw_field(ctx, g, phi, {}, {}, st);
  EXPECT_GT(with.non_background_fraction(), 0.3);
  // Same placement as draw_field's plot: find the heat map's bottom-left and top-left cells by colour.
  const Rgb dense = map_colour(ColourMap::Sequential, 0.95), dilute = map_colour(ColourMap::Sequential, 0.05);
  bool found_dense = false, found_dilute = false;
  for (int y = 0; y < without.height; ++y)
    for (int x = 0; x < without.width * 3 / 4; ++x) {
      found_dense |= channel_distance(without.at(x, y), dense) <= 3;
      found_dilute |= channel_distance(without.at(x, y), dilute) <= 3;
    }
  EXPECT_TRUE(found_dense && found_dilute);
  // The arrows darken pixels that the plain field leaves coloured.
  std::size_t darker = 0;
  for (std::size_t p = 0; p < with.rgb.size(); p += 3)
    darker += with.rgb[p] + with.rgb[p + 1] + with.rgb[p + 2] + 150 < without.rgb[p] + without.rgb[p + 1] + without.rgb[p + 2];
  EXPECT_GT(darker, 500u);
  write_png(with, (std::filesystem::temp_directory_path() / "rheomap_field_test.png").string());
  // Every value within the range: no note; one cell above it: the bar says its top colour means ≥.
  auto noted = [](const Image& img) {
    return std::any_of(img.texts.begin(), img.texts.end(), [](const TextBox& t) { return t.text == "top colour:\n≥ 0.5"; });
  };
  EXPECT_FALSE(noted(without));
  st.hi = 0.5;  // phi reaches 0.57
  EXPECT_TRUE(noted(draw_field(ctx, g, phi, {}, {}, st)));
}

// On a log scale a field of four decades, one per band of columns (1e-4, 1e-3, 1e-2, 1e-1), shows
// each decade in the colour a quarter further along the map; linearly the first three are one shade.
TEST(Render, ALogScaleFieldGivesEachDecadeItsOwnColour) {
  HeadlessContext ctx(GlBackend::Egl, 800, 450);
  const PlaneGrid g{20, 10, 0, 0, 0.005, 0.005};
  std::vector<double> v(200);
  for (int k = 0; k < 10; ++k)
    for (int i = 0; i < 20; ++i) v[k * 20 + i] = std::pow(10.0, -4 + i / 5);
  FieldStyle st;
  st.quantity = "T [m²/s²]";
  st.lo = 1e-4, st.hi = 1, st.log_scale = true;
  st.title = "synthetic, log scale";
  auto seen = [](const Image& img, double t) {
    const Rgb c = map_colour(ColourMap::Sequential, t);
    std::size_t n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width * 3 / 4; ++x) n += channel_distance(img.at(x, y), c) <= 3;
    return n;
  };
  const Image log = draw_field(ctx, g, v, {}, {}, st);
  write_png(log, (std::filesystem::temp_directory_path() / "rheomap_log_field_test.png").string());
  for (double t : {0.0, 0.25, 0.5, 0.75}) EXPECT_GT(seen(log, t), 2000u) << "the decade at " << t << " of the map";
  st.lo = 0, st.log_scale = false;
  const Image linear = draw_field(ctx, g, v, {}, {}, st);
  EXPECT_LT(seen(linear, 0.25) + seen(linear, 0.5), 100u);  // linearly 1e-3 and 1e-2 are both near the bottom
  // The bar says where both ends clip, on the log scale only.
  auto ends_noted = [](const Image& img) {
    return std::any_of(img.texts.begin(), img.texts.end(), [](const TextBox& t) { return t.text.rfind("end colours:", 0) == 0; });
  };
  st.lo = 1e-3, st.log_scale = true;
  EXPECT_TRUE(ends_noted(draw_field(ctx, g, v, {}, {}, st)));
  EXPECT_FALSE(ends_noted(log));
}

}  // namespace
}  // namespace rheomap::render

namespace rheomap::render {
namespace {

// Filled contours at unevenly spaced levels (log10 of 1, 2, 5, 10, 20: the damping contour's):
// every band in the colour of its own middle, where the field lies within it.
// A field below the first level too (the filter then counts one band more): it is left bare.
TEST(Render, FilledContoursColourEachBandAsItsOwnLevelsSay) {
  const std::vector<double> levels = {0, std::log10(2.0), std::log10(5.0), 1, std::log10(20.0)};
  for (const double from : {0.0, std::log10(0.5)}) {  // log10(psi) rising along x from log10(1 or 0.5) to log10(20)
    HeadlessContext ctx(GlBackend::Egl, 600, 300);
    PlaneView v(ctx, WorldRect{0, 0, 1.0, 0.2}, PixelRect{20, 20, 580, 132});
    const PlaneGrid g{101, 3, 0, 0, 0.01, 0.1};
    const double to = std::log10(20.0);
    std::vector<double> f;
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 101; ++i) f.push_back(from + (to - from) * i / 100.0);
    v.add_filled_contours(g, f, levels, ColourMap::Sequential);
    const Image img = v.render();
    auto at_value = [&](double value) { return img.at(static_cast<int>(v.px_x((value - from) / (to - from))), static_cast<int>(v.px_y(0.1))); };
    for (std::size_t b = 0; b + 1 < levels.size(); ++b)  // mid-band
      EXPECT_LE(channel_distance(at_value(0.5 * (levels[b] + levels[b + 1])), map_colour(ColourMap::Sequential, (b + 0.5) / 4)), 3)
          << "band " << b << ", field from " << from;
    if (from < 0) {
      EXPECT_LE(channel_distance(at_value(0.5 * from), {255, 255, 255}), 3) << "below the first level";
    }
  }
}

TEST(Render, CategoricalCellsAndLegendUseTheirExactColours) {
  HeadlessContext ctx(GlBackend::Egl, 400, 300);
  PlaneView v(ctx, WorldRect{0, 0, 0.3, 0.3}, PixelRect{20, 20, 280, 280});
  const PlaneGrid g{3, 3, 0, 0, 0.1, 0.1};
  const std::vector<Rgb> palette = {{228, 26, 28}, {55, 126, 184}, {77, 175, 74}, {152, 78, 163}};
  const std::vector<int> cats = {0, 1, 2, 3, 0, 1, -1, 3, 2};
  v.add_category_field(g, cats, palette);
  v.add_legend({"a", "b", "c", "d"}, palette, 300, 280);
  const Image img = v.render();
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) {
      const unsigned char* p = img.at(static_cast<int>(v.px_x(0.05 + 0.1 * i)), static_cast<int>(v.px_y(0.05 + 0.1 * k)));
      const int c = cats[k * 3 + i];
      EXPECT_EQ(channel_distance(p, c >= 0 ? palette[c] : Rgb{255, 255, 255}), 0) << "cell " << i << "," << k;
    }
  // Each legend square shows its colour.
  for (const Rgb& c : palette) {
    bool seen = false;
    for (int y = 0; y < img.height && !seen; ++y)
      for (int x = 300; x < img.width && !seen; ++x) seen = channel_distance(img.at(x, y), c) == 0;
    EXPECT_TRUE(seen);
  }
}

}  // namespace
}  // namespace rheomap::render

namespace {
// The values of a log axis's ticks, rounded to what they read.
std::vector<double> tick_values(double lo, double hi) {
  std::vector<double> v;
  for (double t : rheomap::render::log_ticks(std::log10(lo), std::log10(hi))) v.push_back(std::round(std::pow(10.0, t) * 1e6) / 1e6);
  return v;
}
}  // namespace

TEST(Chart, LogAxesTickAtOneTwoFiveDecadesOrEvenStepsOverANarrowRangeWithoutEmptyEnds) {
  EXPECT_EQ(tick_values(0.003, 0.04), (std::vector<double>{0.0025, 0.005, 0.01, 0.02, 0.05}));
  // The paper's frequencies: the axis ends a little beyond them, not a sixth of a decade (10).
  EXPECT_EQ(tick_values(15, 150), (std::vector<double>{12, 20, 50, 100, 200}));
  EXPECT_EQ(tick_values(0.009, 0.6), (std::vector<double>{0.007, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 0.7}));
  EXPECT_EQ(tick_values(0.4, 450), (std::vector<double>{0.3, 1, 10, 100, 600}));  // three decades: decades only between the ends
  // Data on decades: the ends just beyond them, not a whole decade further (0.1-1000).
  EXPECT_EQ(tick_values(1, 100), (std::vector<double>{0.8, 1, 10, 100, 120}));
  EXPECT_EQ(tick_values(1e-4, 0.1), (std::vector<double>{8e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.15}));
  // An end a hair from a tick keeps its place but not its label (120 beside 100, 25 px apart).
  const std::vector<double> px{100, 125, 400, 675, 700};
  EXPECT_TRUE(rheomap::render::end_label_crowded(px, 0, 30) && rheomap::render::end_label_crowded(px, 4, 30));
  EXPECT_FALSE(rheomap::render::end_label_crowded(px, 1, 30) || rheomap::render::end_label_crowded(px, 2, 30));
  EXPECT_FALSE(rheomap::render::end_label_crowded(px, 0, 20));
  // A frequency sweep of 30-44 Hz: its own steps, not 20-50, and fine enough that neither end of
  // the axis is more than 15 % empty (steps of 5 would start it at 25, 27 % below the data).
  EXPECT_EQ(tick_values(30, 44), (std::vector<double>{28, 30, 32, 34, 36, 38, 40, 42, 44, 46}));  // 30 itself is not on the frame
  EXPECT_EQ(tick_values(0.0051, 0.0062), (std::vector<double>{0.0048, 0.005, 0.0052, 0.0054, 0.0056, 0.0058, 0.006, 0.0062, 0.0064}));
  EXPECT_EQ(tick_values(26, 32), (std::vector<double>{25, 26, 27, 28, 29, 30, 31, 32, 33}));  // a host's frequencies
  // Two psi with their intervals, 0.145-0.294: from 0.14, not from 0.1 (a third of the axis empty).
  EXPECT_EQ(tick_values(0.1445, 0.294), (std::vector<double>{0.14, 0.16, 0.18, 0.2, 0.22, 0.24, 0.26, 0.28, 0.3, 0.32}));
}

namespace rheomap::render {
namespace {

// A point's label goes where no line strikes it through: beside a point just under a steep line,
// the first place (above right) is crossed by it, and the label takes another.
TEST(Chart, APointsLabelKeepsOffTheLines) {
  HeadlessContext ctx(GlBackend::Egl, 1280, 800);
  auto line = PointSeries::named("line", {214, 39, 40});
  for (double x : {1.0, 100.0}) line.x.push_back(x), line.y.push_back(x);
  auto point = PointSeries::named("point", {31, 119, 180}, false);
  point.x = {10.0}, point.y = {9.3}, point.labels = {"a long label"};
  const Image img = draw_log_log(ctx, "labels", "x", "y", {line, point});
  const auto label = std::find_if(img.texts.begin(), img.texts.end(), [](const TextBox& t) { return t.text == "a long label"; });
  ASSERT_NE(label, img.texts.end());
  int struck = 0;  // the line's red inside the label's box
  for (int y = std::max(0, label->bottom); y < std::min(img.height, label->top); ++y)
    for (int x = std::max(0, label->left); x < std::min(img.width, label->right); ++x)
      struck += channel_distance(img.at(x, y), {214, 39, 40}) <= 30;
  EXPECT_EQ(struck, 0) << "the label at [" << label->left << ", " << label->right << "] x [" << label->bottom << ", " << label->top << "]";
}

// A bound (a resting bed's psi, known only to lie below it) is drawn as a triangle pointing down,
// a measured value as a square: the rows of the bound's mark narrow downwards, the square's do not.
TEST(Chart, ABoundPointsDownAndAValueIsASquare) {
  HeadlessContext ctx(GlBackend::Egl, 1280, 800);
  const Rgb bound_ink{214, 39, 40}, value_ink{31, 119, 180};
  auto bound = PointSeries::named("", bound_ink, false), value = PointSeries::named("", value_ink, false);  // unnamed: no legend
  bound.x = {10.0}, bound.y = {0.005}, bound.bound = {1};
  value.x = {50.0}, value.y = {0.5};
  const Image img = draw_log_log(ctx, "marks", "f", "ψ", {bound, value});
  // Each mark's rows (bottom up), their widths in its colour.
  auto widths = [&](Rgb c) {
    std::vector<int> w;
    for (int y = 0; y < img.height; ++y) {
      int n = 0;
      for (int x = 0; x < img.width; ++x) n += channel_distance(img.at(x, y), c) <= 30;
      if (n) w.push_back(n);
    }
    return w;
  };
  const std::vector<int> b = widths(bound_ink), v = widths(value_ink);
  ASSERT_GE(b.size(), 8u);
  ASSERT_GE(v.size(), 8u);
  EXPECT_GE(b.back(), 3 * b.front()) << "the bound's top row against its bottom row";
  EXPECT_LE(std::abs(v.back() - v.front()), 2) << "the square's";
}

// A log axis past 10^5 or under 0.001 writes its powers of ten as 10 with the exponent raised
// beside it, the exponent's own text as tall as the legibility rule asks (superscript glyphs were
// too small to read: the work-precision picture's steps), clear of the 10 it belongs to.
TEST(Chart, PowersOfTenAreWrittenLegibly) {
  HeadlessContext ctx(GlBackend::Egl, 2000, 640);
  auto s = PointSeries::named("runs", {31, 119, 180});
  s.x = {1.7e6, 6e6, 1.8e7}, s.y = {2e-4, 1e-3, 8e-3};
  const Image img = draw_log_log(ctx, "work", "time steps driven", "error", {s});
  int powers = 0;
  for (std::size_t k = 0; k < img.texts.size(); ++k) {
    const TextBox& t = img.texts[k];
    for (const char* small : {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹", "⁻"})
      EXPECT_EQ(t.text.find(small), std::string::npos) << t.text;
    if (t.text.size() < 2 || t.text.substr(t.text.size() - 2) != "10") continue;
    // Its exponent: the next text, right of it and raised (0.001 and up are written plainly).
    ASSERT_LT(k + 1, img.texts.size()) << t.text << " ends the texts";
    const TextBox& e = img.texts[k + 1];
    EXPECT_TRUE(e.text == "6" || e.text == "7" || e.text == "−4") << t.text << " then " << e.text;
    EXPECT_GE(e.left, t.right) << t.text;
    EXPECT_GT(e.bottom, t.bottom + 3) << t.text;
    EXPECT_GE(e.top - e.bottom, 11) << e.text;
    ++powers;
  }
  EXPECT_GE(powers, 4) << "10⁶ and 10⁷ on x, 10⁻⁴ ... 10⁻² on y";
}

// A run's last sample a hair past cycle 20 and a force of -1e-6 M g do not add a step of axis; the
// tick labels are the chart's own text (VTK 9.1's axis drew them ~1.5 x larger), clear of each other
// and of the titles.
// A line of points at one frequency (a gap study's) is ticked at it, not only at 50 and 70.
TEST(Chart, ASingleSweptFrequencyIsTicked) {
  HeadlessContext ctx(GlBackend::Egl, 1280, 800);
  auto s = PointSeries::named("points", {214, 39, 40}, false);
  s.x = {60.0, 60.0}, s.y = {0.2, 0.3};
  const Image img = draw_log_log(ctx, "one frequency", "f [Hz]", "ψ", {s}, {}, {0, 0}, {60.0});
  EXPECT_TRUE(std::any_of(img.texts.begin(), img.texts.end(), [](const TextBox& t) { return t.text == "60"; }));
}

TEST(Chart, TickLabelsAreTheChartsTextAndAnEndAHairPastATickStopsThere) {
  HeadlessContext ctx(GlBackend::Egl, 1280, 720);
  std::vector<double> x, y;
  for (int k = 0; k <= 400; ++k) x.push_back(16 + 4.00003 * k / 400), y.push_back(k == 7 ? -1e-6 : 10.0 * k / 400);
  const Image img = draw_lines(ctx, "ticks", x, "drive cycle", "force / M g", {{"series", y, {31, 119, 180}}});
  std::set<std::string> numbers;
  int tallest_number = 0;
  for (const auto& t : img.texts)
    if (!t.text.empty() && (std::isdigit(static_cast<unsigned char>(t.text[0])) || t.text[0] == '-')) {
      numbers.insert(t.text);
      tallest_number = std::max(tallest_number, t.top - t.bottom);
    }
  EXPECT_TRUE(numbers.count("16") && numbers.count("20")) << "the x axis's ends";
  EXPECT_FALSE(numbers.count("21")) << "a sample 3e-5 of a cycle past 20 adds no tick";
  EXPECT_FALSE(numbers.count("-2") || numbers.count("-5")) << "a value of -1e-6 adds no tick below 0";
  const auto title = std::find_if(img.texts.begin(), img.texts.end(), [](const TextBox& t) { return t.text == "drive cycle"; });
  ASSERT_NE(title, img.texts.end());
  EXPECT_GT(tallest_number, 0);
  EXPECT_LE(tallest_number, title->top - title->bottom) << "tick labels no taller than the axis title";
  for (std::size_t i = 0; i < img.texts.size(); ++i)
    for (std::size_t j = i + 1; j < img.texts.size(); ++j) {
      const auto &a = img.texts[i], &b = img.texts[j];
      EXPECT_TRUE(a.right <= b.left || b.right <= a.left || a.top <= b.bottom || b.top <= a.bottom) << a.text << " over " << b.text;
    }
}

// A series at 0 throughout lies on the x axis, where no one sees it: its legend says so (a run
// whose bed never touched the lid had an entry for the lid's force and no line anyone could find).
TEST(Chart, ASeriesAtZeroThroughoutSaysSoInItsLegend) {
  HeadlessContext ctx(GlBackend::Egl, 1280, 720);
  std::vector<double> x, floor, lid(50, 0.0);
  for (int k = 0; k < 50; ++k) x.push_back(k * 0.1), floor.push_back(k % 10 == 3 ? 8.0 : 0.0);
  const Image img = draw_lines(ctx, "forces", x, "drive cycle", "force / M g", {{"floor", floor, {44, 160, 44}}, {"lid", lid, {214, 39, 40}}});
  auto has = [&](const std::string& s) { return std::any_of(img.texts.begin(), img.texts.end(), [&](const TextBox& t) { return t.text == s; }); };
  EXPECT_TRUE(has("floor"));
  EXPECT_TRUE(has("lid (0 throughout)"));
}

// A title too long for its picture breaks where it reads as two parts, each line inside the
// picture: at "; " where the colon's break would leave a longer line (the damping contour's key
// after its name), at ": " where that is the better one, and at a space without either.
TEST(Chart, ALongTitleBreaksWhereItsLinesAreShortestAndBothFit) {
  const std::string contour = "Specific damping capacity ψ at gap Ly = 5 mm (sweep gap_study_quick) (log scale); white lines: phase boundaries";
  const int W = 1280, left = 150, font = 20;
  const PlaneView::FittedTitle c = PlaneView::fitted_title(contour, left, W, font);
  ASSERT_EQ(c.lines, 2);
  EXPECT_EQ(c.text.substr(c.text.find('\n') - 1, 2), ";\n") << c.text;
  for (const std::string& line : {c.text.substr(0, c.text.find('\n')), c.text.substr(c.text.find('\n') + 1)})
    EXPECT_LE(left + PlaneView::text_width_px(line, font), W - 10) << line;
  const PlaneView::FittedTitle chart =
      PlaneView::fitted_title("Damping curves (sweep paper): ψ against f at each A (A in mm at each curve's end)", 100, 640, 16);
  EXPECT_NE(chart.text.find(":\n"), std::string::npos) << chart.text;
  const PlaneView::FittedTitle plain =
      PlaneView::fitted_title("a title with no colon and no semicolon that is far too long for a narrow picture", 20, 400, 16);
  ASSERT_EQ(plain.lines, 2);
  EXPECT_LE(20 + PlaneView::text_width_px(plain.text.substr(0, plain.text.find('\n')), 16), 390);
  EXPECT_EQ(PlaneView::fitted_title("short", 20, 400, 16).text, "short");
}

// A small chart (640 x 360) with a long title and a long legend entry: the title breaks after its
// colon, and no text leaves the picture or lies over another.
TEST(Chart, ASmallChartKeepsItsTextInsideAndApart) {
  HeadlessContext ctx(GlBackend::Egl, 640, 360);
  std::vector<double> x, y;
  for (int k = 0; k <= 40; ++k) x.push_back(k), y.push_back(0.001 * k);
  const Image img = draw_lines(ctx, "Wall work per cycle: stationary from cycle 1, period 1 cycle, mean 0.000743 J ± 0.00065 (95 %)", x,
                               "drive cycle", "wall work [J]", {{"bed's centre of mass", y, {31, 119, 180}}});
  ASSERT_FALSE(img.texts.empty());
  for (std::size_t i = 0; i < img.texts.size(); ++i) {
    const auto& a = img.texts[i];
    EXPECT_GE(a.left, 0) << a.text;
    EXPECT_LE(a.right, img.width) << a.text;
    EXPECT_GE(a.bottom, 0) << a.text;
    EXPECT_LE(a.top, img.height) << a.text;
    for (std::size_t j = i + 1; j < img.texts.size(); ++j) {
      const auto& b = img.texts[j];
      EXPECT_TRUE(a.right <= b.left || b.right <= a.left || a.top <= b.bottom || b.top <= a.bottom) << a.text << " over " << b.text;
    }
  }
}

// A NaN in a joined series breaks its line: the points either side are not bridged.
TEST(Chart, ANanBreaksTheLineThere) {
  HeadlessContext ctx(GlBackend::Egl, 1280, 800);
  auto joined = [](std::vector<double> y) {
    auto s = PointSeries::named("curve", {214, 39, 40});
    s.x = {1.0, 3.0, 10.0}, s.y = std::move(y);
    return s;
  };
  auto red_in_middle = [](const Image& img) {  // the line's red well clear of the marks, across the chart
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = img.width * 3 / 10; x < img.width * 4 / 10; ++x) n += channel_distance(img.at(x, y), {214, 39, 40}) <= 30;
    return n;
  };
  const Image whole = draw_log_log(ctx, "whole", "x", "y", {joined({1.0, 1.0, 1.0})});
  const Image broken = draw_log_log(ctx, "broken", "x", "y", {joined({1.0, std::nan(""), 1.0})});
  EXPECT_GT(red_in_middle(whole), 50);
  EXPECT_EQ(red_in_middle(broken), 0);
}

// Curves that end close together are named at their ends: each name right of its curve's last
// point, none over another, all inside the picture, in the curves' own order bottom to top, and the
// one curve alone keeps its name level with its end.
TEST(Chart, CurvesNamedAtTheirEndsSpreadTheirNamesClearOfEachOther) {
  HeadlessContext ctx(GlBackend::Egl, 1280, 800);
  std::vector<PointSeries> curves;
  for (int i = 0; i < 10; ++i) {  // ten ends within 3 % of each other at x = 100
    auto s = PointSeries::named("curve " + std::to_string(i), {static_cast<unsigned char>(20 * i), 60, 120});
    s.x = {1.0, 100.0}, s.y = {1.0 + i, 0.2 * (1 + 0.003 * i)}, s.end_label = "c" + std::to_string(i);
    curves.push_back(std::move(s));
  }
  auto alone = PointSeries::named("alone", {200, 30, 30});
  alone.x = {1.0, 100.0}, alone.y = {0.01, 0.02}, alone.end_label = "by itself";
  curves.push_back(alone);
  const Image img = draw_log_log(ctx, "ends", "x", "y", curves);
  std::vector<TextBox> names;
  for (const auto& t : img.texts)
    if (t.text[0] == 'c' && t.text.size() == 2) names.push_back(t);
  ASSERT_EQ(names.size(), 10u);
  std::sort(names.begin(), names.end(), [](const TextBox& a, const TextBox& b) { return a.bottom < b.bottom; });
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(names[i].text, "c" + std::to_string(i)) << "bottom to top in the ends' order";
    EXPECT_GE(names[i].bottom, 0);
    EXPECT_LE(names[i].top, img.height);
    EXPECT_LE(names[i].right, img.width);
    for (const auto& t : img.texts) {  // the legend's entries beside the chart
      if (t.text.rfind("curve ", 0) == 0) {
        EXPECT_TRUE(names[i].right <= t.left || names[i].left >= t.right || names[i].top <= t.bottom || names[i].bottom >= t.top)
            << names[i].text << " over the legend's " << t.text;
      }
    }
    if (i > 0) {
      EXPECT_GE(names[i].bottom, names[i - 1].top) << names[i].text << " over " << names[i - 1].text;
    }
  }
  const auto a = std::find_if(img.texts.begin(), img.texts.end(), [](const TextBox& t) { return t.text == "by itself"; });
  ASSERT_NE(a, img.texts.end());
  // The lone curve ends a decade below the others: its name stays beside its end, below theirs.
  EXPECT_LT(a->top, names.front().bottom);
  EXPECT_GT(a->left, names.front().left - 2);
  EXPECT_LT(a->left, names.front().left + 2);  // every name starts the same distance right of x = 100
}

}  // namespace
}  // namespace rheomap::render
