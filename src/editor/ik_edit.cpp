#include "rigforge/editor/ik_edit.hpp"

#include <algorithm>

#include "rigforge/ik/armature_solver.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge::editor {
namespace {

Result<DocumentCharacter*> ikCharacter(Document& document, CharacterId id) {
  DocumentCharacter* character = document.find(id);
  if (character == nullptr || character->character.skeletons.empty()) {
    return makeError(ErrorCode::kUsage,
                     "expected an open character with a skeleton, found id " + std::to_string(id));
  }
  return character;
}

Status ikChainIndexValid(const DocumentCharacter& character, int index) {
  if (index < 0 || index >= static_cast<int>(character.ik.chains.size())) {
    return makeError(ErrorCode::kUsage, "expected an IK chain of " + character.character.name + " below " +
                                            std::to_string(character.ik.chains.size()) + ", found " +
                                            std::to_string(index));
  }
  return {};
}

}  // namespace

Status AddIkChain::apply(Document& document) {
  Result<DocumentCharacter*> character = ikCharacter(document, id_);
  if (!character) return character.error();
  if (Status status = validateChain((*character)->character.skeletons[0], chain_); !status) return status;
  for (const ArmatureChain& existing : (*character)->ik.chains) {
    if (existing.chain.name == chain_.name) {
      return makeError(ErrorCode::kUsage,
                       "expected a new IK chain, found '" + chain_.name + "' already there");
    }
  }
  (*character)->ik.chains.push_back(ArmatureChain{chain_, 0});
  (*character)->ik.order.clear();
  return {};
}

void AddIkChain::revert(Document& document) {
  if (DocumentCharacter* character = document.find(id_);
      character != nullptr && !character->ik.chains.empty()) {
    character->ik.chains.pop_back();
  }
}

Status RemoveIkChain::apply(Document& document) {
  Result<DocumentCharacter*> character = ikCharacter(document, id_);
  if (!character) return character.error();
  if (Status status = ikChainIndexValid(**character, index_); !status) return status;
  IkArmature& ik = (*character)->ik;
  removed_ = ik.chains[static_cast<size_t>(index_)];
  previousOrder_ = ik.order;
  ik.chains.erase(ik.chains.begin() + index_);
  ik.order.clear();
  return {};
}

void RemoveIkChain::revert(Document& document) {
  if (DocumentCharacter* character = document.find(id_); character != nullptr) {
    character->ik.chains.insert(character->ik.chains.begin() + index_, removed_);
    character->ik.order = previousOrder_;
  }
}

Status SetIkChain::apply(Document& document) {
  Result<DocumentCharacter*> character = ikCharacter(document, id_);
  if (!character) return character.error();
  if (Status status = ikChainIndexValid(**character, index_); !status) return status;
  if (Status status = validateChain((*character)->character.skeletons[0], chain_); !status) return status;
  IkChain& slot = (*character)->ik.chains[static_cast<size_t>(index_)].chain;
  previous_ = slot;
  slot = chain_;
  return {};
}

void SetIkChain::revert(Document& document) {
  if (DocumentCharacter* character = document.find(id_);
      character != nullptr && index_ < static_cast<int>(character->ik.chains.size())) {
    character->ik.chains[static_cast<size_t>(index_)].chain = previous_;
  }
}

bool SetIkChain::absorb(const Command& next) {
  const auto* same = dynamic_cast<const SetIkChain*>(&next);
  if (same == nullptr || same->id_ != id_ || same->index_ != index_ || same->what_ != what_) return false;
  chain_ = same->chain_;
  return true;
}

Status SetIkMode::apply(Document& document) {
  Result<DocumentCharacter*> character = ikCharacter(document, id_);
  if (!character) return character.error();
  previous_ = (*character)->ik.mode;
  (*character)->ik.mode = mode_;
  return {};
}

void SetIkMode::revert(Document& document) {
  if (DocumentCharacter* character = document.find(id_); character != nullptr) character->ik.mode = previous_;
}

Result<IkChain> makeEditorChain(const DocumentCharacter& character, const std::string& rootName,
                                const std::string& effectorName, SolverKind solver) {
  if (character.character.skeletons.empty()) {
    return makeError(ErrorCode::kUsage, "expected a character with a skeleton, found none", character.path);
  }
  Result<IkChain> chain = makeChain(character.character.skeletons[0], rootName, effectorName);
  if (!chain) return chain.error();
  chain->name = rootName + " > " + effectorName;
  chain->solver = solver;
  return chain;
}

Pose shownPose(const DocumentCharacter& character, float timeSeconds) {
  const Skeleton& skeleton = character.character.skeletons[0];
  if (character.clip >= 0 && character.clip < static_cast<int>(character.character.clips.size())) {
    const AnimationClip& clip = character.character.clips[static_cast<size_t>(character.clip)];
    if (clip.skeleton == 0) return samplePose(skeleton, clip, timeSeconds);
  }
  return Pose::rest(skeleton);
}

Result<std::vector<JointKey>> solveIkDrag(const DocumentCharacter& character, int dragged,
                                          const Vec3& targetWorld, float timeSeconds, Vec3* reached) {
  if (character.character.skeletons.empty()) {
    return makeError(ErrorCode::kUsage, "expected a character with a skeleton, found none", character.path);
  }
  if (Status status = ikChainIndexValid(character, dragged); !status) return status.error();
  const Skeleton& skeleton = character.character.skeletons[0];
  Pose pose = shownPose(character, timeSeconds);
  const std::vector<Vec3> joints = computeJointPositions(skeleton, pose);
  const size_t chains = character.ik.chains.size();
  std::vector<IkTarget> targets(chains);
  for (size_t c = 0; c < chains; ++c)
    targets[c].position = joints[character.ik.chains[c].chain.joints.back()];
  targets[static_cast<size_t>(dragged)].position = targetWorld - character.placement;
  ArmatureSolver solver;
  if (Status status = solver.bind(skeleton, character.ik); !status) return status.error();
  std::vector<SolveResult> results(chains);
  Result<ArmatureSolveSummary> summary = solver.solve(pose, targets, SolveParameters{}, results);
  if (!summary) return summary.error();
  std::vector<JointKey> keys;
  for (const ArmatureChain& entry : character.ik.chains) {
    for (int joint : entry.chain.joints) {
      const bool known =
          std::any_of(keys.begin(), keys.end(), [joint](const JointKey& key) { return key.joint == joint; });
      if (!known) keys.push_back(JointKey{joint, pose.local[static_cast<size_t>(joint)]});
    }
  }
  if (reached != nullptr) {
    const int effector = character.ik.chains[static_cast<size_t>(dragged)].chain.joints.back();
    *reached = computeJointPositions(skeleton, pose)[static_cast<size_t>(effector)] + character.placement;
  }
  return keys;
}

}  // namespace rigforge::editor
