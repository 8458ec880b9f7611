// Where the YAML documents of a text start, found without yaml-cpp 0.7's LoadAll, which never
// returns on a ',' at a document's top level (", a: 1", "[a], b"): each document ends without
// reading it, and the next begins at it again, for ever (found by fuzzing, issue 17).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace safemotion {

struct DocumentStarts {
  std::vector<YAML::Mark> marks;  // one per document, in order
  /// The last document started where the one before it did: the parser cannot read past that
  /// mark (marks.back()), and the documents were not counted further.
  bool stuck = false;
};

/// The documents of TEXT. Throws what yaml-cpp throws on malformed YAML (YAML::ParserException).
DocumentStarts document_starts(const std::string& text);

}  // namespace safemotion
