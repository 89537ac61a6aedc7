#include "maps/report/html.hpp"

#include <fstream>
#include <sstream>

namespace rheomap::html {

std::string escape(std::string_view text) {
  std::string out;
  for (char c : text) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  return out;
}

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
  }
  if (const std::size_t left = bytes.size() - i; left > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (left == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += left == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string data_uri(const std::filesystem::path& file, std::string_view mime) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return "data:" + std::string(mime) + ";base64," + base64(bytes.str());
}

std::string page(const std::string& title, const std::string& body, const std::string& made_by) {
  return "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(title) +
         "</title>\n<style>\n"
         "body { font-family: 'DejaVu Sans', sans-serif; margin: 2em auto; max-width: 1340px; color: #1a1a1a; }\n"
         "h1 { font-size: 1.6em; } h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }\n"
         "table { border-collapse: collapse; } td, th { padding: 0.2em 0.7em; border: 1px solid #ddd; text-align: left; }\n"
         "th { background: #f2f2f2; } figure { margin: 1em 0; } figcaption { color: #444; font-size: 0.95em; }\n"
         "img, video { max-width: 100%; border: 1px solid #ddd; }\n"
         "table.map td { width: 5.2em; height: 2.6em; text-align: center; border: 1px solid #fff; color: #fff; }\n"
         "table.map td a { color: inherit; text-decoration: none; display: block; }\n"
         "table.map td.pale { color: #222; } table.map th { background: none; border: none; text-align: center; }\n"
         ".foot { color: #666; font-size: 0.85em; margin-top: 3em; } .file { color: #888; font-size: 0.85em; }\n"
         "body { padding: 0 1.5em; }\n"
         "</style>\n</head>\n<body>\n" +
         "<p id=\"broken\" style=\"display:none; color:#b00; font-weight:bold\"></p>\n" + body + "\n<p class=\"foot\">" +
         escape(made_by) +
         "</p>\n<script>\n"
         "// Says so on the page when a picture or the movie cannot be shown (and marks the body for checks).\n"
         "window.addEventListener('load', () => {\n"
         "  const bad = [...document.images].filter(i => !(i.naturalWidth > 0)).length +\n"
         "              [...document.querySelectorAll('video')].filter(v => v.error).length;\n"
         "  document.body.dataset.media = bad ? 'broken' : 'ok';\n"
         "  if (bad) { const p = document.getElementById('broken'); p.textContent = bad + ' picture(s) or movie could not be shown.'; p.style.display = 'block'; }\n"
         "});\n</script>\n</body>\n</html>\n";
}

}  // namespace rheomap::html
