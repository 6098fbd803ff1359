#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "multi_mode.hpp"
#include "multi_tree.hpp"
#include "rotation_vector.hpp"

namespace rigforge {
namespace {

using Eigen::AngleAxisd;
using Eigen::MatrixXd;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;
using ik_detail::fromRotationVector;
using ik_detail::toRotationVector;

constexpr double kProjectorRegularisation = 1e-9;  // metres², against a rank-deficient J·Jᵀ
constexpr int kStallSteps = 3;                     // steps without progress before the solve stops

// One damped least-squares Jacobian over every chain of an armature: 6 rows per chain (position, and
// orientation when its target has one, each scaled by √(chain weight × target weight)) against 3 model-space
// rotation columns per tree joint, so a shared spine joint answers to every chain below it at once. The step
// is Δθ = Jᵀ(JJᵀ + λ²I)⁻¹e + (I − J⁺J)z: the damped solution for the targets plus the secondary task z (a
// pull of each joint towards the reference pose, gain `nullSpaceGain`) projected into the Jacobian's null
// space (Choi & Ko 2000). Errors are clamped to a quarter of each chain's reach, the step to `maxStepAngle`
// per joint, and limits are projected after each step (Hauser's clamping).
class JacobianMode final : public MultiModeSolver {
 public:
  Status bind(const Skeleton& skeleton, const IkArmature& armature) override {
    if (Status status = tree_.bind(skeleton, armature); !status) return status;
    settings_ = armature.settings;
    const int chains = tree_.chainCount();
    const int columns = 3 * tree_.nodeCount();
    chainWeight_.assign(chains, 0.0);
    for (int c = 0; c < chains; ++c) chainWeight_[c] = armature.chains[c].chain.weight;
    jacobian_ = MatrixXd::Zero(6 * chains, columns);
    normal_ = MatrixXd::Zero(6 * chains, 6 * chains);
    error_ = VectorXd::Zero(6 * chains);
    rhs_ = VectorXd::Zero(6 * chains);
    multipliers_ = VectorXd::Zero(6 * chains);
    secondary_ = VectorXd::Zero(columns);
    step_ = VectorXd::Zero(columns);
    // Sized by one factorization here (assigning a size-constructed LDLT reads its uninitialized info flag).
    factor_.compute(MatrixXd::Identity(6 * chains, 6 * chains));
    reach_.assign(chains, 0.0);
    reference_.assign(tree_.nodeCount(), Quaterniond::Identity());
    setReferencePose(Pose::rest(skeleton));
    return {};
  }

  void setReferencePose(const Pose& reference) override {
    // The tree reads the reference's rotations in its own node order; `solve` reloads the real pose.
    tree_.load(reference);
    for (int node = 0; node < tree_.nodeCount(); ++node) reference_[node] = tree_.localRotation(node);
  }

  Result<int> solve(Pose& pose, std::span<const IkTarget> targets,
                    const SolveParameters& parameters) override {
    tree_.load(pose);
    measureReach();
    double best = error(targets);
    int iterations = 0;
    int stalled = 0;
    if (!converged(targets, parameters)) {
      while (iterations < parameters.maxIterations) {
        step(targets);
        ++iterations;
        if (converged(targets, parameters)) break;
        // The null-space pull may cost a little error in one step: stop after a few steps without progress.
        const double current = error(targets);
        stalled = best - current < parameters.minProgress ? stalled + 1 : 0;
        if (stalled >= kStallSteps) break;
        best = std::min(best, current);
      }
    }
    tree_.store(pose);
    return iterations;
  }

 private:
  void measureReach() {
    for (int c = 0; c < tree_.chainCount(); ++c) {
      reach_[c] = 0.0;
      for (const int node : tree_.path(c)) reach_[c] += tree_.boneLength(node);
    }
  }

  void step(std::span<const IkTarget> targets) {
    jacobian_.setZero();
    error_.setZero();
    for (int c = 0; c < tree_.chainCount(); ++c) {
      if (chainWeight_[c] <= 0.0) continue;
      const IkTarget& target = targets[c];
      const int row = 6 * c;
      const int effector = tree_.effectorNode(c);
      const double positionScale = std::sqrt(chainWeight_[c] * target.positionWeight);
      const double orientationScale =
          target.orientation ? std::sqrt(chainWeight_[c] * target.orientationWeight) : 0.0;
      Vector3d positionError = target.position.cast<double>() - tree_.position(effector);
      const double limit = 0.25 * reach_[c];
      if (positionError.norm() > limit && limit > 0.0) positionError *= limit / positionError.norm();
      error_.segment<3>(row) = positionScale * positionError;
      if (target.orientation) {
        Vector3d turn =
            toRotationVector(target.orientation->cast<double>() * tree_.worldRotation(effector).conjugate());
        if (turn.norm() > settings_.maxStepAngle) turn *= settings_.maxStepAngle / turn.norm();
        error_.segment<3>(row + 3) = orientationScale * turn;
      }
      for (const int node : tree_.path(c)) {
        if (tree_.locked(node)) continue;
        const Vector3d lever = tree_.position(effector) - tree_.position(node);
        for (int axis = 0; axis < 3; ++axis) {
          jacobian_.block<3, 1>(row, 3 * node + axis) = positionScale * Vector3d::Unit(axis).cross(lever);
          jacobian_(row + 3 + axis, 3 * node + axis) = orientationScale;
        }
      }
    }
    secondary_.setZero();
    if (settings_.nullSpaceGain > 0.0) {
      for (int node = 0; node < tree_.nodeCount(); ++node) {
        if (tree_.locked(node)) continue;
        const Quaterniond& above = tree_.parentWorldRotation(node);
        const Quaterniond towards =
            above * reference_[node] * tree_.localRotation(node).conjugate() * above.conjugate();
        secondary_.segment<3>(3 * node) = settings_.nullSpaceGain * toRotationVector(towards);
      }
    }
    normal_.noalias() = jacobian_ * jacobian_.transpose();
    normal_.diagonal().array() += settings_.damping * settings_.damping;
    factor_.compute(normal_);
    multipliers_ = factor_.solve(error_);
    step_.noalias() = jacobian_.transpose() * multipliers_;
    if (settings_.nullSpaceGain > 0.0) {
      // (I − J⁺J)z with the undamped pseudo-inverse (regularised only against rank loss), so that the pull
      // does not leak into the targets' directions.
      normal_.noalias() = jacobian_ * jacobian_.transpose();
      normal_.diagonal().array() += kProjectorRegularisation;
      factor_.compute(normal_);
      rhs_.noalias() = jacobian_ * secondary_;
      multipliers_ = factor_.solve(rhs_);
      step_ += secondary_;
      step_.noalias() -= jacobian_.transpose() * multipliers_;
    }

    double largest = 0.0;
    for (int node = 0; node < tree_.nodeCount(); ++node) {
      largest = std::max(largest, step_.segment<3>(3 * node).norm());
    }
    if (!std::isfinite(largest)) return;
    if (largest > settings_.maxStepAngle) step_ *= settings_.maxStepAngle / largest;
    for (int node = 0; node < tree_.nodeCount(); ++node) {
      if (tree_.locked(node)) continue;
      tree_.rotateWorld(node, fromRotationVector(step_.segment<3>(3 * node)));
      tree_.applyConstraints(node);
    }
    tree_.updateAll();
  }

  bool converged(std::span<const IkTarget> targets, const SolveParameters& parameters) const {
    for (int c = 0; c < tree_.chainCount(); ++c) {
      if (chainWeight_[c] <= 0.0) continue;
      const int effector = tree_.effectorNode(c);
      if ((tree_.position(effector) - targets[c].position.cast<double>()).norm() > parameters.tolerance) {
        return false;
      }
      if (targets[c].orientation &&
          tree_.worldRotation(effector).angularDistance(targets[c].orientation->cast<double>()) >
              parameters.orientationTolerance) {
        return false;
      }
    }
    return true;
  }

  double error(std::span<const IkTarget> targets) const {
    double total = 0.0;
    for (int c = 0; c < tree_.chainCount(); ++c) {
      if (chainWeight_[c] <= 0.0) continue;
      const int effector = tree_.effectorNode(c);
      total += chainWeight_[c] * targets[c].positionWeight *
               (tree_.position(effector) - targets[c].position.cast<double>()).norm();
      if (targets[c].orientation) {
        total += chainWeight_[c] * targets[c].orientationWeight *
                 tree_.worldRotation(effector).angularDistance(targets[c].orientation->cast<double>());
      }
    }
    return total;
  }

  MultiTree tree_;
  ArmatureSettings settings_;
  std::vector<double> chainWeight_;
  std::vector<double> reach_;           // per chain: bone lengths from its tree root to its effector, metres
  std::vector<Quaterniond> reference_;  // per node: local rotation of the reference pose
  MatrixXd jacobian_;                   // 6·chains × 3·nodes
  MatrixXd normal_;                     // JJᵀ + λ²I, 6·chains square
  VectorXd error_, rhs_, multipliers_;  // 6·chains
  VectorXd secondary_, step_;           // 3·nodes, model-space rotation vectors, radians
  Eigen::LDLT<MatrixXd> factor_;
};

}  // namespace

std::unique_ptr<MultiModeSolver> createJacobianMode() { return std::make_unique<JacobianMode>(); }

}  // namespace rigforge
