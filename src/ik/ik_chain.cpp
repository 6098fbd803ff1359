#include "rigforge/ik/ik_chain.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge {

Result<IkChain> makeChain(const Skeleton& skeleton, std::string_view rootName,
                          std::string_view effectorName) {
  const int root = skeleton.findJoint(rootName);
  if (root < 0) {
    return makeError(ErrorCode::kUsage,
                     "expected a joint named \"" + std::string(rootName) + "\", found none", skeleton.name,
                     "chain root");
  }
  const int effector = skeleton.findJoint(effectorName);
  if (effector < 0) {
    return makeError(ErrorCode::kUsage,
                     "expected a joint named \"" + std::string(effectorName) + "\", found none",
                     skeleton.name, "chain effector");
  }
  IkChain chain;
  chain.name = std::string(rootName) + ":" + std::string(effectorName);
  for (int joint = effector; joint != kNoParent; joint = skeleton.parents[joint]) {
    chain.joints.push_back(joint);
    if (joint == root) {
      std::reverse(chain.joints.begin(), chain.joints.end());
      return chain;
    }
  }
  return makeError(ErrorCode::kUsage,
                   "expected \"" + std::string(effectorName) + "\" to lie below \"" + std::string(rootName) +
                       "\", found it on another branch",
                   skeleton.name, "chain " + chain.name);
}

Status validateChain(const Skeleton& skeleton, const IkChain& chain) {
  const std::string place = "chain " + (chain.name.empty() ? std::string("(unnamed)") : chain.name);
  if (chain.joints.empty()) {
    return makeError(ErrorCode::kUsage, "expected at least one joint, found none", skeleton.name, place);
  }
  for (size_t i = 0; i < chain.joints.size(); ++i) {
    const int joint = chain.joints[i];
    if (joint < 0 || joint >= skeleton.jointCount()) {
      return makeError(ErrorCode::kUsage,
                       "expected joint indices in [0, " + std::to_string(skeleton.jointCount()) +
                           "), found " + std::to_string(joint),
                       skeleton.name, place + " joint " + std::to_string(i));
    }
    if (i > 0 && skeleton.parents[joint] != chain.joints[i - 1]) {
      return makeError(ErrorCode::kUsage,
                       "expected \"" + skeleton.jointNames[chain.joints[i - 1]] +
                           "\" to be the parent of \"" + skeleton.jointNames[joint] +
                           "\" (joints root first, one branch), found them not parent and child",
                       skeleton.name, place + " joint " + std::to_string(i));
    }
  }
  if (!std::isfinite(chain.weight) || chain.weight < 0.0f) {
    return makeError(ErrorCode::kUsage, "expected a finite weight ≥ 0, found " + std::to_string(chain.weight),
                     skeleton.name, place + " weight");
  }
  for (size_t c = 0; c < chain.constraints.size(); ++c) {
    const JointConstraint& constraint = chain.constraints[c];
    if (std::find(chain.joints.begin(), chain.joints.end(), constraint.joint) == chain.joints.end()) {
      return makeError(
          ErrorCode::kUsage,
          "expected a constraint on a joint of the chain, found joint " + std::to_string(constraint.joint),
          skeleton.name, place + " constraint " + std::to_string(c));
    }
    const Status status = validateConstraint(constraint);
    if (!status) {
      Error error = status.error();
      error.file = skeleton.name;
      error.location = place + " constraint " + std::to_string(c) + " " + error.location;
      return error;
    }
  }
  return {};
}

}  // namespace rigforge
