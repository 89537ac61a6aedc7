#include "render/image.hpp"

#include <unistd.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "render/headless_context.hpp"

namespace rheomap::render {

double Image::non_background_fraction() const {
  if (rgb.empty()) return 0;
  const unsigned char* bg = at(0, 0);
  std::size_t differ = 0;
  for (std::size_t k = 0; k < rgb.size(); k += 3)
    if (std::abs(rgb[k] - bg[0]) + std::abs(rgb[k + 1] - bg[1]) + std::abs(rgb[k + 2] - bg[2]) > 30) ++differ;
  return static_cast<double>(differ) / (rgb.size() / 3);
}

Image tile(const std::vector<Image>& panels, int columns) {
  Image out;
  if (panels.empty()) return out;
  const int w = panels[0].width, h = panels[0].height;
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  out.width = w * columns;
  out.height = h * rows;
  out.rgb.assign(static_cast<std::size_t>(out.width) * out.height * 3, 255);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const int col = static_cast<int>(p) % columns, row = rows - 1 - static_cast<int>(p) / columns;  // first panel top-left
    for (int y = 0; y < h; ++y)
      std::memcpy(&out.rgb[((static_cast<std::size_t>(row) * h + y) * out.width + col * w) * 3], panels[p].at(0, y), w * 3);
  }
  return out;
}

int columns_within(int panel_width_px, int count, int most) {
  return std::max(1, std::min({most, count, kWidestPicturePx / std::max(1, panel_width_px)}));
}

namespace {
std::pair<std::string, std::string>& provenance() {
  static std::pair<std::string, std::string> p;
  return p;
}
}  // namespace

void set_png_provenance(const std::string& software, const std::string& command) { provenance() = {software, command}; }

void write_png(const Image& img, const std::string& path) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(img.width, img.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(data->GetScalarPointer(), img.rgb.data(), img.rgb.size());
  const std::string tmp = path + ".tmp" + std::to_string(::getpid()) + ".png";
  vtkNew<vtkPNGWriter> w;
  w->SetCompressionLevel(1);  // the default level costs more than rendering
  w->SetInputData(data);
  if (!provenance().first.empty()) w->AddText("Software", provenance().first.c_str());
  if (!provenance().second.empty()) w->AddText("Comment", provenance().second.c_str());
  w->SetFileName(tmp.c_str());
  w->Write();
  if (w->GetErrorCode() != 0) throw RenderError(path + ": cannot write the PNG");
  std::filesystem::rename(tmp, path);
}

Image read_png(const std::string& path) {
  vtkNew<vtkPNGReader> r;
  if (!r->CanReadFile(path.c_str())) throw RenderError(path + ": not a PNG");
  r->SetFileName(path.c_str());
  r->Update();
  vtkImageData* d = r->GetOutput();
  Image img;
  img.width = d->GetDimensions()[0];
  img.height = d->GetDimensions()[1];
  const int nc = d->GetNumberOfScalarComponents();
  const auto* p = static_cast<const unsigned char*>(d->GetScalarPointer());
  img.rgb.resize(static_cast<std::size_t>(img.width) * img.height * 3);
  for (std::size_t k = 0; k < img.rgb.size() / 3; ++k)
    for (int c = 0; c < 3; ++c) img.rgb[3 * k + c] = p[k * nc + std::min(c, nc - 1)];
  return img;
}

}  // namespace rheomap::render

namespace rheomap::render {
std::vector<std::pair<std::string, std::string>> read_png_text(const std::string& path) {
  vtkNew<vtkPNGReader> r;
  if (!r->CanReadFile(path.c_str())) throw RenderError(path + ": not a PNG");
  r->SetFileName(path.c_str());
  r->Update();
  std::vector<std::pair<std::string, std::string>> out;
  for (size_t k = 0; k < r->GetNumberOfTextChunks(); ++k) out.emplace_back(r->GetTextKey(static_cast<int>(k)), r->GetTextValue(static_cast<int>(k)));
  return out;
}
}  // namespace rheomap::render
