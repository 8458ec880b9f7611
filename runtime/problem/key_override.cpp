#include "runtime/problem/key_override.hpp"

#include <vector>

#include "frontend/errors.hpp"

namespace safemotion {
namespace {

std::vector<std::string> components(const std::string& key) {
  std::vector<std::string> parts(1);
  for (char c : key) {
    if (c == '.')
      parts.emplace_back();
    else
      parts.back() += c;
  }
  return parts;
}

[[noreturn]] void fail(const KeyOverride& o, const std::string& expected, const std::string& got,
                       const std::string& hint = "") {
  throw UserError(describe("command line", o.origin, expected, got, hint));
}

// PART as an index into SEQUENCE (at PATH).
std::size_t index_of(const KeyOverride& o, const YAML::Node& sequence, const std::string& part,
                     const std::string& path) {
  std::size_t index = 0;
  bool digits = !part.empty() && part.size() < 10;
  for (char c : part) {
    digits = digits && c >= '0' && c <= '9';
    index = 10 * index + static_cast<std::size_t>(c - '0');
  }
  if (!digits || index >= sequence.size())
    fail(o,
         sequence.size() == 0
             ? "no index after " + path + " (an empty list)"
             : "an index from 0 to " + std::to_string(sequence.size() - 1) + " after " + path,
         "'" + part + "'");
  return index;
}

}  // namespace

void apply_key_override(YAML::Node& doc, const KeyOverride& o) {
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    fail(o, "a YAML value after '='", "'" + o.value + "' (" + e.msg + ")");
  }
  const std::vector<std::string> parts = components(o.key);
  YAML::Node at = doc;
  std::string path = "(document)";
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.empty())
      fail(o, "KEY as dotted names, e.g. boundary.end.x", "'" + o.key + "'",
           "no empty name between dots");
    const bool last = i + 1 == parts.size();
    YAML::Node next;
    if (at.IsSequence()) {
      const std::size_t index = index_of(o, at, part, path);
      if (last) at[index] = value;
      next.reset(at[index]);
    } else if (at.IsMap() || at.IsNull()) {
      if (at.IsNull()) at = YAML::Node(YAML::NodeType::Map);  // "key:" with nothing after it
      if (last)
        at[part] = value;
      else if (!at[part])
        at[part] = YAML::Node(YAML::NodeType::Map);
      next.reset(at[part]);
    } else {
      fail(o, "a mapping or a list at " + path + " to find " + part + " in",
           "the value '" + at.Scalar() + "'");
    }
    path = i == 0 ? part : path + "." + part;
    at.reset(next);
  }
}

}  // namespace safemotion
