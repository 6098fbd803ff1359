#include "rigforge/core/body_axes.hpp"

namespace rigforge {

Quat BodyAxes::toCanonical() const {
  Mat3 rotation;
  rotation.row(0) = left;
  rotation.row(1) = up;
  rotation.row(2) = facing;
  return Quat(rotation).normalized();
}

}  // namespace rigforge
