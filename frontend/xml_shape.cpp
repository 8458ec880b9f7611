#include "frontend/xml_shape.hpp"

#include "frontend/errors.hpp"

namespace safemotion {
namespace {

bool starts_with(const std::string& s, std::size_t at, const char* prefix) {
  return s.compare(at, std::char_traits<char>::length(prefix), prefix) == 0;
}

/// Past the end of the markup that starts at AT with OPEN and ends with CLOSE (the end of XML
/// when it never closes: urdfdom refuses that).
std::size_t skip(const std::string& xml, std::size_t at, const char* open, const char* close) {
  const std::size_t end = xml.find(close, at + std::char_traits<char>::length(open));
  return end == std::string::npos ? xml.size() : end + std::char_traits<char>::length(close);
}

/// Past the '>' that ends the tag starting at AT, quoted attribute values skipped (they may hold
/// '>'); SELF_CLOSING tells whether it ended with "/>".
std::size_t tag_end(const std::string& xml, std::size_t at, bool& self_closing) {
  char quote = 0;
  for (std::size_t i = at + 1; i < xml.size(); ++i) {
    const char c = xml[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      self_closing = xml[i - 1] == '/';
      return i + 1;
    }
  }
  self_closing = true;
  return xml.size();
}

/// The element name of the start tag at AT ("<link name=...>": "link").
std::string tag_name(const std::string& xml, std::size_t at) {
  std::size_t end = at + 1;
  while (end < xml.size() && xml[end] != '>' && xml[end] != '/' && xml[end] != ' ' &&
         xml[end] != '\t' && xml[end] != '\n' && xml[end] != '\r')
    ++end;
  return xml.substr(at + 1, end - at - 1);
}

}  // namespace

void check_xml_shape(const std::string& xml, const std::string& path) {
  std::size_t depth = 0, links = 0, joints = 0;
  for (std::size_t at = xml.find('<'); at != std::string::npos; at = xml.find('<', at)) {
    if (starts_with(xml, at, "<!--")) {
      at = skip(xml, at, "<!--", "-->");
    } else if (starts_with(xml, at, "<![CDATA[")) {
      at = skip(xml, at, "<![CDATA[", "]]>");
    } else if (starts_with(xml, at, "<?")) {
      at = skip(xml, at, "<?", "?>");
    } else if (starts_with(xml, at, "<!")) {
      at = skip(xml, at, "<!", ">");
    } else if (starts_with(xml, at, "</")) {
      if (depth > 0) --depth;
      at = skip(xml, at, "</", ">");
    } else {
      const std::string name = tag_name(xml, at);
      bool self_closing = false;
      at = tag_end(xml, at, self_closing);
      if (!self_closing && ++depth > kMaxXmlDepth)
        throw UserError(
            describe(path, "<" + name + ">",
                     "elements nested at most " + std::to_string(kMaxXmlDepth) + " deep",
                     "more than " + std::to_string(kMaxXmlDepth) + " levels", "docs/LIMITS.md"));
      if (name == "link" && ++links > kMaxUrdfLinks)
        throw UserError(describe(path, "robot",
                                 "at most " + std::to_string(kMaxUrdfLinks) + " links", "more",
                                 "docs/LIMITS.md"));
      if (name == "joint" && ++joints > kMaxUrdfJoints)
        throw UserError(describe(path, "robot",
                                 "at most " + std::to_string(kMaxUrdfJoints) + " joints", "more",
                                 "docs/LIMITS.md"));
    }
  }
}

}  // namespace safemotion
