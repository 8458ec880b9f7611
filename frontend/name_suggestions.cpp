#include "frontend/name_suggestions.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace safemotion {
namespace {

std::string lower_case(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t m = a.size(), n = b.size();
  std::vector<std::vector<std::size_t>> d(m + 1, std::vector<std::size_t>(n + 1));
  for (std::size_t i = 0; i <= m; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= n; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= m; ++i) {
    for (std::size_t j = 1; j <= n; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[m][n];
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string w = lower_case(word);
  const std::size_t threshold = w.size() <= 3 ? 1 : 2;
  std::string best;
  std::size_t best_distance = threshold + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(w, lower_case(c));
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::vector<std::string> nearest_names(const std::string& word,
                                       const std::vector<std::string>& candidates,
                                       std::size_t count) {
  const std::string w = lower_case(word);
  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (const std::string& c : candidates) ranked.emplace_back(edit_distance(w, lower_case(c)), c);
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> out;
  for (std::size_t i = 0; i < ranked.size() && i < count; ++i) out.push_back(ranked[i].second);
  return out;
}

std::string nearest_names_text(const std::string& wanted, const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : nearest_names(wanted, names, 5)) out += (out.empty() ? "" : ", ") + n;
  return out + " (" + std::to_string(names.size()) + " in all)";
}

}  // namespace safemotion
