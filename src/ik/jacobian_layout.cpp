#include "jacobian_layout.hpp"

#include <algorithm>
#include <cmath>

#include "rotation_vector.hpp"

namespace rigforge {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using ik_detail::fromRotationVector;
using ik_detail::toRotationVector;

bool isUniform(const Vec3& scale) {
  const float tolerance = 1e-6f * scale.cwiseAbs().maxCoeff();
  return std::abs(scale.x() - scale.y()) <= tolerance && std::abs(scale.x() - scale.z()) <= tolerance;
}

}  // namespace

void JacobianLayout::build(const ChainState& state, const Skeleton& skeleton) {
  joints_.assign(state.size(), JacobianJoint{});
  columns_ = 0;
  skeletonJoints_.resize(state.size());
  for (int i = 0; i < state.size(); ++i) skeletonJoints_[i] = state.skeletonJoint(i);
  ancestors_.clear();
  for (int joint = skeleton.parents[skeletonJoints_[0]]; joint != kNoParent;
       joint = skeleton.parents[joint]) {
    ancestors_.insert(ancestors_.begin(), joint);
  }
  scales_.assign(state.size(), Vector3d::Ones());
  nonUniform_ = false;
  for (int i = 0; i < state.size(); ++i) {
    JacobianJoint& joint = joints_[i];
    joint.firstColumn = columns_;
    for (const JointConstraint& constraint : state.constraints(i)) {
      if (constraint.kind != ConstraintKind::kHinge) continue;
      joint.columnCount = 1;
      joint.hingeAxis = constraint.axis.cast<double>().normalized();
      joint.minAngle = constraint.minAngle;
      joint.maxAngle = constraint.maxAngle;
      break;
    }
    columns_ += joint.columnCount;
  }
}

void JacobianLayout::loadScales(const Pose& pose) {
  nonUniform_ = false;
  for (int joint : ancestors_) nonUniform_ = nonUniform_ || !isUniform(pose.local[joint].scale);
  for (int joint : skeletonJoints_) nonUniform_ = nonUniform_ || !isUniform(pose.local[joint].scale);
  if (!nonUniform_) return;
  baseLinear_.setIdentity();
  for (int joint : ancestors_) {
    const Transform& local = pose.local[joint];
    baseLinear_ = baseLinear_ * local.rotation.cast<double>().normalized().toRotationMatrix() *
                  local.scale.cast<double>().asDiagonal();
  }
  for (size_t i = 0; i < skeletonJoints_.size(); ++i) {
    scales_[i] = pose.local[skeletonJoints_[i]].scale.cast<double>();
  }
}

Vector3d JacobianLayout::axis(const ChainState& state, int i, int c) const {
  if (joints_[i].columnCount == 1) {
    return state.parentWorldRotation(i) * (state.restRotation(i) * joints_[i].hingeAxis);
  }
  return Vector3d::Unit(c);
}

double JacobianLayout::hingeAngle(const ChainState& state, int i) const {
  Quaterniond relative = state.restRotation(i).conjugate() * state.localRotation(i);
  if (relative.w() < 0.0) relative.coeffs() = -relative.coeffs();
  return 2.0 * std::atan2(relative.vec().dot(joints_[i].hingeAxis), relative.w());
}

void JacobianLayout::fill(const ChainState& state, int rows, double positionWeight, double orientationWeight,
                          const Eigen::VectorXi& dropped, JacobianMatrix& jacobian) const {
  const Vector3d& effector = state.effectorPosition();
  Eigen::Matrix3d parentLinear = baseLinear_;  // non-uniform case: model linear frame of joint i's parent
  Eigen::Matrix3d parentInverse = Eigen::Matrix3d::Identity();
  if (nonUniform_ && std::abs(baseLinear_.determinant()) > 1e-18) parentInverse = baseLinear_.inverse();
  for (int i = 0; i < jointCount(); ++i) {
    const JacobianJoint& joint = joints_[i];
    const Vector3d lever = effector - state.position(i);
    // In the parent's linear frame the subtree turns rigidly about b (the axis in the parent's rotation
    // frame): the effector moves by M·(b × M⁻¹·lever).
    const bool exact = nonUniform_ && std::abs(parentLinear.determinant()) > 1e-18;
    const Vector3d leverInParent = exact ? Vector3d(parentInverse * lever) : lever;
    for (int c = 0; c < joint.columnCount; ++c) {
      const int column = joint.firstColumn + c;
      if (dropped[column] != 0) {
        jacobian.col(column).setZero();
        continue;
      }
      const Vector3d a = axis(state, i, c);
      if (exact) {
        const Vector3d b = state.parentWorldRotation(i).conjugate() * a;
        jacobian.col(column).head<3>() = positionWeight * (parentLinear * b.cross(leverInParent));
      } else {
        jacobian.col(column).head<3>() = positionWeight * a.cross(lever);
      }
      if (rows == 6) {
        jacobian.col(column).tail<3>() = orientationWeight * a;
      } else {
        jacobian.col(column).tail<3>().setZero();
      }
    }
    if (nonUniform_) {
      parentLinear = parentLinear * state.localRotation(i).toRotationMatrix() * scales_[i].asDiagonal();
      if (std::abs(parentLinear.determinant()) > 1e-18) parentInverse = parentLinear.inverse();
    }
  }
}

void JacobianLayout::apply(ChainState& state, const Eigen::VectorXd& step) const {
  for (int i = 0; i < jointCount(); ++i) {
    const JacobianJoint& joint = joints_[i];
    Vector3d rotation;
    if (joint.columnCount == 1) {
      rotation = step[joint.firstColumn] * axis(state, i, 0);
    } else {
      rotation = step.segment<3>(joint.firstColumn);
    }
    if (rotation.squaredNorm() == 0.0) continue;
    // A model-space turn about the joint becomes a turn in its parent's frame, applied before the local
    // rotation. The parent frame is read before any joint is updated, so every step uses the same frames.
    const Vector3d inParent = state.parentWorldRotation(i).conjugate() * rotation;
    state.setLocalRotation(i, fromRotationVector(inParent) * state.localRotation(i));
  }
  state.updateFrom(0);
}

double JacobianLayout::largestJointAngle(const Eigen::VectorXd& step) const {
  double largest = 0.0;
  for (const JacobianJoint& joint : joints_) {
    const double angle = joint.columnCount == 1 ? std::abs(step[joint.firstColumn])
                                                : step.segment<3>(joint.firstColumn).norm();
    largest = std::max(largest, angle);
  }
  return largest;
}

bool JacobianLayout::markPinnedHinges(const ChainState& state, const Eigen::VectorXd& step, double slack,
                                      Eigen::VectorXi& dropped) const {
  bool marked = false;
  for (int i = 0; i < jointCount(); ++i) {
    const JacobianJoint& joint = joints_[i];
    if (joint.columnCount != 1 || dropped[joint.firstColumn] != 0) continue;
    const double angle = hingeAngle(state, i);
    const double delta = step[joint.firstColumn];
    if ((angle >= joint.maxAngle - slack && delta > 0.0) ||
        (angle <= joint.minAngle + slack && delta < 0.0)) {
      dropped[joint.firstColumn] = 1;
      marked = true;
    }
  }
  return marked;
}

int taskError(const ChainState& state, const IkTarget& target, double maxPositionStep,
              double maxOrientationStep, TaskVector& error) {
  Vector3d position = target.position.cast<double>() - state.effectorPosition();
  const double distance = position.norm();
  if (distance > maxPositionStep) position *= maxPositionStep / distance;
  error.head<3>() = target.positionWeight * position;
  if (!target.orientation) {
    error.tail<3>().setZero();
    return 3;
  }
  const Quaterniond wanted = target.orientation->cast<double>().normalized();
  Vector3d rotation = toRotationVector(wanted * state.effectorRotation().conjugate());
  const double angle = rotation.norm();
  if (angle > maxOrientationStep) rotation *= maxOrientationStep / angle;
  error.tail<3>() = target.orientationWeight * rotation;
  return 6;
}

void straightenTowards(ChainState& state, const Vector3d& point) {
  const Vector3d towards = point - state.position(0);
  if (towards.squaredNorm() < 1e-24) return;
  const Vector3d direction = towards.normalized();
  for (int i = 0; i + 1 < state.size(); ++i) {
    const Vector3d bone = state.position(i + 1) - state.position(i);
    if (bone.squaredNorm() < 1e-24) continue;
    state.rotateWorld(i, Quaterniond::FromTwoVectors(bone, direction));
  }
}

void orientEffector(ChainState& state, const Quaterniond& orientation) {
  const int effector = state.effector();
  state.rotateWorld(effector, orientation.normalized() * state.effectorRotation().conjugate());
}

}  // namespace rigforge
