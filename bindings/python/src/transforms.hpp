#pragma once

#include <pybind11/numpy.h>

#include <string>
#include <vector>

#include "rigforge/core/math.hpp"

namespace rigforge::python {

// A unit quaternion from x, y, z, w (Python's order, the same as glTF's): normalized, and a usage error
// naming `what` when it is zero or not finite.
Quat quatFromXyzw(const Vec4& xyzw, const std::string& what);
Vec4 xyzwOf(const Quat& rotation);

// The parts of a list of transforms as new arrays: #T × 3 translations (metres), #T × 4 rotations (x, y, z,
// w) and #T × 3 scales.
pybind11::array_t<float> translationsOf(const std::vector<Transform>& transforms);
pybind11::array_t<float> rotationsOf(const std::vector<Transform>& transforms);
pybind11::array_t<float> scalesOf(const std::vector<Transform>& transforms);

// Sets one part of every transform from an array of shape (#T, 3) or (#T, 4), naming `what` in the error for
// another shape or a value that is not finite (rotations are normalized).
void setTranslations(std::vector<Transform>& transforms, const pybind11::array& values,
                     const std::string& what);
void setRotations(std::vector<Transform>& transforms, const pybind11::array& values, const std::string& what);
void setScales(std::vector<Transform>& transforms, const pybind11::array& values, const std::string& what);

// The 4 × 4 float matrices of a list as a #M × 4 × 4 array (row-major, column vectors: m[i] @ p).
pybind11::array_t<float> matricesOf(const std::vector<Mat4>& matrices);

}  // namespace rigforge::python
