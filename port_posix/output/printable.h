// Untrusted text (file tokens, paths, names a peer sent) made safe to quote
// in a one-line message: control bytes, backslashes and non-ASCII bytes are
// escaped as \xNN, and the result is cut at max_chars with the full size
// said, so a terminal never receives escape sequences and a 3 MB token does
// not become a 3 MB message.
#pragma once

#include <cstdio>
#include <string>

namespace safepath::posix {

inline std::string printable(const std::string& text, std::size_t max_chars) {
  std::string out;
  std::size_t i = 0;
  for (; i < text.size() && out.size() < max_chars; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7F && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
  }
  if (i < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

// A cell as "X,Y" and a map size as "WxH", for messages.
inline std::string cell_text(int x, int y) { return std::to_string(x) + "," + std::to_string(y); }

// "10 s", "2.5 s".
inline std::string format_seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

}  // namespace safepath::posix
