#include "chain_state.hpp"

#include <algorithm>
#include <cmath>

#include "rotation_vector.hpp"

namespace rigforge {
namespace {

using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

Matrix4d matrixOf(const Transform& transform) {
  Matrix4d m = Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = transform.rotation.cast<double>().normalized().toRotationMatrix() *
                            transform.scale.cast<double>().asDiagonal();
  m.topRightCorner<3, 1>() = transform.translation.cast<double>();
  return m;
}

bool isUniform(const Vector3d& scale) {
  const double tolerance = 1e-7 * std::abs(scale.x());
  return std::abs(scale.y() - scale.x()) <= tolerance && std::abs(scale.z() - scale.x()) <= tolerance;
}

bool sameTransform(const Transform& a, const Transform& b) {
  return a.translation == b.translation && a.rotation.coeffs() == b.rotation.coeffs() && a.scale == b.scale;
}

}  // namespace

Status ChainState::bind(const Skeleton& skeleton, const IkChain& chain) {
  if (Status status = validateChain(skeleton, chain); !status) return status;
  const size_t n = chain.joints.size();
  joints_ = chain.joints;
  jointCount_ = skeleton.jointCount();
  ancestors_.clear();
  for (int joint = skeleton.parents[joints_.front()]; joint != kNoParent; joint = skeleton.parents[joint]) {
    ancestors_.push_back(joint);
  }
  std::reverse(ancestors_.begin(), ancestors_.end());
  ancestorPose_.assign(ancestors_.size(), Transform{});
  baseLoaded_ = false;

  localTranslation_.assign(n, Vector3d::Zero());
  localScale_.assign(n, Vector3d::Ones());
  localRotation_.assign(n, Quaterniond::Identity());
  restRotation_.resize(n);
  linear_.assign(n, Matrix3d::Identity());
  worldScale_.assign(n, 1.0);
  worldRotation_.assign(n, Quaterniond::Identity());
  position_.assign(n, Vector3d::Zero());
  boneLength_.assign(n, 0.0);
  boneAxis_.assign(n, Vector3d::UnitY());
  constraints_.assign(n, {});
  for (size_t i = 0; i < n; ++i) {
    const Transform& rest = skeleton.restPose[joints_[i]];
    restRotation_[i] = rest.rotation.cast<double>().normalized();
    if (i + 1 < n) {
      const Transform& child = skeleton.restPose[joints_[i + 1]];
      const Vector3d offset = rest.scale.cast<double>().cwiseProduct(child.translation.cast<double>());
      if (offset.norm() > 1e-9) boneAxis_[i] = offset.normalized();
    }
  }
  for (const JointConstraint& constraint : chain.constraints) {
    const auto at = std::find(joints_.begin(), joints_.end(), constraint.joint);
    constraints_[at - joints_.begin()].push_back(constraint);
  }
  constrained_ = !chain.constraints.empty();
  return {};
}

void ChainState::load(const Pose& pose) {
  loadBase(pose);
  uniform_ = baseUniform_;
  for (int i = 0; i < size(); ++i) {
    const Transform& local = pose.local[joints_[i]];
    localTranslation_[i] = local.translation.cast<double>();
    localScale_[i] = local.scale.cast<double>();
    localRotation_[i] = local.rotation.cast<double>().normalized();
    uniform_ = uniform_ && isUniform(localScale_[i]);
  }
  updateFrom(0);
  reach_ = 0.0;
  for (int i = 0; i + 1 < size(); ++i) {
    boneLength_[i] = (position_[i + 1] - position_[i]).norm();
    reach_ += boneLength_[i];
  }
  boneLength_.back() = 0.0;
}

void ChainState::loadBase(const Pose& pose) {
  bool same = baseLoaded_;
  for (size_t a = 0; same && a < ancestors_.size(); ++a) {
    same = sameTransform(ancestorPose_[a], pose.local[ancestors_[a]]);
  }
  if (same) return;
  baseFrame_ = Matrix4d::Identity();
  baseRotation_ = Quaterniond::Identity();
  baseScale_ = 1.0;
  baseUniform_ = true;
  for (size_t a = 0; a < ancestors_.size(); ++a) {
    const Transform& local = pose.local[ancestors_[a]];
    ancestorPose_[a] = local;
    baseFrame_ = baseFrame_ * matrixOf(local);
    baseRotation_ = baseRotation_ * local.rotation.cast<double>().normalized();
    const Vector3d scale = local.scale.cast<double>();
    baseUniform_ = baseUniform_ && isUniform(scale);
    baseScale_ *= scale.x();
  }
  baseRotation_.normalize();
  baseLoaded_ = true;
}

void ChainState::store(Pose& pose) const {
  for (int i = 0; i < size(); ++i) {
    pose.local[joints_[i]].rotation = localRotation_[i].cast<float>().normalized();
  }
}

void ChainState::setLocalRotation(int i, const Quaterniond& rotation) {
  localRotation_[i] = ik_detail::unitQuaternion(rotation);
}

void ChainState::rotateWorld(int i, const Quaterniond& delta) {
  const Quaterniond& parent = parentWorldRotation(i);
  localRotation_[i] = ik_detail::unitQuaternion(parent.conjugate() * delta * parent * localRotation_[i]);
  updateFrom(i);
}

void ChainState::updateFrom(int i) {
  if (uniform_) {
    updateSimilarFrom(i);
  } else {
    updateAffineFrom(i);
  }
}

void ChainState::updateSimilarFrom(int i) {
  // The parent's frame is carried in locals rather than read back from the arrays just written: reading a
  // quaternion the previous step stored stalls on store forwarding.
  Quaterniond parentRotation = parentWorldRotation(i);
  double parentScale = i == 0 ? baseScale_ : worldScale_[i - 1];
  Vector3d parentPosition = i == 0 ? Vector3d(baseFrame_.topRightCorner<3, 1>()) : position_[i - 1];
  for (int j = i; j < size(); ++j) {
    parentPosition += parentScale * (parentRotation * localTranslation_[j]);
    parentRotation = parentRotation * localRotation_[j];
    parentScale *= localScale_[j].x();
    position_[j] = parentPosition;
    worldRotation_[j] = parentRotation;
    worldScale_[j] = parentScale;
  }
}

void ChainState::updateAffineFrom(int i) {
  for (int j = i; j < size(); ++j) {
    const Matrix3d& parentLinear = j == 0 ? Matrix3d(baseFrame_.topLeftCorner<3, 3>()) : linear_[j - 1];
    const Vector3d parentPosition = j == 0 ? Vector3d(baseFrame_.topRightCorner<3, 1>()) : position_[j - 1];
    position_[j] = parentPosition + parentLinear * localTranslation_[j];
    linear_[j] = parentLinear * localRotation_[j].toRotationMatrix() * localScale_[j].asDiagonal();
    worldRotation_[j] = parentWorldRotation(j) * localRotation_[j];
  }
}

void ChainState::applyConstraints(int i) {
  if (constraints_[i].empty()) return;
  Quaterniond relative = restRotation_[i].conjugate() * localRotation_[i];
  for (const JointConstraint& constraint : constraints_[i]) {
    relative = projectOntoConstraint(constraint, boneAxis_[i], relative);
  }
  localRotation_[i] = (restRotation_[i] * relative).normalized();
}

double ChainState::maxConstraintViolation() const {
  double worst = 0.0;
  for (int i = 0; i < size(); ++i) {
    const Quaterniond relative = restRotation_[i].conjugate() * localRotation_[i];
    for (const JointConstraint& constraint : constraints_[i]) {
      worst = std::max(worst, constraintViolation(constraint, boneAxis_[i], relative));
    }
  }
  return worst;
}

Status ChainState::checkInputs(const Pose& pose, const IkTarget& target) const {
  if (joints_.empty()) {
    return makeError(ErrorCode::kUsage, "expected a solver bound to a chain, found it unbound", {}, "solve");
  }
  if (pose.jointCount() != jointCount_) {
    return makeError(ErrorCode::kUsage,
                     "expected a pose of " + std::to_string(jointCount_) + " joints, found " +
                         std::to_string(pose.jointCount()),
                     {}, "solve pose");
  }
  return validateTarget(target);
}

SolveResult ChainState::measure(const IkTarget& target, const SolveParameters& parameters,
                                int iterations) const {
  SolveResult result;
  result.iterations = iterations;
  result.positionError = (effectorPosition() - target.position.cast<double>()).norm();
  if (target.orientation) {
    result.orientationError = effectorRotation().angularDistance(target.orientation->cast<double>());
  }
  result.converged = result.positionError <= parameters.tolerance &&
                     (!target.orientation || result.orientationError <= parameters.orientationTolerance);
  result.reachable =
      (target.position.cast<double>() - position_.front()).norm() <= reach_ + parameters.tolerance;
  return result;
}

double ChainState::weightedError(const IkTarget& target) const {
  double error = target.positionWeight * (effectorPosition() - target.position.cast<double>()).norm();
  if (target.orientation) {
    error +=
        target.orientationWeight * effectorRotation().angularDistance(target.orientation->cast<double>());
  }
  return error;
}

}  // namespace rigforge
