// html.hpp: escaping text for HTML (and for Pango markup, which shares the rules): the index
// and the report both write pages.
#pragma once

#include <string>

namespace magpend {

// &, <, > and " as entities.
inline std::string HtmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace magpend
