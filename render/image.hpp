#pragma once
// A rendered picture: RGB, rows bottom-up (as OpenGL reads them).
#include <string>
#include <utility>
#include <vector>

namespace rheomap::render {

// Where a text was drawn: pixels from the bottom left.
struct TextBox {
  int left, bottom, right, top;
  std::string text;
};

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // width * height * 3, row 0 at the bottom
  std::vector<TextBox> texts;      // the texts drawn on it (a PlaneView's), for laying out and checking

  const unsigned char* at(int x, int y_from_bottom) const {
    return &rgb[(static_cast<std::size_t>(y_from_bottom) * width + x) * 3];
  }
  // Fraction of pixels that differ from the corner (background) colour.
  double non_background_fraction() const;
};

// Panels side by side (rows of `columns`), on white; all panels the same size.
Image tile(const std::vector<Image>& panels, int columns);
// How many panels of panel_width_px go side by side (at least one, at most `most` and `count`) in a
// picture no wider than a screen shows at full size: a 2560-px pair fitted to a screen halves its text.
constexpr int kWidestPicturePx = 2000;
int columns_within(int panel_width_px, int count, int most = 3);

// What every PNG written from now on carries in its text chunks: "Software" (the program and its
// version) and "Comment" (the command that drew it). Set once by the program.
void set_png_provenance(const std::string& software, const std::string& command);
void write_png(const Image& img, const std::string& path);  // fast deflate level, atomic rename
Image read_png(const std::string& path);
// A PNG's text chunks (key, value).
std::vector<std::pair<std::string, std::string>> read_png_text(const std::string& path);

}  // namespace rheomap::render
