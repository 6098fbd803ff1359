#include "rigforge/core/up_axis.hpp"

#include <cctype>
#include <string>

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

std::optional<UpAxis> parseUpAxis(std::string_view text) {
  std::string lower;
  for (const char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "y" || lower == "+y") return UpAxis::kY;
  if (lower == "z" || lower == "+z") return UpAxis::kZ;
  if (lower == "-z") return UpAxis::kNegZ;
  if (lower == "x" || lower == "+x") return UpAxis::kX;
  return std::nullopt;
}

Vec3 upVector(UpAxis axis) {
  switch (axis) {
    case UpAxis::kY:
      return Vec3::UnitY();
    case UpAxis::kZ:
      return Vec3::UnitZ();
    case UpAxis::kNegZ:
      return -Vec3::UnitZ();
    case UpAxis::kX:
      return Vec3::UnitX();
  }
  return Vec3::UnitY();
}

}  // namespace rigforge
