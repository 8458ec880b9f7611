#include "frontend/mirror_pairs.hpp"

#include <cctype>
#include <stdexcept>

namespace safemotion {
namespace {

/// NAME with every occurrence of left / right swapped, keeping each occurrence's case pattern
/// (left, Left, LEFT); nothing when neither word occurs.
std::optional<std::string> swap_words(const std::string& name) {
  std::string lower = name;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string out;
  bool found = false;
  for (size_t i = 0; i < name.size();) {
    const bool left = lower.compare(i, 4, "left") == 0, right = lower.compare(i, 5, "right") == 0;
    if (!left && !right) {
      out += name[i++];
      continue;
    }
    found = true;
    const size_t n = left ? 4 : 5;
    const std::string word = left ? "right" : "left";
    const bool upper = std::isupper(static_cast<unsigned char>(name[i])) != 0;
    const bool all_upper = upper && std::isupper(static_cast<unsigned char>(name[i + 1])) != 0;
    for (size_t k = 0; k < word.size(); ++k)
      out += (all_upper || (upper && k == 0))
                 ? static_cast<char>(std::toupper(static_cast<unsigned char>(word[k])))
                 : word[k];
    i += n;
  }
  if (!found) return std::nullopt;
  return out;
}

char other_side(char c) {
  switch (c) {
    case 'l':
      return 'r';
    case 'r':
      return 'l';
    case 'L':
      return 'R';
    case 'R':
      return 'L';
    default:
      return 0;
  }
}

}  // namespace

std::optional<std::string> mirrored_name(const std::string& name) {
  if (std::optional<std::string> w = swap_words(name)) return w;
  const size_t n = name.size();
  if (n >= 3 && name[1] == '_' && other_side(name[0])) return other_side(name[0]) + name.substr(1);
  if (n >= 3 && name[n - 2] == '_' && other_side(name[n - 1]))
    return name.substr(0, n - 1) + other_side(name[n - 1]);
  for (size_t i = 1; i + 2 < n; ++i)
    if (name[i] == '_' && name[i + 2] == '_' && other_side(name[i + 1])) {
      std::string out = name;
      out[i + 1] = other_side(name[i + 1]);
      return out;
    }
  if (n >= 2 && (name[0] == 'L' || name[0] == 'R') &&
      std::isupper(static_cast<unsigned char>(name[1])))
    return other_side(name[0]) + name.substr(1);
  return std::nullopt;
}

MirrorPairing pair_mirror_joints(const std::vector<std::string>& joints,
                                 const std::map<std::string, std::string>& explicit_pairs) {
  std::map<std::string, int> index;
  for (size_t i = 0; i < joints.size(); ++i)
    if (!index.emplace(joints[i], static_cast<int>(i)).second)
      throw std::invalid_argument("mirror: duplicate joint name '" + joints[i] + "'");
  MirrorPairing p;
  p.partner.assign(joints.size(), -1);
  p.how.assign(joints.size(), "");
  p.sign.assign(joints.size(), 1);
  const auto find = [&](const std::string& name) {
    const auto it = index.find(name);
    if (it == index.end())
      throw std::invalid_argument("mirror: '" + name + "' is not a joint of the chain");
    return it->second;
  };
  for (const auto& [a, b] : explicit_pairs) {
    const int i = find(a), j = find(b);
    if (i == j) throw std::invalid_argument("mirror: '" + a + "' is paired with itself");
    for (const int k : {i, j})
      if (p.partner[k] >= 0 && p.partner[k] != (k == i ? j : i))
        throw std::invalid_argument("mirror: '" + joints[k] + "' is paired twice");
    p.partner[i] = j;
    p.partner[j] = i;
    p.how[i] = p.how[j] = "map";
  }
  for (size_t i = 0; i < joints.size(); ++i) {
    if (p.partner[i] >= 0) continue;
    p.partner[i] = static_cast<int>(i);
    p.how[i] = "central";
    const std::optional<std::string> other = mirrored_name(joints[i]);
    if (!other) continue;
    const auto it = index.find(*other);
    if (it == index.end() || p.how[it->second] == "map") {
      p.how[i] = "unpaired";
      p.unpaired.push_back(joints[i] + " (no " + *other + ")");
      continue;
    }
    p.partner[i] = it->second;
    p.how[i] = "name";
  }
  for (size_t i = 0; i < joints.size(); ++i)
    if (p.partner[static_cast<size_t>(p.partner[i])] != static_cast<int>(i))
      throw std::invalid_argument("mirror: the names pair '" + joints[i] + "' with '" +
                                  joints[static_cast<size_t>(p.partner[i])] +
                                  "', which pairs with another joint: give a mirror map");
  return p;
}

}  // namespace safemotion
