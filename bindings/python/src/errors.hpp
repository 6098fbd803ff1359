#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

#include "rigforge/core/result.hpp"

namespace rigforge::python {

// A library Error on its way to Python: thrown by unwrap/check, turned by the translator registered in
// bindErrors into the rigforge.Error subclass of its code (IoError, ParseError, …) carrying code, file,
// location and message as attributes.
struct ErrorException {
  Error error;
};

// Registers rigforge.Error, its subclasses, rigforge.Warning and the translator.
void bindErrors(pybind11::module_& module);

// The value of `result`, or throws its error (as rigforge.Error in Python).
template <typename T>
T unwrap(Result<T>&& result) {
  if (!result) throw ErrorException{result.error()};
  return std::move(result).value();
}

// Throws the error of a failed `status`.
inline void check(const Status& status) {
  if (!status) throw ErrorException{status.error()};
}

// Throws a kUsage error with `message` (an argument the caller got wrong).
[[noreturn]] void throwUsage(std::string message);

// Python's repr of `value`, for naming what was found in a usage error.
std::string reprOf(pybind11::handle value);

// Issues each sentence through Python's warnings module as a rigforge.Warning. Needs the GIL.
void warnEach(const std::vector<std::string>& sentences);

}  // namespace rigforge::python
