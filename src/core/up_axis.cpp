#include "rigforge/core/up_axis.hpp"

namespace rigforge {

const char* toString(UpAxis axis) {
  switch (axis) {
    case UpAxis::kY:
      return "+Y";
    case UpAxis::kZ:
      return "+Z";
    case UpAxis::kNegZ:
      return "-Z";
    case UpAxis::kX:
      return "+X";
  }
  return "+Y";
}

}  // namespace rigforge
