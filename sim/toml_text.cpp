#include "sim/toml_text.hpp"

#include <algorithm>
#include <sstream>

#include "sim/scene.hpp"

namespace rheomap {

long first_invalid_utf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    std::size_t len = 0;
    unsigned cp = 0;
    if (c < 0x80) len = 1, cp = c;
    else if ((c & 0xE0) == 0xC0) len = 2, cp = c & 0x1F;
    else if ((c & 0xF0) == 0xE0) len = 3, cp = c & 0x0F;
    else if ((c & 0xF8) == 0xF0) len = 4, cp = c & 0x07;
    else return static_cast<long>(i);
    if (i + len > n) return static_cast<long>(i);
    for (std::size_t k = 1; k < len; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return static_cast<long>(i);
      cp = cp << 6 | (s[i + k] & 0x3F);
    }
    // Overlong forms, surrogates and code points beyond Unicode are not UTF-8 either.
    static constexpr unsigned kLeast[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kLeast[len] || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) return static_cast<long>(i);
    i += len;
  }
  return -1;
}

toml::value parse_toml_text(const std::string& text, const std::string& source_name) {
  if (const long at = first_invalid_utf8(text); at >= 0) {
    const long line = 1 + std::count(text.begin(), text.begin() + at, '\n');
    throw SceneError(source_name + ": not UTF-8 text (byte " + std::to_string(at) + ", line " + std::to_string(line) +
                     "): TOML files are UTF-8");
  }
  try {
    std::istringstream in(text);
    return toml::parse(in, source_name);
  } catch (const toml::exception& e) {
    throw SceneError(source_name + ": not valid TOML:\n" + e.what());
  } catch (const std::exception& e) {
    throw SceneError(source_name + ": not valid TOML: " + e.what());
  }
}

}  // namespace rheomap
