#pragma once
// Escaping for the text that render/ and report/ put into SVG and HTML.
#include <string>
#include <string_view>

namespace wap::render {

// `s` safe as XML/HTML text and as a double-quoted attribute value.
inline std::string xml_escape(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s)
    switch (c) {
    case '&':
      o += "&amp;";
      break;
    case '<':
      o += "&lt;";
      break;
    case '>':
      o += "&gt;";
      break;
    case '"':
      o += "&quot;";
      break;
    default:
      o += c;
    }
  return o;
}

} // namespace wap::render
