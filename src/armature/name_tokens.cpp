#include "name_tokens.hpp"

#include <algorithm>

namespace rigforge::armature_detail {

namespace {

// ASCII classes, whatever the locale (Python sets the user's; names compare the same in the CLI and the
// module), and without a call into the C library per character.
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isUpper(char c) { return c >= 'A' && c <= 'Z'; }
bool isLower(char c) { return c >= 'a' && c <= 'z'; }
bool isAlnum(char c) { return isDigit(c) || isUpper(c) || isLower(c); }
char lower(char c) { return isUpper(c) ? static_cast<char>(c - 'A' + 'a') : c; }

}  // namespace

std::vector<std::string> nameTokens(std::string_view name) {
  std::vector<std::string> tokens;
  std::string current;
  const auto flush = [&] {
    if (!current.empty()) tokens.push_back(current);
    current.clear();
  };
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!isAlnum(c)) {
      flush();
      continue;
    }
    if (!current.empty()) {
      const char previous = name[i - 1];
      const bool caseBreak = isLower(previous) && isUpper(c);
      // "IKTarget": the upper-case run ends one letter before a lower-case letter.
      const bool acronymEnd = isUpper(previous) && isUpper(c) && i + 1 < name.size() && isLower(name[i + 1]);
      const bool digitBreak = isDigit(previous) != isDigit(c);
      if (caseBreak || acronymEnd || digitBreak) flush();
    }
    current.push_back(lower(c));
  }
  flush();
  return tokens;
}

std::string nameKey(std::string_view name) {
  const size_t cut = name.find_last_of(":|");
  if (cut != std::string_view::npos) name.remove_prefix(cut + 1);
  std::string key;
  for (char c : name) {
    if (isAlnum(c)) key.push_back(lower(c));
  }
  return key;
}

bool hasToken(std::string_view name, const std::vector<std::string_view>& words) {
  const std::vector<std::string> tokens = nameTokens(name);
  return std::any_of(tokens.begin(), tokens.end(), [&](const std::string& token) {
    return std::find(words.begin(), words.end(), token) != words.end();
  });
}

}  // namespace rigforge::armature_detail
