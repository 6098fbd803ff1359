#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <optional>

#include "multi_mode.hpp"
#include "multi_tree.hpp"

namespace rigforge {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kTinyLength = 1e-12;

// FABRIK with several end effectors on the tree of an armature's chains (Aristidou, Chrysanthou & Lasenby
// 2016). The forward stage walks from the effectors to the tree roots: each joint's new position is the
// weighted centroid of the positions proposed by its targets and by its children's sub-trees (weights: the
// chain weights × target position weights below them). The backward stage walks from the roots outwards,
// keeps each root in place and turns every joint so that its children point at their forward-stage positions:
// the minimal rotation for one child (so the joint keeps its twist), the best-fit rotation (Kabsch) at a
// sub-base with several. Bone lengths and the rigid layout of a sub-base's children are exact by
// construction, joint limits are projected as each joint is turned, and rotations are what gets stored.
class MultiFabrikMode final : public MultiModeSolver {
 public:
  Status bind(const Skeleton& skeleton, const IkArmature& armature) override {
    if (Status status = tree_.bind(skeleton, armature); !status) return status;
    const int n = tree_.nodeCount();
    chainWeight_.assign(armature.chains.size(), 0.0);
    for (size_t c = 0; c < armature.chains.size(); ++c) chainWeight_[c] = armature.chains[c].chain.weight;
    weight_.assign(n, 0.0);
    ownWeight_.assign(n, 0.0);
    ownSum_.assign(n, Vector3d::Zero());
    proposed_.assign(n, Vector3d::Zero());
    orientation_.assign(n, std::nullopt);
    return {};
  }

  Result<int> solve(Pose& pose, std::span<const IkTarget> targets,
                    const SolveParameters& parameters) override {
    tree_.load(pose);
    gatherTargets(targets);
    double previous = error(targets);
    int iterations = 0;
    if (!converged(targets, parameters)) {
      while (iterations < parameters.maxIterations) {
        forwardStage();
        backwardStage();
        ++iterations;
        if (converged(targets, parameters)) break;
        const double current = error(targets);
        if (previous - current < parameters.minProgress) break;
        previous = current;
      }
    }
    tree_.store(pose);
    return iterations;
  }

 private:
  void gatherTargets(std::span<const IkTarget> targets) {
    const int n = tree_.nodeCount();
    for (int node = 0; node < n; ++node) {
      ownWeight_[node] = 0.0;
      ownSum_[node].setZero();
      orientation_[node].reset();
    }
    for (int c = 0; c < tree_.chainCount(); ++c) {
      const double w = chainWeight_[c] * targets[c].positionWeight;
      const int effector = tree_.effectorNode(c);
      if (chainWeight_[c] > 0.0 && targets[c].orientation) {
        orientation_[effector] = targets[c].orientation->cast<double>().normalized();
      }
      if (w <= 0.0) continue;
      ownWeight_[effector] += w;
      ownSum_[effector] += w * targets[c].position.cast<double>();
    }
    for (int node = n - 1; node >= 0; --node) {
      weight_[node] = ownWeight_[node];
      for (const int child : tree_.children(node)) weight_[node] += weight_[child];
    }
  }

  void forwardStage() {
    for (int node = tree_.nodeCount() - 1; node >= 0; --node) {
      Vector3d sum = ownSum_[node];
      double total = ownWeight_[node];
      for (const int child : tree_.children(node)) {
        if (weight_[child] <= 0.0) continue;
        Vector3d towards = tree_.position(node) - proposed_[child];
        double length = towards.norm();
        if (length < kTinyLength) {
          towards = tree_.position(node) - tree_.position(child);
          length = towards.norm();
        }
        const Vector3d direction = length < kTinyLength ? Vector3d::Zero() : Vector3d(towards / length);
        sum += weight_[child] * (proposed_[child] + tree_.boneLength(child) * direction);
        total += weight_[child];
      }
      proposed_[node] = total > 0.0 ? Vector3d(sum / total) : tree_.position(node);
    }
  }

  void backwardStage() {
    for (int node = 0; node < tree_.nodeCount(); ++node) {
      tree_.updateNode(node);
      if (tree_.locked(node)) continue;
      if (orientation_[node]) {
        tree_.rotateWorld(node, *orientation_[node] * tree_.worldRotation(node).conjugate());
      } else if (std::optional<Quaterniond> turn = childrenTurn(node)) {
        tree_.rotateWorld(node, *turn);
      }
      tree_.applyConstraints(node);
      tree_.updateNode(node);
    }
  }

  // The model-space rotation that points `node`'s weighted children at their forward-stage positions.
  std::optional<Quaterniond> childrenTurn(int node) const {
    Matrix3d correlation = Matrix3d::Zero();
    Vector3d currentSum = Vector3d::Zero();
    Vector3d wantedSum = Vector3d::Zero();
    int voters = 0;
    for (const int child : tree_.children(node)) {
      if (weight_[child] <= 0.0 || tree_.boneLength(child) < kTinyLength) continue;
      const Vector3d current = tree_.childOffset(child);
      const Vector3d towards = proposed_[child] - tree_.position(node);
      if (current.norm() < kTinyLength || towards.norm() < kTinyLength) continue;
      const Vector3d wanted = towards.normalized() * current.norm();
      correlation += weight_[child] * current * wanted.transpose();
      currentSum += weight_[child] * current;
      wantedSum += weight_[child] * wanted;
      ++voters;
    }
    if (voters == 0) return std::nullopt;
    if (voters > 1) {
      const Eigen::JacobiSVD<Matrix3d> svd(correlation, Eigen::ComputeFullU | Eigen::ComputeFullV);
      if (svd.singularValues()(1) > 1e-9 * svd.singularValues()(0)) {
        Matrix3d fix = Matrix3d::Identity();
        fix(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
        return Quaterniond(Matrix3d(svd.matrixV() * fix * svd.matrixU().transpose())).normalized();
      }
    }
    if (currentSum.norm() < kTinyLength || wantedSum.norm() < kTinyLength) return std::nullopt;
    return Quaterniond::FromTwoVectors(currentSum, wantedSum);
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
  std::vector<double> chainWeight_;
  std::vector<double> weight_;      // per node: target weight in its sub-tree
  std::vector<double> ownWeight_;   // per node: weight of the targets on the node itself
  std::vector<Vector3d> ownSum_;    // per node: weighted sum of those target positions, model space
  std::vector<Vector3d> proposed_;  // per node: forward-stage position, model space, metres
  std::vector<std::optional<Quaterniond>> orientation_;  // per node: the effector orientation wanted
};

}  // namespace

std::unique_ptr<MultiModeSolver> createMultiFabrikMode() { return std::make_unique<MultiFabrikMode>(); }

}  // namespace rigforge
