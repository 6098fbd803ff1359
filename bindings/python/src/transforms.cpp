#include "transforms.hpp"

#include <cmath>

#include "errors.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// The array as (count, columns) floats, or a usage error naming `what`.
FloatArray rowsOf(const py::array& values, size_t count, int columns, const std::string& what) {
  FloatArray rows = FloatArray::ensure(values);
  if (!rows || rows.ndim() != 2 || rows.shape(0) != static_cast<py::ssize_t>(count) ||
      rows.shape(1) != columns) {
    throwUsage(what + ": expected an array of shape (" + std::to_string(count) + ", " +
               std::to_string(columns) + ")");
  }
  const float* data = rows.data();
  for (size_t i = 0; i < count * static_cast<size_t>(columns); ++i) {
    if (!std::isfinite(data[i]))
      throwUsage(what + ": expected finite values, found " + std::to_string(data[i]));
  }
  return rows;
}

template <typename Part>
py::array_t<float> partOf(const std::vector<Transform>& transforms, int columns, Part part) {
  py::array_t<float> out({static_cast<py::ssize_t>(transforms.size()), static_cast<py::ssize_t>(columns)});
  float* target = out.mutable_data();
  for (const Transform& transform : transforms) {
    const Vec4 value = part(transform);
    for (int c = 0; c < columns; ++c) *target++ = value[c];
  }
  return out;
}

}  // namespace

Quat quatFromXyzw(const Vec4& xyzw, const std::string& what) {
  const float norm = xyzw.norm();
  if (!std::isfinite(norm) || norm < 1e-8f)
    throwUsage(what + ": expected a non-zero finite quaternion (x, y, z, w)");
  const Vec4 unit = xyzw / norm;
  return Quat(unit.w(), unit.x(), unit.y(), unit.z());
}

Vec4 xyzwOf(const Quat& rotation) { return rotation.coeffs(); }

py::array_t<float> translationsOf(const std::vector<Transform>& transforms) {
  return partOf(transforms, 3, [](const Transform& t) {
    return Vec4(t.translation.x(), t.translation.y(), t.translation.z(), 0);
  });
}

py::array_t<float> rotationsOf(const std::vector<Transform>& transforms) {
  return partOf(transforms, 4, [](const Transform& t) { return xyzwOf(t.rotation); });
}

py::array_t<float> scalesOf(const std::vector<Transform>& transforms) {
  return partOf(transforms, 3,
                [](const Transform& t) { return Vec4(t.scale.x(), t.scale.y(), t.scale.z(), 0); });
}

void setTranslations(std::vector<Transform>& transforms, const py::array& values, const std::string& what) {
  const FloatArray rows = rowsOf(values, transforms.size(), 3, what);
  for (size_t i = 0; i < transforms.size(); ++i)
    transforms[i].translation = Vec3(rows.at(i, 0), rows.at(i, 1), rows.at(i, 2));
}

void setRotations(std::vector<Transform>& transforms, const py::array& values, const std::string& what) {
  const FloatArray rows = rowsOf(values, transforms.size(), 4, what);
  for (size_t i = 0; i < transforms.size(); ++i) {
    transforms[i].rotation = quatFromXyzw(Vec4(rows.at(i, 0), rows.at(i, 1), rows.at(i, 2), rows.at(i, 3)),
                                          what + "[" + std::to_string(i) + "]");
  }
}

void setScales(std::vector<Transform>& transforms, const py::array& values, const std::string& what) {
  const FloatArray rows = rowsOf(values, transforms.size(), 3, what);
  for (size_t i = 0; i < transforms.size(); ++i)
    transforms[i].scale = Vec3(rows.at(i, 0), rows.at(i, 1), rows.at(i, 2));
}

py::array_t<float> matricesOf(const std::vector<Mat4>& matrices) {
  py::array_t<float> out({static_cast<py::ssize_t>(matrices.size()), py::ssize_t{4}, py::ssize_t{4}});
  auto view = out.mutable_unchecked<3>();
  for (size_t m = 0; m < matrices.size(); ++m) {
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) view(static_cast<py::ssize_t>(m), r, c) = matrices[m](r, c);
    }
  }
  return out;
}

}  // namespace rigforge::python
