#include <charconv>
#include <cmath>
#include <string_view>
#include <vector>

#include "assimp_precheck.hpp"
#include "rigforge/core/coordinate_limit.hpp"

namespace rigforge::assimp_detail {

namespace {

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  size_t at = 0;
  while (at < line.size()) {
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t' || line[at] == '\r')) ++at;
    const size_t start = at;
    while (at < line.size() && line[at] != ' ' && line[at] != '\t' && line[at] != '\r') ++at;
    if (at > start) out.push_back(line.substr(start, at - start));
  }
  return out;
}

// True when `word` starts with a finite number within ±kMaxCoordinate (Assimp reads the leading number of
// a word such as "3.1+e2" and ignores the rest, but reads a word without one, "zero", as 0).
bool leadingNumber(std::string_view word) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  return error == std::errc() && end != word.data() && std::isfinite(value) &&
         std::abs(value) <= kMaxCoordinate;
}

// A face corner's index: 1-based, or negative counting back from the last element read so far (0 when the
// text is no index, or is the invalid 0).
long long indexOf(std::string_view text) {
  long long index = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), index);
  return error == std::errc() && end == text.data() + text.size() ? index : 0;
}

}  // namespace

Status precheckObj(std::string_view text, const std::string& path) {
  // Elements read so far, per kind: positions (v), texture coordinates (vt), normals (vn).
  long long counts[3] = {0, 0, 0};
  static constexpr const char* kKinds[3] = {"vertex", "texture coordinate", "normal"};
  // Positive indices may refer to elements further on (Assimp resolves them at the end): the largest one
  // of each kind, with its line, is checked against the totals.
  long long largest[3] = {0, 0, 0};
  int largestLine[3] = {0, 0, 0};
  const auto badIndex = [&](int kind, std::string_view found, int line) {
    return makeError(ErrorCode::kParse,
                     "expected a " + std::string(kKinds[kind]) + " index from 1 to " +
                         std::to_string(counts[kind]) + " or from -1 to -" + std::to_string(counts[kind]) +
                         " in a face, found " + std::string(found),
                     path, std::to_string(line));
  };
  std::string joined;
  int lineNumber = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++lineNumber;
    const int firstLine = lineNumber;
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    // A backslash at the end of a line continues it on the next.
    if (line.ends_with("\\") || line.ends_with("\\\r")) {
      joined.clear();
      while (line.ends_with("\\") || line.ends_with("\\\r")) {
        joined.append(line.substr(0, line.rfind('\\'))).push_back(' ');
        if (start >= text.size()) break;
        end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        ++lineNumber;
        line = text.substr(start, end - start);
        start = end + 1;
      }
      joined.append(line);
      line = joined;
    }
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const std::vector<std::string_view> tokens = words(line);
    if (tokens.empty()) continue;
    const std::string_view keyword = tokens.front();
    const std::string place = std::to_string(firstLine);
    const int kind = keyword == "v" ? 0 : keyword == "vt" ? 1 : keyword == "vn" ? 2 : -1;
    if (kind >= 0) {
      const size_t needed = kind == 1 ? 1 : 3;
      if (tokens.size() - 1 < needed) {
        return makeError(ErrorCode::kParse,
                         "expected " + std::to_string(needed) + " numbers after '" + std::string(keyword) +
                             "', found " + std::to_string(tokens.size() - 1),
                         path, place);
      }
      for (size_t t = 1; t < tokens.size(); ++t) {
        if (!leadingNumber(tokens[t])) {
          return makeError(ErrorCode::kParse,
                           "expected a finite number within ±1e15 after '" + std::string(keyword) +
                               "', found '" + std::string(tokens[t]) + "'",
                           path, place);
        }
      }
      ++counts[kind];
      continue;
    }
    if (keyword != "f") continue;
    if (tokens.size() < 4) {
      return makeError(ErrorCode::kParse,
                       "expected a face of at least 3 corners, found " + std::to_string(tokens.size() - 1),
                       path, place);
    }
    for (size_t t = 1; t < tokens.size(); ++t) {
      std::string_view corner = tokens[t];
      for (int part = 0; part < 3 && !corner.empty(); ++part) {
        const size_t slash = corner.find('/');
        const std::string_view index = corner.substr(0, slash);
        corner = slash == std::string_view::npos ? std::string_view() : corner.substr(slash + 1);
        if (index.empty() && part > 0) continue;  // "1//3": no texture coordinate
        const long long value = indexOf(index);
        if (value == 0 || value < -counts[part])
          return badIndex(part, "'" + std::string(index) + "'", firstLine);
        if (value > largest[part]) {
          largest[part] = value;
          largestLine[part] = firstLine;
        }
      }
    }
  }
  for (int kind = 0; kind < 3; ++kind) {
    if (largest[kind] > counts[kind]) return badIndex(kind, std::to_string(largest[kind]), largestLine[kind]);
  }
  return {};
}

}  // namespace rigforge::assimp_detail
