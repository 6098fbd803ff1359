#pragma once

#include <optional>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// Where an end effector should go: a position in model space and optionally an orientation. The weights
// balance position against orientation inside solvers that minimise both at once (the Jacobian family) and
// weigh one chain against another in multi-chain solving.
struct IkTarget {
  Vec3 position = Vec3::Zero();     // in model space, metres
  std::optional<Quat> orientation;  // effector joint's model-space orientation, unit quaternion
  float positionWeight = 1.0f;      // ≥ 0
  float orientationWeight = 1.0f;   // ≥ 0, per radian against metres; used only with `orientation`
};

// Rejects NaN/Inf components, a non-unit orientation and negative weights, naming the field.
Status validateTarget(const IkTarget& target);

}  // namespace rigforge
