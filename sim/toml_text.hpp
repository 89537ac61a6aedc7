#pragma once
// TOML from untrusted text, parsed one way everywhere (scenes, --set values, sweep files): the
// text is checked to be UTF-8 first (TOML is UTF-8, and toml11 3.7 reads past the end of its buffer
// on a malformed sequence: tests/fuzz/corpus/scene/toml11_bad_utf8*), then parsed; any failure is a
// SceneError naming the source.
#include <string>
#include <toml.hpp>

namespace rheomap {

// Where the text stops being UTF-8: its byte offset, or -1 when it is all valid.
long first_invalid_utf8(const std::string& text);
// Throws SceneError: "SOURCE: not UTF-8 text (byte N, line L)" or "SOURCE: not valid TOML: ...".
toml::value parse_toml_text(const std::string& text, const std::string& source_name);

}  // namespace rheomap
