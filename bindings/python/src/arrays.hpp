#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

#include "errors.hpp"

namespace rigforge::python {

// A numpy view of `rows` × `columns` values of `Scalar` starting at `data`, consecutive rows `rowBytes`
// apart, that keeps `owner` alive and shares its memory (no copy). Read-only unless `writable`: views of data
// whose invariants writing could break (weights, indices, records) are read-only. `columns` 0 makes a 1-D
// view.
template <typename Scalar>
pybind11::array viewOf(const Scalar* data, std::size_t rows, std::size_t columns, std::size_t rowBytes,
                       pybind11::handle owner, bool writable) {
  std::vector<pybind11::ssize_t> shape{static_cast<pybind11::ssize_t>(rows)};
  std::vector<pybind11::ssize_t> strides{static_cast<pybind11::ssize_t>(rowBytes)};
  if (columns > 0) {
    shape.push_back(static_cast<pybind11::ssize_t>(columns));
    strides.push_back(static_cast<pybind11::ssize_t>(sizeof(Scalar)));
  }
  // A null pointer (an empty vector) would make numpy allocate; any address of the owner's will do for 0
  // rows.
  static const Scalar kNoData{};
  pybind11::array view(pybind11::dtype::of<Scalar>(), shape, strides, rows == 0 ? &kNoData : data, owner);
  if (!writable) view.attr("setflags")(pybind11::arg("write") = false);
  return view;
}

// The view of a vector of fixed-size Eigen vectors (Vec2/3/4) as #rows × N floats.
template <typename EigenVector>
pybind11::array viewOfVectors(const std::vector<EigenVector>& values, pybind11::handle owner, bool writable) {
  return viewOf(values.empty() ? nullptr : values.front().data(), values.size(),
                static_cast<std::size_t>(EigenVector::RowsAtCompileTime), sizeof(EigenVector), owner,
                writable);
}

// Copies `array` (any numeric dtype, converted) into `values` without reallocating them, so views taken
// earlier stay valid: the shape must be (values.size(), N). Names `what` in the usage error otherwise.
template <typename EigenVector>
void assignVectors(std::vector<EigenVector>& values, const pybind11::array& array, const std::string& what) {
  constexpr int kColumns = EigenVector::RowsAtCompileTime;
  using Scalar = typename EigenVector::Scalar;
  auto input =
      pybind11::array_t<Scalar, pybind11::array::c_style | pybind11::array::forcecast>::ensure(array);
  if (!input || input.ndim() != 2 || input.shape(0) != static_cast<pybind11::ssize_t>(values.size()) ||
      input.shape(1) != kColumns) {
    throwUsage(what + ": expected an array of shape (" + std::to_string(values.size()) + ", " +
               std::to_string(kColumns) + ")");
  }
  const Scalar* source = input.data();
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (int c = 0; c < kColumns; ++c) values[i][c] = source[i * kColumns + static_cast<std::size_t>(c)];
  }
}

// A new numpy array (owning its memory) of shape `shape` filled from `data`.
template <typename Scalar>
pybind11::array_t<Scalar> copyOf(const Scalar* data, std::vector<pybind11::ssize_t> shape) {
  pybind11::array_t<Scalar> out(shape);
  std::size_t count = 1;
  for (pybind11::ssize_t extent : shape) count *= static_cast<std::size_t>(extent);
  std::copy(data, data + count, out.mutable_data());
  return out;
}

// The same for a vector of fixed-size Eigen vectors, as #values × N, or rows × columns × N when given.
template <typename EigenVector>
pybind11::array_t<typename EigenVector::Scalar> copyOfVectors(const std::vector<EigenVector>& values,
                                                              std::vector<pybind11::ssize_t> leading = {}) {
  if (leading.empty()) leading.push_back(static_cast<pybind11::ssize_t>(values.size()));
  leading.push_back(EigenVector::RowsAtCompileTime);
  pybind11::array_t<typename EigenVector::Scalar> out(leading);
  auto* target = out.mutable_data();
  for (const EigenVector& value : values)
    target = std::copy(value.data(), value.data() + value.size(), target);
  return out;
}

// A new numpy int array of `values`.
inline pybind11::array_t<int> intsOf(const std::vector<int>& values) {
  return copyOf(values.data(), {static_cast<pybind11::ssize_t>(values.size())});
}

}  // namespace rigforge::python
