#include "rigforge/core/skeleton.hpp"

#include <cmath>
#include <unordered_map>

#include "rigforge/core/coordinate_limit.hpp"

namespace rigforge {

int Skeleton::addJoint(std::string jointName, int parent, const Transform& rest) {
  jointNames.push_back(std::move(jointName));
  parents.push_back(parent);
  restPose.push_back(rest);
  return jointCount() - 1;
}

int Skeleton::findJoint(std::string_view jointName) const {
  for (int joint = 0; joint < jointCount(); ++joint) {
    if (jointNames[joint] == jointName) return joint;
  }
  return -1;
}

std::vector<int> Skeleton::children(int joint) const {
  std::vector<int> result;
  for (int child = joint + 1; child < jointCount(); ++child) {
    if (parents[child] == joint) result.push_back(child);
  }
  return result;
}

int Skeleton::depth(int joint) const {
  int result = 0;
  for (int parent = parents[joint]; parent != kNoParent; parent = parents[parent]) ++result;
  return result;
}

Status Skeleton::validate() const {
  const auto fail = [this](int joint, const std::string& what) {
    const std::string where = joint < static_cast<int>(jointNames.size())
                                  ? "joint " + std::to_string(joint) + " '" + jointNames[joint] + "'"
                                  : "joint " + std::to_string(joint);
    return makeError(ErrorCode::kInvalidData, what, {}, "skeleton '" + name + "' " + where);
  };
  if (jointNames.size() != parents.size() || restPose.size() != parents.size()) {
    return makeError(ErrorCode::kInvalidData,
                     "expected as many names and rest transforms as joints, found " +
                         std::to_string(jointNames.size()) + " names, " + std::to_string(restPose.size()) +
                         " rest transforms, " + std::to_string(parents.size()) + " joints",
                     {}, "skeleton '" + name + "'");
  }
  std::unordered_map<std::string_view, int> seen;
  for (int joint = 0; joint < jointCount(); ++joint) {
    if (parents[joint] != kNoParent && (parents[joint] < 0 || parents[joint] >= joint)) {
      return fail(joint, "expected a parent index below " + std::to_string(joint) +
                             " (parent before child), found " + std::to_string(parents[joint]));
    }
    if (jointNames[joint].empty()) return fail(joint, "expected a non-empty joint name");
    const auto [it, inserted] = seen.emplace(jointNames[joint], joint);
    if (!inserted)
      return fail(joint, "expected unique joint names, also used by joint " + std::to_string(it->second));
    const Transform& rest = restPose[joint];
    if (!isFinite(rest)) return fail(joint, "expected a finite rest transform");
    if (rest.translation.cwiseAbs().maxCoeff() > kMaxCoordinate)
      return fail(joint, "expected a rest translation within ±1e15");
    if (std::abs(rest.rotation.norm() - 1.0f) > 1e-3f) return fail(joint, "expected a unit rest rotation");
  }
  return {};
}

}  // namespace rigforge
