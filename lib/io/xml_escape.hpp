// Text as XML character data or an attribute value (SVG pictures, the
// viewer's HTML page, MJCF models): &, <, > and " as entities, and ' too
// where the caller quotes attributes with it.
#pragma once

#include <string>

namespace eigenhand::io {

inline std::string xml_escape(const std::string& text, bool apostrophe = false) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += apostrophe ? "&apos;" : "'"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace eigenhand::io
