// A first look at a URDF's XML before urdfdom parses it, for what would overwhelm urdfdom rather
// than be refused by it: TinyXML parses nested elements recursively (200,000 of them overflow
// the stack: a crash after seconds, not a message), and a file of a hundred thousand links
// takes seconds and most of a gigabyte to parse (docs/LIMITS.md).
#pragma once

#include <cstddef>
#include <string>

namespace safemotion {

inline constexpr std::size_t kMaxXmlDepth = 64;      // URDFs nest 5 or 6 deep
inline constexpr std::size_t kMaxUrdfLinks = 10000;  // robots have tens to hundreds
inline constexpr std::size_t kMaxUrdfJoints = 10000;

/// Throws UserError naming PATH when XML nests elements deeper than kMaxXmlDepth or holds more
/// than kMaxUrdfLinks <link> or kMaxUrdfJoints <joint> elements. Anything else malformed is left
/// for urdfdom to refuse.
void check_xml_shape(const std::string& xml, const std::string& path);

}  // namespace safemotion
