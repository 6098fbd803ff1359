#include "bvh_tokenizer.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "rigforge/core/coordinate_limit.hpp"

namespace rigforge::bvh {

bool Tokenizer::atComment() const {
  const char c = text_[position_];
  return c == '#' || (c == '/' && position_ + 1 < text_.size() && text_[position_ + 1] == '/');
}

void Tokenizer::skipBlanks() {
  while (position_ < text_.size() && isBlank(text_[position_])) ++position_;
}

void Tokenizer::skipLine() {
  while (position_ < text_.size() && text_[position_] != '\n') ++position_;
  if (position_ < text_.size()) {
    ++position_;
    ++line_;
  }
}

bool Tokenizer::lineIsEmpty() const {
  std::size_t p = position_;
  while (p < text_.size() && isBlank(text_[p])) ++p;
  if (p >= text_.size() || text_[p] == '\n') return true;
  return text_[p] == '#' || (text_[p] == '/' && p + 1 < text_.size() && text_[p + 1] == '/');
}

Token Tokenizer::next() {
  for (;;) {
    skipBlanks();
    if (position_ >= text_.size()) return Token{{}, line_};
    if (text_[position_] == '\n') {
      ++position_;
      ++line_;
      continue;
    }
    if (atComment()) {
      skipLine();
      continue;
    }
    break;
  }
  const std::size_t start = position_;
  const char first = text_[position_];
  if (first == '{' || first == '}') {
    ++position_;
    return Token{text_.substr(start, 1), line_};
  }
  while (position_ < text_.size()) {
    const char c = text_[position_];
    if (isBlank(c) || c == '\n' || c == '{' || c == '}' || atComment()) break;
    ++position_;
  }
  return Token{text_.substr(start, position_ - start), line_};
}

Token Tokenizer::restOfLine() {
  skipBlanks();
  const std::size_t start = position_;
  while (position_ < text_.size() && text_[position_] != '\n' && text_[position_] != '{' && !atComment()) {
    ++position_;
  }
  std::size_t end = position_;
  while (end > start && isBlank(text_[end - 1])) --end;
  return Token{text_.substr(start, end - start), line_};
}

namespace {

// The plain decimals that fill mocap files ("-12.345678", ".0083333", "42"), with at most 15 significant
// digits: mantissa and power of ten are exact doubles, so one correctly rounded division gives the same
// double as std::from_chars, several times faster. Returns false for anything else (exponents, nan, long
// digit strings), which then takes the general path.
bool parsePlainDecimal(const char* begin, const char* end, double* value) {
  const char* p = begin;
  const bool negative = p != end && *p == '-';
  if (negative) ++p;
  std::uint64_t mantissa = 0;
  int digits = 0, fraction = 0;
  bool dot = false;
  for (; p != end; ++p) {
    const char c = *p;
    if (c >= '0' && c <= '9') {
      if (digits == 15) return false;
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
      if (mantissa != 0) ++digits;
      if (dot) ++fraction;
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      return false;
    }
  }
  const std::ptrdiff_t length = end - begin - (negative ? 1 : 0) - (dot ? 1 : 0);
  if (length <= 0 || fraction > 22) return false;
  static constexpr double kPowers[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                         1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                         1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const double magnitude = static_cast<double>(mantissa) / kPowers[fraction];
  *value = negative ? -magnitude : magnitude;
  return true;
}

}  // namespace

bool parseFloat(std::string_view word, float* value, const char** problem) {
  *problem = "a number";
  const char* begin = word.data();
  const char* end = begin + word.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin == end) return false;
  double parsed = 0.0;
  if (!parsePlainDecimal(begin, end, &parsed)) {
    const auto [stop, error] = std::from_chars(begin, end, parsed);
    if (stop != end) return false;
    if (error == std::errc::result_out_of_range) {
      // Overflow is an error; underflow (1e-400) is a tiny number, which strtod rounds as it should.
      parsed = std::strtod(std::string(begin, end).c_str(), nullptr);
    } else if (error != std::errc()) {
      return false;
    }
  }
  if (!std::isfinite(parsed) || std::abs(parsed) > std::numeric_limits<float>::max()) {
    *problem = "a finite number";
    return false;
  }
  if (std::abs(parsed) > kMaxCoordinate) {
    *problem = "a number within ±1e15";
    return false;
  }
  *value = static_cast<float>(parsed);
  return true;
}

bool parseCount(std::string_view word, long long limit, long long* value) {
  const char* begin = word.data();
  const char* end = begin + word.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin == end) return false;
  long long parsed = 0;
  const auto [stop, error] = std::from_chars(begin, end, parsed);
  if (error != std::errc() || stop != end || parsed < 0 || parsed > limit) return false;
  *value = parsed;
  return true;
}

std::string describe(std::string_view word) {
  if (word.empty()) return "end of file";
  std::string out = "'";
  std::size_t shown = 0;
  for (const char c : word) {
    if (shown == 24) {
      out += "...";
      break;
    }
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", byte);
      out += hex;
    }
    ++shown;
  }
  return out + "'";
}

}  // namespace rigforge::bvh
