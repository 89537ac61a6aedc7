#include "render/plane_view.hpp"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkArrowSource.h>
#include <vtkAxisActor2D.h>
#include <vtkBandedPolyDataContourFilter.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkContourFilter.h>
#include <vtkCoordinate.h>
#include <vtkDataSetMapper.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGlyph3D.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <filesystem>

#include "render/round_numbers.hpp"

namespace rheomap::render {

namespace {
// Shaded disc: full colour at the centre, darkening to the rim, as a lit sphere seen head-on.
const char* kSphereSplat =
    "//VTK::Color::Impl\n"
    "float dist = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
    "if (dist > 1.0) { discard; } else {\n"
    "  float shade = 0.45 + 0.55 * sqrt(1.0 - dist);\n"
    "  ambientColor *= shade; diffuseColor *= shade; }\n";

void set_colour(vtkProperty* p, Rgb c) { p->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0); }

// DejaVu Sans (fonts-dejavu-core) where installed: VTK's own Arial has no Greek (Gamma, psi).
constexpr const char* kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
void set_font(vtkTextProperty* p, int size_px, double r, double g, double b) {
  static const bool have_file = std::filesystem::exists(kFontFile);
  if (have_file) {
    p->SetFontFamily(VTK_FONT_FILE);
    p->SetFontFile(kFontFile);
  } else {
    p->SetFontFamilyToArial();
  }
  p->SetFontSize(std::max(size_px, kSmallestFontPx));
  p->SetColor(r, g, b);
  p->SetLineSpacing(1.25);  // a broken title's second line clear of the first's descenders (underscores)
  p->ShadowOff();
  p->ItalicOff();
  p->BoldOff();
}

// One filled quadrilateral through four corners, in order.
vtkSmartPointer<vtkPolyData> quad(const double (&c)[4][3]) {
  vtkNew<vtkPoints> pts;
  for (const auto& p : c) pts->InsertNextPoint(p);
  vtkNew<vtkCellArray> cell;
  const vtkIdType ids[4] = {0, 1, 2, 3};
  cell->InsertNextCell(4, ids);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(cell);
  return pd;
}

// An unlit actor of one colour for lines or polygons in the plane.
vtkSmartPointer<vtkActor> flat_actor(vtkPolyData* pd, Rgb colour, double line_width_px) {
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputData(pd);
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(m);
  set_colour(a->GetProperty(), colour);
  a->GetProperty()->SetLineWidth(static_cast<float>(line_width_px));
  a->GetProperty()->LightingOff();
  return a;
}
}  // namespace

struct PlaneView::Impl {
  HeadlessContext* ctx;
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkSmartPointer<vtkPolyData> spheres = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkActor> sphere_actor;
  std::vector<vtkSmartPointer<vtkPoints>> rectangles;
  std::vector<vtkSmartPointer<vtkTextActor>> texts;
  std::vector<PixelRect> estimated;  // per text, before drawing
  std::vector<vtkSmartPointer<vtkLookupTable>> luts;
};

PlaneView::PlaneView(HeadlessContext& ctx, WorldRect world, PixelRect plot) : impl_(std::make_unique<Impl>()) {
  impl_->ctx = &ctx;
  width_ = ctx.width();
  height_ = ctx.height();
  plot_ = plot;
  // Largest scale that fits the world rectangle in the plot rectangle; centred in it.
  scale_ = std::min((plot.right - plot.left) / (world.x1 - world.x0), (plot.top - plot.bottom) / (world.z1 - world.z0));
  const double cx = 0.5 * (plot.left + plot.right), cy = 0.5 * (plot.bottom + plot.top);
  focus_x_ = 0.5 * (world.x0 + world.x1) + (0.5 * width_ - cx) / scale_;
  focus_z_ = 0.5 * (world.z0 + world.z1) + (0.5 * height_ - cy) / scale_;
  vtkRenderer* r = impl_->renderer;
  r->SetBackground(1, 1, 1);
  vtkCamera* cam = r->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(focus_x_, 0, focus_z_);
  cam->SetPosition(focus_x_, -1.0, focus_z_);  // looking along +y: x to the right, z up
  cam->SetViewUp(0, 0, 1);
  cam->SetParallelScale(0.5 * height_ / scale_);
  cam->SetClippingRange(0.5, 1.5);
  ctx.window()->AddRenderer(r);
}

PlaneView::~PlaneView() { impl_->ctx->window()->RemoveRenderer(impl_->renderer); }

double PlaneView::px_x(double x) const { return 0.5 * width_ + (x - focus_x_) * scale_; }
double PlaneView::px_y(double z) const { return 0.5 * height_ + (z - focus_z_) * scale_; }

void PlaneView::set_spheres(const std::vector<float>& x, const std::vector<float>& z, const std::vector<float>& radius,
                            const std::vector<Rgb>& colour) {
  const vtkIdType n = static_cast<vtkIdType>(x.size());
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToFloat();
  pts->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> r;
  r->SetName("radius");
  r->SetNumberOfValues(n);
  vtkNew<vtkUnsignedCharArray> c;
  c->SetName("colour");
  c->SetNumberOfComponents(3);
  c->SetNumberOfTuples(n);
  for (vtkIdType k = 0; k < n; ++k) {
    pts->SetPoint(k, x[k], 0.0, z[k]);
    r->SetValue(k, radius[k]);
    c->SetTypedTuple(k, &colour[k].r);
  }
  impl_->spheres->SetPoints(pts);
  impl_->spheres->GetPointData()->SetScalars(c);
  impl_->spheres->GetPointData()->AddArray(r);
  if (!impl_->sphere_actor) {
    vtkNew<vtkPointGaussianMapper> m;
    m->SetInputData(impl_->spheres);
    m->SetScaleArray("radius");
    m->SetScaleFactor(1.0);
    m->EmissiveOff();
    m->SetSplatShaderCode(kSphereSplat);
    m->SetColorModeToDirectScalars();
    impl_->sphere_actor = vtkSmartPointer<vtkActor>::New();
    impl_->sphere_actor->SetMapper(m);
    impl_->sphere_actor->GetProperty()->SetAmbient(1.0);
    impl_->sphere_actor->GetProperty()->SetDiffuse(0.0);
    impl_->renderer->AddActor(impl_->sphere_actor);
  }
  impl_->spheres->Modified();
}

int PlaneView::add_rectangle(WorldRect w, Rgb colour, double width_px) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  pts->SetNumberOfPoints(4);
  const vtkIdType loop[5] = {0, 1, 2, 3, 0};
  lines->InsertNextCell(5, loop);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  auto a = flat_actor(pd, colour, width_px);
  a->SetPosition(0, -0.1, 0);  // in front of the spheres
  impl_->renderer->AddActor(a);
  impl_->rectangles.push_back(pts.Get());
  move_rectangle(static_cast<int>(impl_->rectangles.size()) - 1, w);
  return static_cast<int>(impl_->rectangles.size()) - 1;
}

void PlaneView::move_rectangle(int i, WorldRect w) {
  vtkPoints* p = impl_->rectangles.at(i);
  p->SetPoint(0, w.x0, 0, w.z0);
  p->SetPoint(1, w.x1, 0, w.z0);
  p->SetPoint(2, w.x1, 0, w.z1);
  p->SetPoint(3, w.x0, 0, w.z1);
  p->Modified();
}

void PlaneView::add_scalar_field(const PlaneGrid& g, const std::vector<double>& values, ColourMap map, double lo, double hi,
                                 bool log) {
  vtkNew<vtkImageData> img;
  img->SetDimensions(g.nx + 1, 1, g.nz + 1);
  img->SetOrigin(g.x0, 0.05, g.z0);  // behind the spheres and arrows
  img->SetSpacing(g.dx, 1, g.dz);
  vtkNew<vtkDoubleArray> v;
  v->SetName("value");
  v->SetNumberOfValues(static_cast<vtkIdType>(g.nx) * g.nz);
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i)
      v->SetValue(static_cast<vtkIdType>(k) * g.nx + i, values[static_cast<std::size_t>(k) * g.nx + i]);
  img->GetCellData()->SetScalars(v);
  auto lut = vtkSmartPointer<vtkLookupTable>::Take(new_lookup_table(map, lo, hi, log));
  lut->SetNanColor(1, 1, 1, 1);
  impl_->luts.push_back(lut);
  vtkNew<vtkDataSetMapper> m;
  m->SetInputData(img);
  m->SetLookupTable(lut);
  m->SetScalarRange(lo, hi);
  m->SetScalarModeToUseCellData();
  m->SetColorModeToMapScalars();
  vtkNew<vtkActor> a;
  a->SetMapper(m);
  a->GetProperty()->LightingOff();
  impl_->renderer->AddActor(a);
}

void PlaneView::add_category_field(const PlaneGrid& g, const std::vector<int>& category, const std::vector<Rgb>& palette) {
  vtkNew<vtkImageData> img;
  img->SetDimensions(g.nx + 1, 1, g.nz + 1);
  img->SetOrigin(g.x0, 0.05, g.z0);
  img->SetSpacing(g.dx, 1, g.dz);
  vtkNew<vtkUnsignedCharArray> c;
  c->SetName("category");
  c->SetNumberOfComponents(4);
  c->SetNumberOfTuples(static_cast<vtkIdType>(g.nx) * g.nz);
  for (vtkIdType k = 0; k < c->GetNumberOfTuples(); ++k) {
    const int cat = category[k];
    const Rgb col = cat >= 0 && cat < static_cast<int>(palette.size()) ? palette[cat] : Rgb{255, 255, 255};
    const unsigned char rgba[4] = {col.r, col.g, col.b, static_cast<unsigned char>(cat >= 0 ? 255 : 0)};
    c->SetTypedTuple(k, rgba);
  }
  img->GetCellData()->SetScalars(c);
  vtkNew<vtkDataSetMapper> m;
  m->SetInputData(img);
  m->SetScalarModeToUseCellData();
  m->SetColorModeToDirectScalars();  // the colours as given, no lookup table in between
  vtkNew<vtkActor> a;
  a->SetMapper(m);
  a->GetProperty()->LightingOff();
  impl_->renderer->AddActor(a);
}

void PlaneView::add_legend(const std::vector<std::string>& labels, const std::vector<Rgb>& colours, int x, int y, int font_px,
                           const std::vector<std::string>& glyphs) {
  const int font = font_px > 0 ? font_px : std::max(10, height_ / 45);
  const int box = font_px > 0 ? font + 4 : std::max(10, height_ / 40), gap = box / 2;
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const double top = y - static_cast<double>(k) * (box + gap);
    const double x0 = x, x1 = x + box;
    if (k < glyphs.size() && !glyphs[k].empty()) {  // the entry's mark is a character standing for it
      add_text(glyphs[k], x + box / 2, static_cast<int>(top - box), font + 4, colours[k], 1);
      add_text(labels[k], x + box + gap, static_cast<int>(top - box), font, {25, 25, 25});
      continue;
    }
    const double corners[4][3] = {{x0, top - box, 0}, {x1, top - box, 0}, {x1, top, 0}, {x0, top, 0}};
    vtkNew<vtkPolyDataMapper2D> m;
    m->SetInputData(quad(corners));
    vtkNew<vtkActor2D> a;
    a->SetMapper(m);
    a->GetProperty()->SetColor(colours[k].r / 255.0, colours[k].g / 255.0, colours[k].b / 255.0);
    impl_->renderer->AddActor2D(a);
    add_text(labels[k], x + box + gap, static_cast<int>(top - box), font, {25, 25, 25});
  }
}

void PlaneView::add_arrows(const PlaneGrid& g, const std::vector<double>& vx, const std::vector<double>& vz, double m_per_unit,
                           Rgb colour) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> vec;
  vec->SetName("v");
  vec->SetNumberOfComponents(3);
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = static_cast<std::size_t>(k) * g.nx + i;
      if (!(std::hypot(vx[c], vz[c]) > 0)) continue;
      pts->InsertNextPoint(g.x0 + (i + 0.5) * g.dx, -0.05, g.z0 + (k + 0.5) * g.dz);
      const double t[3] = {vx[c], 0, vz[c]};
      vec->InsertNextTuple(t);
    }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->GetPointData()->SetVectors(vec);
  vtkNew<vtkArrowSource> arrow;
  arrow->SetTipResolution(8);
  arrow->SetShaftResolution(8);
  arrow->SetShaftRadius(0.04);
  arrow->SetTipRadius(0.12);
  arrow->SetTipLength(0.3);
  arrow->SetArrowOriginToCenter();  // each arrow centred on its cell: one by a wall stays inside the box
  vtkNew<vtkGlyph3D> glyph;
  glyph->SetInputData(pd);
  glyph->SetSourceConnection(arrow->GetOutputPort());
  glyph->SetVectorModeToUseVector();
  glyph->SetScaleModeToScaleByVector();
  glyph->SetScaleFactor(m_per_unit);
  glyph->OrientOn();
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputConnection(glyph->GetOutputPort());
  m->ScalarVisibilityOff();
  vtkNew<vtkActor> a;
  a->SetMapper(m);
  set_colour(a->GetProperty(), colour);
  a->GetProperty()->LightingOff();
  impl_->renderer->AddActor(a);
}

int PlaneView::add_text(const std::string& text, int x, int y, int size, Rgb colour, int align, std::optional<Rgb> background) {
  auto t = vtkSmartPointer<vtkTextActor>::New();
  t->SetInput(text.c_str());
  t->SetDisplayPosition(x, y);
  vtkTextProperty* p = t->GetTextProperty();
  set_font(p, size, colour.r / 255.0, colour.g / 255.0, colour.b / 255.0);
  p->SetJustification(align == 0 ? VTK_TEXT_LEFT : align == 1 ? VTK_TEXT_CENTERED : VTK_TEXT_RIGHT);
  if (background) {
    p->SetBackgroundColor(background->r / 255.0, background->g / 255.0, background->b / 255.0);
    p->SetBackgroundOpacity(1.0);
  }
  impl_->renderer->AddActor2D(t);
  impl_->texts.push_back(t);
  impl_->estimated.push_back(estimated_box(text, x, y, size, align));
  return static_cast<int>(impl_->texts.size()) - 1;
}

void PlaneView::set_text(int i, const std::string& text) { impl_->texts.at(i)->SetInput(text.c_str()); }

PixelRect PlaneView::estimated_box(const std::string& text, int x, int y, int size, int align) {
  size = std::max(size, kSmallestFontPx);
  int longest = 0, chars = 0, lines = 1;
  for (unsigned char c : text) {
    if (c == '\n') ++lines, chars = 0;
    else if ((c & 0xC0) != 0x80) longest = std::max(longest, ++chars);  // UTF-8: count the first bytes
  }
  const int w = static_cast<int>(0.62 * size * longest) + 4, h = static_cast<int>(1.2 * size * lines);
  const int left = align == 0 ? x : align == 1 ? x - w / 2 : x - w;
  return {left, y - 2, left + w, y + h};
}

int PlaneView::text_width_px(const std::string& text, int size_px) {
  vtkNew<vtkTextProperty> p;
  set_font(p, size_px, 0, 0, 0);
  int bbox[4] = {0, 0, 0, 0};
  vtkTextRenderer* r = vtkTextRenderer::GetInstance();
  if (r && r->GetBoundingBox(p, text, bbox, 72)) return bbox[1] - bbox[0] + 1;  // 72: the windows' DPI
  const PixelRect e = estimated_box(text, 0, 0, size_px, 0);
  return e.right - e.left;
}

PlaneView::FittedTitle PlaneView::fitted_title(const std::string& title, int left_px, int W, int size_px) {
  FittedTitle t{title, 1};
  auto fits = [&](const std::string& line) { return left_px + text_width_px(line, size_px) <= W - 10; };
  if (fits(title)) return t;
  // After the first ": " or the first "; ", whichever gives the narrower longer line (both lines
  // fitting), else after the last space that leaves a first line that fits.
  std::size_t best = std::string::npos;
  int best_px = 1 << 30;
  for (const char* mark : {": ", "; "})
    if (const auto at = title.find(mark); at != std::string::npos && fits(title.substr(0, at + 1)) && fits(title.substr(at + 2))) {
      const int px = std::max(text_width_px(title.substr(0, at + 1), size_px), text_width_px(title.substr(at + 2), size_px));
      if (px < best_px) best = at, best_px = px;
    }
  if (best != std::string::npos) {
    t.text.replace(best + 1, 1, "\n"), t.lines = 2;
    return t;
  }
  for (auto at = title.rfind(' '); at != std::string::npos && at > 0; at = title.rfind(' ', at - 1))
    if (fits(title.substr(0, at))) {
      t.text[at] = '\n', t.lines = 2;
      return t;
    }
  return t;
}

bool PlaneView::clear_of_text(const PixelRect& r) const {
  return std::none_of(impl_->estimated.begin(), impl_->estimated.end(), [&](const PixelRect& q) {
    return r.left < q.right && q.left < r.right && r.bottom < q.top && q.bottom < r.top;
  });
}

std::vector<PixelRect> PlaneView::text_boxes() {
  std::vector<PixelRect> boxes;
  for (auto& t : impl_->texts) {
    double b[4];  // x min, x max, y min, y max
    t->GetBoundingBox(impl_->renderer, b);  // about the text's anchor
    const double* at = t->GetPosition();
    boxes.push_back({static_cast<int>(at[0] + b[0]), static_cast<int>(at[1] + b[2]), static_cast<int>(at[0] + b[1]),
                     static_cast<int>(at[1] + b[3])});
  }
  return boxes;
}

void PlaneView::add_band_bar(const std::vector<Rgb>& bands, const std::vector<std::string>& edges, const std::string& title,
                             PixelRect where, int font_px) {
  const int n = static_cast<int>(bands.size());
  if (n == 0) return;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  const double h = double(where.top - where.bottom) / n;
  for (int b = 0; b < n; ++b) {
    const double y0 = where.bottom + b * h, y1 = y0 + h;
    const vtkIdType first = pts->GetNumberOfPoints();
    pts->InsertNextPoint(where.left, y0, 0);
    pts->InsertNextPoint(where.right, y0, 0);
    pts->InsertNextPoint(where.right, y1, 0);
    pts->InsertNextPoint(where.left, y1, 0);
    const vtkIdType ids[4] = {first, first + 1, first + 2, first + 3};
    cells->InsertNextCell(4, ids);
    const unsigned char c[3] = {bands[b].r, bands[b].g, bands[b].b};
    colours->InsertNextTypedTuple(c);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  pd->GetCellData()->SetScalars(colours);
  vtkNew<vtkPolyDataMapper2D> m;
  m->SetInputData(pd);
  m->SetColorModeToDirectScalars();
  m->SetScalarModeToUseCellData();
  vtkNew<vtkActor2D> a;
  a->SetMapper(m);
  impl_->renderer->AddActor2D(a);
  const Rgb ink{25, 25, 25};
  for (int e = 0; e < static_cast<int>(edges.size()); ++e)
    add_text(edges[e], where.right + 8, static_cast<int>(where.bottom + e * h) - font_px / 2, font_px, ink, 0);
  add_text(title, where.left, where.top + font_px, font_px + 2, ink, 0);
}

void PlaneView::add_colour_bar(ColourMap map, double lo, double hi, const std::string& title, PixelRect where, bool clipped,
                               bool log) {
  auto lut = vtkSmartPointer<vtkLookupTable>::Take(new_lookup_table(map, lo, hi, log));
  impl_->luts.push_back(lut);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle(title.c_str());
  // Ticks at round values (1, 2 or 5 x 10^n steps, about five), not at fifths of the range.
  vtkNew<vtkDoubleArray> ticks;
  if (log) {
    const bool decades = std::log10(hi / lo) > 2.01;
    for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); ++e)
      for (double m : {1.0, 2.0, 5.0})
        if (const double v = m * std::pow(10.0, e); (m == 1 || !decades) && v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9))
          ticks->InsertNextValue(v);
  } else {
    const double raw = (hi - lo) / 5, step = one_two_five_at_least(raw > 0 ? raw : 1.0);
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) ticks->InsertNextValue(v + 0.0);
  }
  bar->SetUseCustomLabels(true);
  bar->SetCustomLabels(ticks);
  bar->SetLabelFormat("%-.3g");  // 0.05, not 0.0500
  bar->UnconstrainedFontSizeOn();
  bar->SetBarRatio(0.25);
  bar->SetVerticalTitleSeparation(std::max(6, height_ / 40));
  bar->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  bar->GetPositionCoordinate()->SetValue(where.left, where.bottom);
  bar->GetPosition2Coordinate()->SetCoordinateSystemToDisplay();
  bar->GetPosition2Coordinate()->SetValue(where.right - where.left, where.top - where.bottom);
  for (vtkTextProperty* p : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()})
    set_font(p, std::max(12, height_ / 45), 0.1, 0.1, 0.1);
  impl_->renderer->AddActor2D(bar);
  if (clipped) {  // values beyond the range drawn in its end colours
    char b[64];
    if (map == ColourMap::Diverging && lo == -hi) std::snprintf(b, sizeof b, "end colours:\n|value| ≥ %.3g", hi);
    else if (log) std::snprintf(b, sizeof b, "end colours:\n≤ %.3g, ≥ %.3g", lo, hi);
    else std::snprintf(b, sizeof b, "top colour:\n≥ %.3g", hi);
    const int fs = std::max(kSmallestFontPx, height_ / 55), label = std::max(12, height_ / 45);
    add_text(b, where.left, where.bottom - label / 2 - 6 - static_cast<int>(2.4 * fs), fs, {20, 20, 20});  // two lines under the "lo" label
  }
}

void PlaneView::add_axes(WorldRect w, const std::string& x_title, const std::string& z_title) {
  // Labels every fifth (or tenth) of the box: round numbers of mm for the usual sizes.
  add_axes(w, w.x0 * 1e3, w.x1 * 1e3, w.z0 * 1e3, w.z1 * 1e3, x_title, z_title, 6, 6);
}

void PlaneView::add_polyline(const std::vector<double>& x, const std::vector<double>& z, Rgb colour, double width_px) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(static_cast<vtkIdType>(x.size()));
  for (std::size_t k = 0; k < x.size(); ++k) line->InsertCellPoint(pts->InsertNextPoint(x[k], -0.15, z[k]));
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(line);
  impl_->renderer->AddActor(flat_actor(pd, colour, width_px));
}

namespace {
double layer_depth(int layer) { return layer == 0 ? 0.02 : -0.16 - 0.001 * (layer - 1); }  // polylines lie at -0.15
}  // namespace

void PlaneView::add_filled_rectangle(WorldRect r, Rgb colour, int layer) {
  const double y = layer_depth(layer);
  const double corners[4][3] = {{r.x0, y, r.z0}, {r.x1, y, r.z0}, {r.x1, y, r.z1}, {r.x0, y, r.z1}};
  impl_->renderer->AddActor(flat_actor(quad(corners), colour, 1.0));
}

void PlaneView::add_filled_polygon(const std::vector<double>& x, const std::vector<double>& z, Rgb colour, int layer) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cell;
  cell->InsertNextCell(static_cast<vtkIdType>(x.size()));
  for (std::size_t k = 0; k < x.size(); ++k) cell->InsertCellPoint(pts->InsertNextPoint(x[k], layer_depth(layer), z[k]));
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(cell);
  impl_->renderer->AddActor(flat_actor(pd, colour, 1.0));
}

namespace {
vtkSmartPointer<vtkPolyData> node_surface(const PlaneGrid& g, const std::vector<double>& values, double y) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> v;
  v->SetName("value");
  vtkNew<vtkCellArray> quads;
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) {
      pts->InsertNextPoint(g.x0 + i * g.dx, y, g.z0 + k * g.dz);
      v->InsertNextValue(values[static_cast<std::size_t>(k) * g.nx + i]);
    }
  for (int k = 0; k + 1 < g.nz; ++k)
    for (int i = 0; i + 1 < g.nx; ++i) {
      const vtkIdType a = k * g.nx + i;
      const vtkIdType ids[4] = {a, a + 1, a + 1 + g.nx, a + g.nx};
      quads->InsertNextCell(4, ids);
    }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(quads);
  pd->GetPointData()->SetScalars(v);
  return pd;
}
}  // namespace

void PlaneView::add_filled_contours(const PlaneGrid& g, const std::vector<double>& values, const std::vector<double>& levels,
                                    ColourMap map) {
  auto surface = node_surface(g, values, 0.04);
  vtkNew<vtkBandedPolyDataContourFilter> bands;
  bands->SetInputData(surface);
  bands->SetNumberOfContours(static_cast<int>(levels.size()));
  for (std::size_t k = 0; k < levels.size(); ++k) bands->SetValue(static_cast<int>(k), levels[k]);
  // By index, not value: a band's value is one of its edges, which a table over the value's range
  // puts in the wrong bin wherever the levels are unevenly spaced (1-2-5 steps on a log scale).
  bands->SetScalarModeToIndex();
  bands->ClippingOn();
  // Each band takes the colour of its middle: the map sampled at the band centres.
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  const int n = static_cast<int>(levels.size()) - 1;
  lut->SetNumberOfTableValues(std::max(1, n));
  for (int b = 0; b < n; ++b) {
    const Rgb c = map_colour(map, (b + 0.5) / n);
    lut->SetTableValue(b, c.r / 255.0, c.g / 255.0, c.b / 255.0, 1.0);
  }
  // The band between levels b and b + 1 has index b, or b + 1 where some value lies below the first
  // level (the filter then counts the band below it, which clipping drops): entry b either way.
  double lowest = levels.front();
  for (double v : values)
    if (std::isfinite(v)) lowest = std::min(lowest, v);
  const double first = lowest < levels.front() ? 1 : 0;
  lut->SetTableRange(first - 0.5, first + n - 0.5);
  lut->Build();
  impl_->luts.push_back(lut);
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputConnection(bands->GetOutputPort());
  m->SetLookupTable(lut);
  m->UseLookupTableScalarRangeOn();
  m->SetScalarModeToUseCellData();
  vtkNew<vtkActor> a;
  a->SetMapper(m);
  a->GetProperty()->LightingOff();
  impl_->renderer->AddActor(a);
}

void PlaneView::add_iso_lines(const PlaneGrid& g, const std::vector<double>& values, const std::vector<double>& levels,
                              const std::vector<std::string>& labels, Rgb colour, int font_px, const std::vector<char>& hidden) {
  if (!hidden.empty() && hidden.size() != static_cast<std::size_t>(g.nx) * g.nz)
    throw std::invalid_argument("add_iso_lines: the hidden mask is not one value per node");
  auto hidden_at = [&](const double* p) {
    if (hidden.empty()) return false;
    const int i = std::clamp(static_cast<int>(std::lround((p[0] - g.x0) / g.dx)), 0, g.nx - 1),
              k = std::clamp(static_cast<int>(std::lround((p[2] - g.z0) / g.dz)), 0, g.nz - 1);
    return hidden[static_cast<std::size_t>(k) * g.nx + i] != 0;
  };
  auto surface = node_surface(g, values, -0.12);
  const double mx = g.x0 + 0.5 * (g.nx - 1) * g.dx, mz = g.z0 + 0.5 * (g.nz - 1) * g.dz;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    vtkNew<vtkContourFilter> iso;
    iso->SetInputData(surface);
    iso->SetValue(0, levels[l]);
    iso->Update();
    vtkPolyData* lines = iso->GetOutput();
    if (lines->GetNumberOfPoints() == 0) continue;
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(lines);
    copy->GetPointData()->SetScalars(nullptr);
    if (!hidden.empty()) {  // the segments kept: both ends outside the hidden nodes' cells
      vtkNew<vtkCellArray> kept;
      vtkNew<vtkIdList> ids;
      double a[3], b[3];
      for (vtkIdType c = 0; c < copy->GetNumberOfCells(); ++c) {
        copy->GetCellPoints(c, ids);
        for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k) {
          copy->GetPoint(ids->GetId(k), a), copy->GetPoint(ids->GetId(k + 1), b);
          if (hidden_at(a) || hidden_at(b)) continue;
          const vtkIdType segment[2] = {ids->GetId(k), ids->GetId(k + 1)};
          kept->InsertNextCell(2, segment);
        }
      }
      copy->SetLines(kept);
      if (kept->GetNumberOfCells() == 0) continue;
    }
    impl_->renderer->AddActor(flat_actor(copy, colour, 1.5));
    if (l >= labels.size()) continue;
    // The line's points nearest the middle first; the first whose label is clear of the others.
    std::vector<std::pair<double, std::array<double, 2>>> along;
    double p[3];
    for (vtkIdType k = 0; k < copy->GetNumberOfPoints(); ++k) {
      copy->GetPoint(k, p);
      if (hidden_at(p)) continue;
      along.push_back({(p[0] - mx) * (p[0] - mx) + (p[2] - mz) * (p[2] - mz), {p[0], p[2]}});
    }
    std::sort(along.begin(), along.end(), [](const auto& u, const auto& v) { return u.first < v.first; });
    for (const auto& [d2, at] : along) {
      const int x = static_cast<int>(px_x(at[0])), y = static_cast<int>(px_y(at[1])) - font_px / 2;
      const PixelRect box = estimated_box(labels[l], x, y, font_px, 1);
      if (box.left < plot_.left || box.right > plot_.right || box.bottom < plot_.bottom || box.top > plot_.top ||
          !clear_of_text(box))
        continue;
      add_text(labels[l], x, y, font_px, colour, 1, Rgb{255, 255, 255});
      break;
    }
  }
}

void PlaneView::add_image(WorldRect r, const Image& img) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(img.width, img.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(data->GetScalarPointer(), img.rgb.data(), img.rgb.size());
  vtkNew<vtkTexture> tex;
  tex->SetInputData(data);
  tex->InterpolateOn();
  vtkNew<vtkPlaneSource> plane;  // in the (x, z) plane, image rows bottom-up along z
  plane->SetOrigin(r.x0, 0.03, r.z0);
  plane->SetPoint1(r.x1, 0.03, r.z0);
  plane->SetPoint2(r.x0, 0.03, r.z1);
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> a;
  a->SetMapper(m);
  a->SetTexture(tex);
  a->GetProperty()->LightingOff();
  impl_->renderer->AddActor(a);
}

namespace {
constexpr int kTick = 5;  // vtkAxisActor2D's tick length, px
}  // namespace

PixelRect PlaneView::x_title_box(WorldRect w, const std::string& x_title) const {
  const int font = std::max(kSmallestFontPx, height_ / 45);
  const int x = static_cast<int>(px_x(0.5 * (w.x0 + w.x1))), y = static_cast<int>(px_y(w.z0)) - kTick - 2 * font - 14;
  const int width = text_width_px(x_title, font);
  return {x - width / 2, y, x + width / 2, y + static_cast<int>(1.2 * font)};
}

void PlaneView::add_axes(WorldRect w, double x_lo, double x_hi, double z_lo, double z_hi, const std::string& x_title,
                         const std::string& z_title, int x_labels, int z_labels) {
  const int font = std::max(kSmallestFontPx, height_ / 45);
  // The line and its ticks only: VTK 9.1's axis sizes its labels to the window (~1.5 x the pictures'
  // text at 1280 x 720), so the labels and title are this view's own text, in its size and boxes.
  auto axis = [&](double x0, double y0, double x1, double y1, double lo, double hi, int labels) {
    vtkNew<vtkAxisActor2D> a;
    a->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    a->GetPositionCoordinate()->SetValue(x0, y0);
    a->GetPosition2Coordinate()->SetCoordinateSystemToDisplay();
    a->GetPosition2Coordinate()->SetValue(x1, y1);
    a->SetRange(lo, hi);
    a->SetNumberOfLabels(std::max(labels, 2));
    a->AdjustLabelsOff();  // "nice" labels would be placed on an axis that keeps its data range
    a->SetTickVisibility(labels > 0);
    a->SetLabelVisibility(false);
    a->SetTitleVisibility(false);
    a->SetTickLength(kTick);
    a->GetProperty()->SetColor(0.1, 0.1, 0.1);
    impl_->renderer->AddActor2D(a);
  };
  // vtkAxisActor2D puts its ticks on the right of the direction point1 -> point2.
  axis(px_x(w.x0), px_y(w.z0), px_x(w.x1), px_y(w.z0), x_lo, x_hi, x_labels);
  axis(px_x(w.x0), px_y(w.z1), px_x(w.x0), px_y(w.z0), z_hi, z_lo, z_labels);
  auto label = [](double v, double lo, double hi) {
    if (std::fabs(v) < 1e-9 * std::fabs(hi - lo)) v = 0;  // lo + k step can miss zero by a rounding
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return std::string(b);
  };
  const Rgb ink{25, 25, 25};
  const int x_axis = static_cast<int>(px_y(w.z0)), z_axis = static_cast<int>(px_x(w.x0));
  for (int k = 0; k < x_labels && x_labels > 1; ++k) {
    const double u = double(k) / (x_labels - 1);
    add_text(label(x_lo + u * (x_hi - x_lo), x_lo, x_hi), static_cast<int>(px_x(w.x0 + u * (w.x1 - w.x0))),
             x_axis - kTick - 4 - font, font, ink, 1);
  }
  for (int k = 0; k < z_labels && z_labels > 1; ++k) {
    const double u = double(k) / (z_labels - 1);
    add_text(label(z_lo + u * (z_hi - z_lo), z_lo, z_hi), z_axis - kTick - 6,
             static_cast<int>(px_y(w.z0 + u * (w.z1 - w.z0))) - font / 2, font, ink, 2);
  }
  if (!x_title.empty()) add_text(x_title, static_cast<int>(px_x(0.5 * (w.x0 + w.x1))), x_title_box(w, x_title).bottom, font, ink, 1);
  // The vertical axis's title above it: beside it, it would leave the picture.
  if (!z_title.empty()) add_text(z_title, z_axis - 10, static_cast<int>(px_y(w.z1)) + 10, font, ink, 1);
}

void PlaneView::add_scale_bar(double length_m, const std::string& label) {
  const double x0 = plot_.left + 10, y0 = plot_.bottom - height_ / 30.0;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(x0, y0, 0);
  pts->InsertNextPoint(x0 + length_m * scale_, y0, 0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType seg[2] = {0, 1};
  lines->InsertNextCell(2, seg);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  vtkNew<vtkPolyDataMapper2D> m;
  m->SetInputData(pd);
  vtkNew<vtkActor2D> a;
  a->SetMapper(m);
  a->GetProperty()->SetColor(0.1, 0.1, 0.1);
  a->GetProperty()->SetLineWidth(std::max(2.0f, height_ / 240.0f));
  impl_->renderer->AddActor2D(a);
  add_text(label, static_cast<int>(x0 + length_m * scale_ + 8), static_cast<int>(y0 - height_ / 90.0), std::max(10, height_ / 45),
           {25, 25, 25});
}

Image PlaneView::render() {
  vtkGenericOpenGLRenderWindow* w = impl_->ctx->window();
  w->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(w);
  grab->ShouldRerenderOff();  // or it renders every frame twice
  grab->ReadFrontBufferOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  vtkImageData* d = grab->GetOutput();
  Image img;
  img.width = d->GetDimensions()[0];
  img.height = d->GetDimensions()[1];
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  std::memcpy(img.rgb.data(), d->GetScalarPointer(), img.rgb.size());
  const std::vector<PixelRect> boxes = text_boxes();
  for (std::size_t k = 0; k < boxes.size(); ++k)
    img.texts.push_back({boxes[k].left, boxes[k].bottom, boxes[k].right, boxes[k].top, impl_->texts[k]->GetInput()});
  return img;
}

}  // namespace rheomap::render
