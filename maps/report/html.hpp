#pragma once
// The pieces of a report page: text escaped for HTML, files inlined as data URIs (so that the page
// is one file, readable offline), and the page around a body with its style and provenance.
#include <filesystem>
#include <string>
#include <string_view>

namespace rheomap::html {

std::string escape(std::string_view text);
std::string base64(std::string_view bytes);
// The file as data:<mime>;base64,...; empty when it cannot be read.
std::string data_uri(const std::filesystem::path& file, std::string_view mime);
// A whole page: <!doctype html> ... title, the style, the body, and at its foot what made it.
std::string page(const std::string& title, const std::string& body, const std::string& made_by);

}  // namespace rheomap::html
