// Setting one key of a problem document before it is parsed (`safeplan sweep --set KEY=...`), so
// that any key of the problem file (problem_file.hpp) can be varied without a list of them here.
//
// KEY is a dotted path of mapping keys and sequence indices (from 0): boundary.end.x,
// duration.1, limits.all.velocity. Mapping keys missing on the way are added, so a sweep may set
// what the file leaves at its default. VALUE is read as YAML, so 0.05 is the number it would be
// in the file. Whether the key exists and the value fits it is the parser's business: an unknown
// key or a bad value fails in parse_problem exactly as if it were written in the file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace safemotion {

struct KeyOverride {
  std::string key;     // boundary.end.x
  std::string value;   // 0.05
  std::string origin;  // where it comes from, for messages: --set boundary.end.x=0.02:0.1:0.01
};

/// Sets O in DOC (the document's top mapping; DOC is changed in place: clone it first to keep
/// it). Throws UserError naming o.origin when the path cannot be followed: an empty component,
/// a scalar on the way, a sequence index that is not one or is out of range, a value that is
/// not YAML.
void apply_key_override(YAML::Node& doc, const KeyOverride& o);

}  // namespace safemotion
