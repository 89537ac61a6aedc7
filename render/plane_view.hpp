#pragma once
// A picture of the (x, z) plane seen along y: world coordinates in metres mapped to pixels with a
// fixed camera (parallel projection), so every frame and run drawn with the same rectangles lines
// up. Layers: spheres, rectangles, scalar fields, arrows, text, a colour bar, a scale bar.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/colour_map.hpp"
#include "render/headless_context.hpp"
#include "render/image.hpp"

class vtkRenderer;
class vtkPolyData;
class vtkTextActor;

namespace rheomap::render {

// No text is drawn smaller (font size in pixels, about 0.7 of it the capitals' height): legible
// at the size pictures are drawn.
inline constexpr int kSmallestFontPx = 13;

struct WorldRect {
  double x0, z0, x1, z1;  // m
};
struct PixelRect {
  int left, bottom, right, top;  // pixels from the bottom-left corner
};

// A regular grid of cells on the plane: nx x nz cells from (x0, z0), cell size dx x dz.
struct PlaneGrid {
  int nx, nz;
  double x0, z0, dx, dz;
};

class PlaneView {
 public:
  PlaneView(HeadlessContext& ctx, WorldRect world, PixelRect plot);
  ~PlaneView();

  double px_per_m() const { return scale_; }
  double px_x(double x_m) const;
  double px_y(double z_m) const;

  // Spheres drawn as shaded discs; positions (x, z) and radii in m, one colour each.
  void set_spheres(const std::vector<float>& x, const std::vector<float>& z, const std::vector<float>& radius,
                   const std::vector<Rgb>& colour);
  // An outline that can be moved later (the container): returns its index.
  int add_rectangle(WorldRect r, Rgb colour, double width_px);
  void move_rectangle(int index, WorldRect r);
  // Cell values on a grid, coloured through the map over [lo, hi] (log: in log10, 0 < lo); values
  // beyond take its end colours; NaN cells are left empty.
  void add_scalar_field(const PlaneGrid& g, const std::vector<double>& values, ColourMap map, double lo, double hi,
                        bool log = false);
  // One category per cell (index into palette; -1 leaves the cell empty), drawn in exact colours.
  void add_category_field(const PlaneGrid& g, const std::vector<int>& category, const std::vector<Rgb>& palette);
  // A legend of coloured squares with labels, top-left corner at (x_px, y_px), one row per entry.
  // font_px 0: the picture's height / 45.
  // glyphs: per entry, a character drawn in place of the colour box (empty: the box).
  void add_legend(const std::vector<std::string>& labels, const std::vector<Rgb>& colours, int x_px, int y_px, int font_px = 0,
                  const std::vector<std::string>& glyphs = {});
  // Arrows at cell centres, length = |v| * m_per_unit (m), where |v| > 0.
  void add_arrows(const PlaneGrid& g, const std::vector<double>& vx, const std::vector<double>& vz, double m_per_unit,
                  Rgb colour);
  // Text (UTF-8: Greek and superscripts drawn) at a pixel position; align 0 left, 1 centre,
  // 2 right; on a box of `background` where given (a label that lines must not cross).
  // Returns an index for set_text.
  int add_text(const std::string& text, int x_px, int y_px, int size_px, Rgb colour, int align = 0,
               std::optional<Rgb> background = std::nullopt);
  void set_text(int index, const std::string& text);
  // Where each text of add_text lies once drawn (pixels, from the bottom left), in their order:
  // for laying labels out and for tests that they do not overlap.
  std::vector<PixelRect> text_boxes();
  // Before drawing: about where add_text would put a text, and whether that is clear of the texts
  // added so far (for placing labels).
  static PixelRect estimated_box(const std::string& text, int x_px, int y_px, int size_px, int align);
  // The width in pixels a single line of text will take in the pictures' font (measured by VTK's
  // text renderer; the estimate above where it cannot measure).
  static int text_width_px(const std::string& text, int size_px);
  // A title from left_px that fits the picture's width W on one line, else broken onto a second
  // after its first ": " or "; " (the one with the narrower longer line), else after a space: the
  // text to draw and its lines (1 or 2).
  struct FittedTitle {
    std::string text;
    int lines = 1;
  };
  static FittedTitle fitted_title(const std::string& title, int left_px, int W, int size_px);
  bool clear_of_text(const PixelRect& r) const;
  // clipped: some values lie beyond [lo, hi] and take its end colours; a note under the bar says so.
  // log: the bar in log10, ticked at the 1-2-5 values (or the decades) inside [lo, hi].
  void add_colour_bar(ColourMap map, double lo, double hi, const std::string& title, PixelRect where, bool clipped = false,
                      bool log = false);
  // A bar of discrete bands, bottom to top, each edge labelled (edges.size() == bands.size() + 1).
  void add_band_bar(const std::vector<Rgb>& bands, const std::vector<std::string>& edges, const std::string& title,
                    PixelRect where, int font_px);
  // Where add_axes writes the x axis's title under the world rectangle w (its box, pixels).
  PixelRect x_title_box(WorldRect w, const std::string& x_title) const;
  // Axes along the bottom and left of the world rectangle, ticks in mm.
  void add_axes(WorldRect w, const std::string& x_title, const std::string& z_title);
  // Axes along the world rectangle labelled with the given data ranges (charts).
  // `labels`: how many evenly spaced labels (0: none) on each axis.
  void add_axes(WorldRect w, double x_lo, double x_hi, double z_lo, double z_hi, const std::string& x_title,
                const std::string& z_title, int x_labels, int z_labels);
  void add_polyline(const std::vector<double>& x, const std::vector<double>& z, Rgb colour, double width_px);
  // layer 0: behind the polylines; 1, 2: in front of them (a mark that must stay whole), 2 over 1.
  void add_filled_rectangle(WorldRect r, Rgb colour, int layer = 0);
  // A convex polygon through the points in order (a mark's triangle), layered as a rectangle.
  void add_filled_polygon(const std::vector<double>& x, const std::vector<double>& z, Rgb colour, int layer = 0);
  // Values at the nodes of a grid (node (i, k) at (x0 + i dx, z0 + k dz), nx x nz nodes): filled
  // bands between the levels, coloured through the map over [levels.front(), levels.back()].
  void add_filled_contours(const PlaneGrid& nodes, const std::vector<double>& values, const std::vector<double>& levels,
                           ColourMap map);
  // Iso-lines at the levels, each labelled (labels[k], on a white box) where it passes nearest the
  // middle with its label clear of every text drawn so far. hidden: empty, or per node 1 where no
  // line is drawn (a segment with an end nearest such a node is left out).
  void add_iso_lines(const PlaneGrid& nodes, const std::vector<double>& values, const std::vector<double>& levels,
                     const std::vector<std::string>& labels, Rgb colour, int font_px, const std::vector<char>& hidden = {});
  // A picture shown on the world rectangle (thumbnails in a montage).
  void add_image(WorldRect r, const Image& img);
  // A bar of the given length (m) in the bottom-left corner of the plot, labelled.
  void add_scale_bar(double length_m, const std::string& label);

  Image render();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double scale_ = 1, focus_x_ = 0, focus_z_ = 0;
  int width_, height_;
  PixelRect plot_;
};

}  // namespace rheomap::render
