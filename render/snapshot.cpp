#include "render/snapshot.hpp"

#include <cmath>

#include "render/round_numbers.hpp"

namespace rheomap::render {

SnapshotRenderer::SnapshotRenderer(HeadlessContext& ctx, const SnapshotStyle& s) : style_(s) {
  const int W = ctx.width(), H = ctx.height();
  const double pad = 0.02 * s.box_width_m;
  const WorldRect world{-pad, -s.travel_m - pad, s.box_width_m + pad, s.box_height_m + s.travel_m + pad};
  if (s.thumbnail) {
    view_ = std::make_unique<PlaneView>(ctx, world, PixelRect{10, 10, W - 10, H - 10});  // clear of a montage's frame
    outline_ = view_->add_rectangle({0, 0, s.box_width_m, s.box_height_m}, {40, 40, 40}, 1.5);
    return;
  }
  const int bar_w = s.quantity.empty() ? 0 : std::max(150, W / 8);  // room for the bar's title at small sizes
  const PixelRect plot{std::max(20, W / 30), std::max(40, H / 9), W - bar_w - std::max(20, W / 30), H - std::max(40, H / 9)};
  view_ = std::make_unique<PlaneView>(ctx, world, plot);
  outline_ = view_->add_rectangle({0, 0, s.box_width_m, s.box_height_m}, {40, 40, 40}, std::max(1.5, H / 360.0));
  title_ = view_->add_text("", plot.left, H - std::max(28, H / 16), std::max(12, H / 36), {20, 20, 20});
  if (!s.quantity.empty())
    view_->add_colour_bar(s.map, s.lo, s.hi, s.quantity,
                          {W - bar_w + 5, plot.bottom + H / 20, W - std::max(10, W / 60), plot.top - H / 20}, s.clipped);
  // A round length near a fifth of the box width.
  const double len = one_two_five_at_most(0.2 * s.box_width_m);
  char label[32];
  std::snprintf(label, sizeof label, "%g mm", len * 1e3);
  view_->add_scale_bar(len, label);
}

Image SnapshotRenderer::draw(const std::vector<float>& x, const std::vector<float>& z, const std::vector<float>& radius,
                             const std::vector<float>& value, double box_z, const std::string& title) {
  std::vector<Rgb> colour(x.size(), style_.single_colour);
  if (!style_.quantity.empty()) {
    const double span = style_.hi > style_.lo ? style_.hi - style_.lo : 1.0;
    for (std::size_t k = 0; k < x.size(); ++k) colour[k] = map_colour(style_.map, (value[k] - style_.lo) / span);
  }
  view_->set_spheres(x, z, radius, colour);
  view_->move_rectangle(outline_, {0, box_z, style_.box_width_m, box_z + style_.box_height_m});
  if (!style_.thumbnail) view_->set_text(title_, title);
  return view_->render();
}

}  // namespace rheomap::render
