#pragma once

#include <string>
#include <utility>
#include <vector>

#include "errors.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge::python {

// Errors about files may quote the file's own bytes (a JSON parser's "last read: '\xff'"), which Python
// cannot turn into str. These helpers replace every byte that is not part of valid UTF-8 by U+FFFD before an
// error reaches Python, for the readers of JSON documents (chain maps, armatures, name profiles).

inline std::string validUtf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  const auto byte = [&](size_t i) { return static_cast<unsigned char>(text[i]); };
  size_t i = 0;
  while (i < text.size()) {
    const unsigned char lead = byte(i);
    size_t length = 0;
    unsigned int minimum = 0;
    if (lead < 0x80) {
      length = 1;
    } else if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
      minimum = 0x80;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      minimum = 0x800;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      minimum = 0x10000;
    }
    bool valid = length > 0 && i + length <= text.size();
    unsigned int code = length == 1 ? lead : lead & (0x7Fu >> length);
    for (size_t k = 1; valid && k < length; ++k) {
      valid = (byte(i + k) & 0xC0) == 0x80;
      code = (code << 6) | (byte(i + k) & 0x3Fu);
    }
    if (valid && length > 1) valid = code >= minimum && code <= 0x10FFFF && (code < 0xD800 || code > 0xDFFF);
    if (valid) {
      out.append(text, i, length);
      i += length;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

inline Error withValidText(Error error) {
  error.message = validUtf8(error.message);
  error.file = validUtf8(error.file);
  error.location = validUtf8(error.location);
  return error;
}

// unwrap and check for results of file readers, with the error's text made valid UTF-8.
template <typename T>
T unwrapText(Result<T>&& result) {
  if (!result) throw ErrorException{withValidText(result.error())};
  return std::move(result).value();
}

inline void checkText(const Status& status) {
  if (!status) throw ErrorException{withValidText(status.error())};
}

// warnEach with each sentence made valid UTF-8. Needs the GIL.
inline void warnEachText(std::vector<std::string> sentences) {
  for (std::string& sentence : sentences) sentence = validUtf8(sentence);
  warnEach(sentences);
}

}  // namespace rigforge::python
