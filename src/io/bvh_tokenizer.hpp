#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rigforge::bvh {

// One word of a BVH file and the 1-based line it starts on. An empty `text` marks the end of the input.
struct Token {
  std::string_view text;
  int line = 1;

  bool atEnd() const { return text.empty(); }
};

// Splits BVH text held in memory into words without copying: words are separated by any whitespace (spaces,
// tabs, CR, LF), `{` and `}` are words of their own, and `#` or `//` start a comment that runs to the end of
// the line. It also gives the rest of a line (joint names may contain spaces) and raw access for the
// line-oriented MOTION section. Line numbers count LF characters, so CRLF and LF files number alike.
class Tokenizer {
 public:
  explicit Tokenizer(std::string_view text) : text_(text) {}

  // The next word, skipping whitespace and comments.
  Token next();

  // The rest of the current line up to a comment, a `{` or the line end, trimmed of whitespace. The cursor
  // stops before that delimiter.
  Token restOfLine();

  // True when only whitespace or a comment remains on the current line.
  bool lineIsEmpty() const;

  // Moves the cursor past the next LF (or to the end of the input).
  void skipLine();

  std::string_view text() const { return text_; }
  std::size_t position() const { return position_; }
  int line() const { return line_; }

 private:
  // Skips spaces, tabs and CR on the current line, stopping at LF, a comment or a word.
  void skipBlanks();
  bool atComment() const;

  std::string_view text_;
  std::size_t position_ = 0;
  int line_ = 1;
};

// True for the whitespace characters BVH files use between words (LF excluded).
inline bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Parses a whole word as a finite number that fits a float (a leading '+' is accepted). On failure returns
// false and sets `problem` to "a number" or "a finite number" for the message "expected <problem>, found …".
bool parseFloat(std::string_view word, float* value, const char** problem);

// Parses a whole word as a non-negative integer no larger than `limit`.
bool parseCount(std::string_view word, long long limit, long long* value);

// A word quoted for an error message: printable ASCII kept, other bytes as \xNN, cut at 24 characters;
// "end of file" for an empty word.
std::string describe(std::string_view word);

}  // namespace rigforge::bvh
