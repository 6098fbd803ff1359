#pragma once

#include <string>
#include <utility>
#include <variant>

namespace rigforge {

// What kind of failure an Error reports; callers branch on it (the CLI maps kUsage to exit code 2, all others
// to exit code 1).
enum class ErrorCode {
  kIo,           // a file could not be opened, read, written or renamed
  kParse,        // the bytes are not valid in the file's format (syntax, truncation, wrong magic)
  kInvalidData,  // well-formed but inconsistent data (index out of range, NaN, broken hierarchy)
  kUnsupported,  // valid input that RigForge does not handle (an unknown format, a feature left out)
  kUsage,        // the caller asked for something impossible (unknown clip name, bad option value)
  kCancelled,    // the caller cancelled the call through its progress callback (core/progress.hpp)
};

// A failure with enough context for a person to find and fix it: which file, where in it, and what was
// expected. `toString()` gives the one-line form the CLI prints, e.g.
// `walk.bvh:812: expected 96 channel values, found 95`.
struct Error {
  ErrorCode code = ErrorCode::kInvalidData;
  std::string file;      // path of the file concerned, empty when no file is involved
  std::string location;  // place in the file: a line number ("812") or a JSON path ("accessors[3].count")
  std::string message;   // what is wrong, phrased as what was expected and what was found

  std::string toString() const;
};

Error makeError(ErrorCode code, std::string message, std::string file = {}, std::string location = {});

// The outcome of an operation that can fail on bad input: either a value or an Error. No exception leaves
// the library; callers test `ok()` and then use `value()` or `error()`.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(Error error) : state_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<T>(state_); }
  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  const Error& error() const { return std::get<Error>(state_); }

  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::variant<T, Error> state_;
};

// The outcome of an operation that produces no value: success, or an Error.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)), failed_(true) {}

  bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return error_; }

 private:
  Error error_;
  bool failed_ = false;
};

}  // namespace rigforge
