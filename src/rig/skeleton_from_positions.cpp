#include "skeleton_from_positions.hpp"

#include <cmath>
#include <unordered_set>

namespace rigforge {
namespace {

// A model-space orientation whose +Y is `along` (unit) and whose +Z is the model's +Z made orthogonal to it
// (the model's +X when the bone runs along Z).
Mat3 orientationAlong(const Vec3& along) {
  Vec3 z = Vec3::UnitZ() - Vec3::UnitZ().dot(along) * along;
  Vec3 x;
  if (z.norm() > 1e-3f) {
    z.normalize();
    x = along.cross(z);
  } else {
    x = Vec3::UnitX() - Vec3::UnitX().dot(along) * along;
    x.normalize();
    z = x.cross(along);
  }
  Mat3 frame;
  frame.col(0) = x.normalized();
  frame.col(1) = along;
  frame.col(2) = z.normalized();
  return frame;
}

Error inputError(const std::string& message, const std::string& place) {
  return makeError(ErrorCode::kInvalidData, message, {}, place);
}

}  // namespace

Result<SkeletonFromPositions> skeletonFromPositions(const std::vector<std::string>& names,
                                                    const std::vector<int>& parents,
                                                    const std::vector<Vec3>& positions,
                                                    const std::vector<int>& primaryChild) {
  const int count = static_cast<int>(names.size());
  if (parents.size() != names.size() || positions.size() != names.size() ||
      (!primaryChild.empty() && primaryChild.size() != names.size())) {
    return inputError("expected as many parents and positions as names, found " +
                          std::to_string(parents.size()) + " and " + std::to_string(positions.size()) +
                          " for " + std::to_string(count),
                      "joints");
  }
  std::unordered_set<std::string> seen;
  for (int j = 0; j < count; ++j) {
    const std::string place = "joint " + std::to_string(j);
    if (names[j].empty() || !seen.insert(names[j]).second) {
      return inputError("expected a unique non-empty name, found \"" + names[j] + "\"", place);
    }
    if (!positions[j].allFinite()) return inputError("expected a finite position", place);
    if (!primaryChild.empty() && (primaryChild[j] < -1 || primaryChild[j] >= count)) {
      return inputError("expected a primary child in [-1, " + std::to_string(count) + "), found " +
                            std::to_string(primaryChild[j]),
                        place);
    }
    if (parents[j] < kNoParent || parents[j] >= count || parents[j] == j) {
      return inputError(
          "expected a parent in [-1, " + std::to_string(count) + "), found " + std::to_string(parents[j]),
          place);
    }
  }
  // Parent-before-child order: the given one when it already is, else breadth first from the roots.
  std::vector<std::vector<int>> children(count);
  bool ordered = true;
  for (int j = 0; j < count; ++j) {
    if (parents[j] != kNoParent) children[parents[j]].push_back(j);
    ordered = ordered && parents[j] < j;
  }
  std::vector<int> order;
  if (ordered) {
    for (int j = 0; j < count; ++j) order.push_back(j);
  } else {
    for (int j = 0; j < count; ++j) {
      if (parents[j] == kNoParent) order.push_back(j);
    }
    for (size_t at = 0; at < order.size(); ++at) {
      for (const int child : children[order[at]]) order.push_back(child);
    }
  }
  if (static_cast<int>(order.size()) != count) {
    return inputError("expected the parents to form a forest, found a cycle", "joints");
  }

  SkeletonFromPositions result;
  result.newIndexOf.assign(count, -1);
  std::vector<Mat3> world(count, Mat3::Identity());
  for (const int j : order) {
    int towards = -1;
    if (!primaryChild.empty() && primaryChild[j] >= 0) {
      towards = primaryChild[j];
    } else if (!children[j].empty()) {
      towards = children[j].front();
    }
    const int parent = parents[j];
    const Mat3 parentWorld = parent == kNoParent ? Mat3::Identity() : world[parent];
    Vec3 along = towards >= 0 ? Vec3(positions[towards] - positions[j]) : Vec3::Zero();
    world[j] = along.norm() > 1e-6f ? orientationAlong(along.normalized()) : parentWorld;
    Transform rest;
    const Vec3 offset = parent == kNoParent ? positions[j] : Vec3(positions[j] - positions[parent]);
    rest.translation = parentWorld.transpose() * offset;
    rest.rotation = Quat(parentWorld.transpose() * world[j]).normalized();
    const int newParent = parent == kNoParent ? kNoParent : result.newIndexOf[parent];
    result.newIndexOf[j] = result.skeleton.addJoint(names[j], newParent, rest);
  }
  return result;
}

}  // namespace rigforge
