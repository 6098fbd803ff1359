#include "rigforge/ik/ik_target.hpp"

#include <cmath>
#include <sstream>

namespace rigforge {

Status validateTarget(const IkTarget& target) {
  if (!target.position.allFinite()) {
    std::ostringstream found;
    found << target.position.x() << "," << target.position.y() << "," << target.position.z();
    return makeError(ErrorCode::kUsage, "expected a finite target position, found " + found.str(), {},
                     "target.position");
  }
  if (target.orientation) {
    const Quat& q = *target.orientation;
    if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0f) > 1e-3f) {
      return makeError(ErrorCode::kUsage,
                       "expected a finite unit quaternion, found norm " + std::to_string(q.norm()), {},
                       "target.orientation");
    }
  }
  if (!std::isfinite(target.positionWeight) || target.positionWeight < 0.0f) {
    return makeError(ErrorCode::kUsage,
                     "expected a finite weight ≥ 0, found " + std::to_string(target.positionWeight), {},
                     "target.positionWeight");
  }
  if (!std::isfinite(target.orientationWeight) || target.orientationWeight < 0.0f) {
    return makeError(ErrorCode::kUsage,
                     "expected a finite weight ≥ 0, found " + std::to_string(target.orientationWeight), {},
                     "target.orientationWeight");
  }
  return {};
}

}  // namespace rigforge
