// Names a user probably meant, for messages about a misspelt key, link or joint.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace safemotion {

/// Optimal string alignment distance (edits: insert, delete, substitute, swap neighbours).
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The nearest candidate within a small edit distance (case ignored), or "".
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates);

/// Up to COUNT candidates nearest to WORD (case ignored), nearest first, ties in name order.
std::vector<std::string> nearest_names(const std::string& word,
                                       const std::vector<std::string>& candidates,
                                       std::size_t count);

/// The five names nearest to WANTED, comma-separated, and how many there are in all: "a, b, c
/// (12 in all)", for a hint after "the nearest links are ".
std::string nearest_names_text(const std::string& wanted, const std::vector<std::string>& names);

}  // namespace safemotion
