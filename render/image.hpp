#pragma once
// A rendered picture: RGB, rows bottom-up (as OpenGL reads them).
#include <string>
#include <vector>

namespace rheomap::render {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // width * height * 3, row 0 at the bottom

  const unsigned char* at(int x, int y_from_bottom) const {
    return &rgb[(static_cast<std::size_t>(y_from_bottom) * width + x) * 3];
  }
  // Fraction of pixels that differ from the corner (background) colour.
  double non_background_fraction() const;
};

// Panels side by side (rows of `columns`), on white; all panels the same size.
Image tile(const std::vector<Image>& panels, int columns);

void write_png(const Image& img, const std::string& path);  // fast deflate level, atomic rename
Image read_png(const std::string& path);

}  // namespace rheomap::render
