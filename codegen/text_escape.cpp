#include "codegen/text_escape.hpp"

#include <cstdio>

namespace safemotion::codegen {

std::string hex_escaped(const std::string& text, const std::string& also) {
  std::string s;
  for (unsigned char c : text) {
    if (c < 0x20 || c > 0x7e || also.find(static_cast<char>(c)) != std::string::npos) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      s += buf;
    } else {
      s += static_cast<char>(c);
    }
  }
  return s;
}

std::string comment_text(const std::string& text) { return hex_escaped(text, "\\?*"); }

}  // namespace safemotion::codegen
