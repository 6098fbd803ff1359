#include "rigforge/kinematics/forward_kinematics.hpp"

#include <string>

#include "affine.hpp"

namespace rigforge {

Status ForwardKinematicsJob::validate() const {
  if (local.size() != parents.size() || model.size() != parents.size()) {
    return makeError(ErrorCode::kUsage, "forward kinematics: expected " + std::to_string(parents.size()) +
                                            " local and model transforms, found " +
                                            std::to_string(local.size()) + " and " +
                                            std::to_string(model.size()));
  }
  for (size_t joint = 0; joint < parents.size(); ++joint) {
    const int parent = parents[joint];
    if (parent != kNoParent && (parent < 0 || static_cast<size_t>(parent) >= joint)) {
      return makeError(ErrorCode::kUsage, "forward kinematics: joint " + std::to_string(joint) +
                                              " expected a parent index below it, found " +
                                              std::to_string(parent));
    }
  }
  if (root != nullptr &&
      (!root->allFinite() || !root->row(3).isApprox(Eigen::RowVector4f(0, 0, 0, 1), 1e-6f))) {
    return makeError(
        ErrorCode::kUsage,
        "forward kinematics: expected a finite affine root matrix (last row 0 0 0 1), found another");
  }
  return {};
}

void ForwardKinematicsJob::run() const {
  const size_t count = parents.size();
  for (size_t joint = 0; joint < count; ++joint) {
    const Mat4 localAffine = detail::affineFromTransform(local[joint]);
    const int parent = parents[joint];
    if (parent != kNoParent) {
      detail::multiplyAffine(model[parent], localAffine, model[joint]);
    } else if (root != nullptr) {
      detail::multiplyAffine(*root, localAffine, model[joint]);
    } else {
      model[joint] = localAffine;
    }
  }
}

void computeWorldTransforms(std::span<const int> parents, std::span<const Transform> local,
                            std::span<Transform> world) {
  for (size_t j = 0; j < parents.size(); ++j) {
    const int parent = parents[j];
    world[j] = parent == kNoParent ? local[j] : world[static_cast<size_t>(parent)] * local[j];
  }
}

std::vector<Mat4> computeModelMatrices(const Skeleton& skeleton, const Pose& pose) {
  std::vector<Mat4> model(static_cast<size_t>(skeleton.jointCount()), Mat4::Identity());
  const ForwardKinematicsJob job{skeleton.parents, pose.local, model};
  if (job.validate().ok()) job.run();
  return model;
}

std::vector<Vec3> computeJointPositions(const Skeleton& skeleton, const Pose& pose) {
  const std::vector<Mat4> model = computeModelMatrices(skeleton, pose);
  std::vector<Vec3> positions;
  positions.reserve(model.size());
  for (const Mat4& matrix : model) positions.emplace_back(matrix.topRightCorner<3, 1>());
  return positions;
}

}  // namespace rigforge
