#pragma once
// Text for SVG (XML) element content and attribute values.
#include <string>

namespace ocmb::io {

inline std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace ocmb::io
