#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "errors.hpp"
#include "rigforge/core/math.hpp"

namespace rigforge::python {

// Arrays given to the rig and eval functions, checked and copied into the library's types. Every check
// failure is a UsageError naming `what` and saying what was expected and found.

inline std::string shapeText(const pybind11::array& array) {
  std::string text = "(";
  for (pybind11::ssize_t d = 0; d < array.ndim(); ++d)
    text += (d > 0 ? ", " : "") + std::to_string(array.shape(d));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

// An (N, 3) array of finite numbers (any numeric dtype) as N points; `rows` ≥ 0 also demands N = rows.
inline std::vector<Vec3> pointsFrom(const pybind11::handle& object, const std::string& what, long rows = -1) {
  namespace py = pybind11;
  py::array array = py::array::ensure(object);
  if (!array)
    throwUsage(what + ": expected an array of shape (N, 3), found " +
               std::string(py::str(py::type::handle_of(object).attr("__name__"))));
  auto input = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!input || input.ndim() != 2 || input.shape(1) != 3 || (rows >= 0 && input.shape(0) != rows)) {
    throwUsage(what + ": expected an array of shape (" +
               (rows >= 0 ? std::to_string(rows) : std::string("N")) + ", 3), found " + shapeText(array));
  }
  std::vector<Vec3> points(static_cast<size_t>(input.shape(0)));
  const float* data = input.data();
  for (size_t i = 0; i < points.size(); ++i) {
    points[i] = Vec3(data[3 * i], data[3 * i + 1], data[3 * i + 2]);
    if (!points[i].allFinite())
      throwUsage(what + ": expected finite values, found a NaN or infinity in row " + std::to_string(i));
  }
  return points;
}

// Triangle indices as (T, 3) or (3T,) integers, each in [0, vertexCount), flattened.
inline std::vector<std::uint32_t> indicesFrom(const pybind11::handle& object, std::size_t vertexCount,
                                              const std::string& what) {
  namespace py = pybind11;
  py::array array = py::array::ensure(object);
  if (!array || !(array.dtype().kind() == 'i' || array.dtype().kind() == 'u'))
    throwUsage(what + ": expected an integer array of shape (T, 3)");
  auto input = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(array);
  const bool flat = input.ndim() == 1 && input.shape(0) % 3 == 0;
  if (!input || !(flat || (input.ndim() == 2 && input.shape(1) == 3)))
    throwUsage(what + ": expected an integer array of shape (T, 3), found " + shapeText(array));
  std::vector<std::uint32_t> indices(static_cast<size_t>(input.size()));
  const std::int64_t* data = input.data();
  for (size_t i = 0; i < indices.size(); ++i) {
    if (data[i] < 0 || static_cast<std::uint64_t>(data[i]) >= vertexCount) {
      throwUsage(what + ": expected vertex indices in [0, " + std::to_string(vertexCount) + "), found " +
                 std::to_string(data[i]) + " at " + std::to_string(i / 3) + ", " + std::to_string(i % 3));
    }
    indices[i] = static_cast<std::uint32_t>(data[i]);
  }
  return indices;
}

// A finite float argument in [low, high].
inline float finiteIn(float value, float low, float high, const std::string& what) {
  if (!std::isfinite(value) || value < low || value > high) {
    throwUsage(what + ": expected a number in [" + std::to_string(low) + ", " + std::to_string(high) +
               "], found " + std::to_string(value));
  }
  return value;
}

}  // namespace rigforge::python
