#pragma once

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "rigforge/core/result.hpp"

namespace rigforge {

// A versioned RigForge JSON file (armature, chain map, config): a top-level object whose "rigforge" key names
// the kind of document and whose "version" key is its schema version. Readers accept versions up to the one
// they know and reject newer ones with a clear message, so old files keep loading and new files are never
// misread.
struct JsonDocument {
  std::string kind;     // e.g. "armature", "chain-map", "config"
  int version = 1;      // schema version of `body`
  nlohmann::json body;  // the whole top-level object, including the "rigforge" and "version" keys

  // The document as text, two-space indented, with "rigforge" and "version" set from the fields.
  std::string dump() const;
};

// Parses and checks a document of `expectedKind` whose version is at most `newestVersion`. Errors carry the
// file, the line for syntax errors, and the JSON path for wrong keys ("/version").
Result<JsonDocument> parseJsonDocument(std::string_view text, const std::string& nameForErrors,
                                       const std::string& expectedKind, int newestVersion);
Result<JsonDocument> loadJsonDocument(const std::string& path, const std::string& expectedKind,
                                      int newestVersion);

// Writes the document atomically.
Status saveJsonDocument(const JsonDocument& document, const std::string& path);

// Byte offset in `text` where nlohmann::json::parse(text) failed with `error`: the parser's position for a
// syntax error, the first occurrence of the number for an overflowing one ("1e999", which nlohmann reports
// without a position), 0 when unknown.
size_t jsonErrorOffset(const nlohmann::json::exception& error, std::string_view text);

// Reads typed values out of a JSON object and reports the first problem with its JSON path. Keys read are
// remembered so that `unknownKeys()` can warn about keys a reader did not expect (typos are common).
class JsonFieldReader {
 public:
  JsonFieldReader(const nlohmann::json& object, std::string path, std::string file);

  // The value at `key` converted to T, or `fallback` when the key is absent. A present value of the wrong
  // type records an error (see `status()`) and returns `fallback`; so do a fraction or an out-of-range number
  // for an integer T and a number beyond T's range (infinite once converted) for a floating-point T.
  template <typename T>
  T get(const std::string& key, const T& fallback);
  // Like get, but an absent key is an error.
  template <typename T>
  T require(const std::string& key);

  // Keys of the object that were never read, as JSON paths.
  std::vector<std::string> unknownKeys() const;
  // The first error recorded, or success.
  const Status& status() const { return status_; }
  // JSON path of `key` within this object, e.g. "/chains/2/solver".
  std::string pathOf(const std::string& key) const { return path_ + "/" + key; }

 private:
  void fail(const std::string& key, const std::string& message);

  const nlohmann::json& object_;
  std::string path_;
  std::string file_;
  std::vector<std::string> readKeys_;
  Status status_;
};

template <typename T>
T JsonFieldReader::get(const std::string& key, const T& fallback) {
  readKeys_.push_back(key);
  if (!object_.is_object() || !object_.contains(key)) return fallback;
  const nlohmann::json& value = object_.at(key);
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    // nlohmann converts 2.5 or 1e300 to an integer by a plain cast: truncated, or undefined beyond the range.
    const bool fits = value.is_number_unsigned()
                          ? value.get<std::uint64_t>() <= std::uint64_t{std::numeric_limits<T>::max()}
                          : value.is_number_integer() &&
                                value.get<std::int64_t>() >= std::int64_t{std::numeric_limits<T>::min()} &&
                                value.get<std::int64_t>() <= std::int64_t{std::numeric_limits<T>::max()};
    if (!fits) {
      fail(key, "expected an integer from " + std::to_string(std::numeric_limits<T>::min()) + " to " +
                    std::to_string(std::numeric_limits<T>::max()) + ", found " + value.dump());
      return fallback;
    }
  }
  try {
    const T converted = value.get<T>();
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(converted)) {
        fail(key, "expected a finite number, found " + value.dump());
        return fallback;
      }
    }
    return converted;
  } catch (const nlohmann::json::exception& e) {
    fail(key, std::string("expected a value of another type: ") + e.what());
    return fallback;
  }
}

template <typename T>
T JsonFieldReader::require(const std::string& key) {
  if (!object_.is_object() || !object_.contains(key)) {
    readKeys_.push_back(key);
    fail(key, "expected this key, found none");
    return T{};
  }
  return get<T>(key, T{});
}

}  // namespace rigforge
