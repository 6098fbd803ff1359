#include "multi_tree.hpp"

#include <algorithm>

namespace rigforge {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

}  // namespace

Status MultiTree::bind(const Skeleton& skeleton, const IkArmature& armature) {
  const int jointCount = skeleton.jointCount();
  std::vector<char> inTree(jointCount, 0);
  for (const ArmatureChain& entry : armature.chains) {
    for (const int joint : entry.chain.joints) inTree[joint] = 1;
  }
  // A joint between two chains (a chain starting below another chain's joint, not at it) is carried along.
  std::vector<char> isLocked(jointCount, 0);
  for (int joint = 0; joint < jointCount; ++joint) {
    if (!inTree[joint] || isLocked[joint]) continue;
    int above = skeleton.parents[joint];
    while (above != kNoParent && !inTree[above]) above = skeleton.parents[above];
    if (above == kNoParent) continue;
    for (int gap = skeleton.parents[joint]; gap != above; gap = skeleton.parents[gap]) {
      inTree[gap] = 1;
      isLocked[gap] = 1;
    }
  }
  std::vector<int> nodeOf(jointCount, -1);
  joint_.clear();
  for (int joint = 0; joint < jointCount; ++joint) {
    if (!inTree[joint]) continue;
    nodeOf[joint] = static_cast<int>(joint_.size());
    joint_.push_back(joint);
  }
  const int n = nodeCount();
  parent_.assign(n, -1);
  locked_.assign(n, 0);
  for (int node = 0; node < n; ++node) {
    const int p = skeleton.parents[joint_[node]];
    parent_[node] = p == kNoParent ? -1 : nodeOf[p];
    locked_[node] = isLocked[joint_[node]];
  }
  childStart_.assign(n + 1, 0);
  for (int node = 0; node < n; ++node) {
    if (parent_[node] >= 0) ++childStart_[parent_[node] + 1];
  }
  for (int node = 0; node < n; ++node) childStart_[node + 1] += childStart_[node];
  childList_.assign(childStart_[n], 0);
  std::vector<int> fill(childStart_.begin(), childStart_.end() - 1);
  for (int node = 0; node < n; ++node) {
    if (parent_[node] >= 0) childList_[fill[parent_[node]]++] = node;
  }

  effector_.clear();
  pathStart_.assign(1, 0);
  pathList_.clear();
  for (const ArmatureChain& entry : armature.chains) {
    const int effector = nodeOf[entry.chain.joints.back()];
    effector_.push_back(effector);
    for (int node = effector; node >= 0; node = parent_[node]) pathList_.push_back(node);
    pathStart_.push_back(static_cast<int>(pathList_.size()));
  }

  ancestorStart_.assign(1, 0);
  ancestorList_.clear();
  for (int node = 0; node < n; ++node) {
    if (parent_[node] < 0) {
      const size_t first = ancestorList_.size();
      for (int joint = skeleton.parents[joint_[node]]; joint != kNoParent; joint = skeleton.parents[joint]) {
        ancestorList_.push_back(joint);
      }
      std::reverse(ancestorList_.begin() + static_cast<std::ptrdiff_t>(first), ancestorList_.end());
    }
    ancestorStart_.push_back(static_cast<int>(ancestorList_.size()));
  }

  localTranslation_.assign(n, Vector3d::Zero());
  localScale_.assign(n, Vector3d::Ones());
  position_.assign(n, Vector3d::Zero());
  localRotation_.assign(n, Quaterniond::Identity());
  restRotation_.assign(n, Quaterniond::Identity());
  worldRotation_.assign(n, Quaterniond::Identity());
  baseRotation_.assign(n, Quaterniond::Identity());
  linear_.assign(n, Matrix3d::Identity());
  baseLinear_.assign(n, Matrix3d::Identity());
  basePosition_.assign(n, Vector3d::Zero());
  boneLength_.assign(n, 0.0);
  constraints_.assign(n, {});
  for (int node = 0; node < n; ++node) {
    restRotation_[node] = skeleton.restPose[joint_[node]].rotation.cast<double>().normalized();
  }
  for (const ArmatureChain& entry : armature.chains) {
    const std::vector<int>& joints = entry.chain.joints;
    for (const JointConstraint& constraint : entry.chain.constraints) {
      const size_t at =
          static_cast<size_t>(std::find(joints.begin(), joints.end(), constraint.joint) - joints.begin());
      Vector3d axis = Vector3d::UnitY();
      if (at + 1 < joints.size()) {
        const Vector3d offset = skeleton.restPose[constraint.joint].scale.cast<double>().cwiseProduct(
            skeleton.restPose[joints[at + 1]].translation.cast<double>());
        if (offset.norm() > 1e-9) axis = offset.normalized();
      }
      constraints_[nodeOf[constraint.joint]].push_back({constraint, axis});
    }
  }
  return {};
}

void MultiTree::load(const Pose& pose) {
  for (int node = 0; node < nodeCount(); ++node) {
    const Transform& local = pose.local[joint_[node]];
    localTranslation_[node] = local.translation.cast<double>();
    localScale_[node] = local.scale.cast<double>();
    localRotation_[node] = local.rotation.cast<double>().normalized();
    if (parent_[node] >= 0) continue;
    Matrix3d linear = Matrix3d::Identity();
    Vector3d position = Vector3d::Zero();
    Quaterniond rotation = Quaterniond::Identity();
    for (int a = ancestorStart_[node]; a < ancestorStart_[node + 1]; ++a) {
      const Transform& above = pose.local[ancestorList_[a]];
      const Quaterniond aboveRotation = above.rotation.cast<double>().normalized();
      position += linear * above.translation.cast<double>();
      linear = linear * aboveRotation.toRotationMatrix() * above.scale.cast<double>().asDiagonal();
      rotation = rotation * aboveRotation;
    }
    baseLinear_[node] = linear;
    basePosition_[node] = position;
    baseRotation_[node] = rotation.normalized();
  }
  updateAll();
  for (int node = 0; node < nodeCount(); ++node) {
    boneLength_[node] = parent_[node] < 0 ? 0.0 : (position_[node] - position_[parent_[node]]).norm();
  }
}

void MultiTree::store(Pose& pose) const {
  for (int node = 0; node < nodeCount(); ++node) {
    pose.local[joint_[node]].rotation = localRotation_[node].cast<float>().normalized();
  }
}

const Quaterniond& MultiTree::parentWorldRotation(int node) const {
  return parent_[node] < 0 ? baseRotation_[node] : worldRotation_[parent_[node]];
}

Vector3d MultiTree::childOffset(int child) const {
  return linear_[parent_[child]] * localTranslation_[child];
}

void MultiTree::rotateWorld(int node, const Quaterniond& delta) {
  const Quaterniond& above = parentWorldRotation(node);
  localRotation_[node] = (above.conjugate() * delta * above * localRotation_[node]).normalized();
}

void MultiTree::updateNode(int node) {
  const int p = parent_[node];
  const Matrix3d& parentLinear = p < 0 ? baseLinear_[node] : linear_[p];
  const Vector3d& parentPosition = p < 0 ? basePosition_[node] : position_[p];
  position_[node] = parentPosition + parentLinear * localTranslation_[node];
  linear_[node] = parentLinear * localRotation_[node].toRotationMatrix() * localScale_[node].asDiagonal();
  worldRotation_[node] = (parentWorldRotation(node) * localRotation_[node]).normalized();
}

void MultiTree::updateAll() {
  for (int node = 0; node < nodeCount(); ++node) updateNode(node);
}

void MultiTree::applyConstraints(int node) {
  if (constraints_[node].empty()) return;
  Quaterniond relative = restRotation_[node].conjugate() * localRotation_[node];
  for (const Limit& limit : constraints_[node]) {
    relative = projectOntoConstraint(limit.constraint, limit.boneAxis, relative);
  }
  localRotation_[node] = (restRotation_[node] * relative).normalized();
}

double MultiTree::maxConstraintViolation() const {
  double worst = 0.0;
  for (int node = 0; node < nodeCount(); ++node) {
    const Quaterniond relative = restRotation_[node].conjugate() * localRotation_[node];
    for (const Limit& limit : constraints_[node]) {
      worst = std::max(worst, constraintViolation(limit.constraint, limit.boneAxis, relative));
    }
  }
  return worst;
}

}  // namespace rigforge
