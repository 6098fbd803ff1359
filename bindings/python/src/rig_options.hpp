#pragma once

#include <pybind11/pybind11.h>

#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>

#include "errors.hpp"

namespace rigforge::python {

// The text of a number for an error message: integers as integers, floats without trailing zeros.
template <typename T>
std::string numberText(T value) {
  if constexpr (std::is_integral_v<T>) {
    return std::to_string(value);
  } else {
    std::ostringstream out;
    out << value;
    return out.str();
  }
}

// A read/write attribute `name` of an options class whose setter accepts only values in [low, high] (NaN
// never), raising UsageError "Class.name: expected a value in [low, high], found v" otherwise.
template <typename Class, typename T, typename... Extra>
void rangedField(pybind11::class_<Class, Extra...>& cls, const char* name, T Class::*member, T low, T high,
                 const char* doc) {
  const std::string what = std::string(pybind11::str(cls.attr("__name__"))) + "." + name;
  cls.def_property(
      name, [member](const Class& self) { return self.*member; },
      [member, low, high, what](Class& self, T value) {
        if (!(value >= low && value <= high)) {
          throwUsage(what + ": expected a value in [" + numberText(low) + ", " + numberText(high) +
                     "], found " + numberText(value));
        }
        self.*member = value;
      },
      doc);
}

// The same for a value that must be greater than `low` (exclusive) and at most `high`.
template <typename Class, typename T, typename... Extra>
void positiveField(pybind11::class_<Class, Extra...>& cls, const char* name, T Class::*member, T low, T high,
                   const char* doc) {
  const std::string what = std::string(pybind11::str(cls.attr("__name__"))) + "." + name;
  cls.def_property(
      name, [member](const Class& self) { return self.*member; },
      [member, low, high, what](Class& self, T value) {
        if (!(value > low && value <= high)) {
          throwUsage(what + ": expected a value in (" + numberText(low) + ", " + numberText(high) +
                     "], found " + numberText(value));
        }
        self.*member = value;
      },
      doc);
}

}  // namespace rigforge::python
