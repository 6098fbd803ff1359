#pragma once

#include <string>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/editor/command.hpp"
#include "rigforge/editor/pose_keys.hpp"
#include "rigforge/ik/ik_armature.hpp"

namespace rigforge::editor {

// Adds an IK chain to a character's armature (DocumentCharacter::ik). The chain is checked against the
// first skeleton (validateChain); its name must be new among the character's chains.
class AddIkChain : public Command {
 public:
  AddIkChain(CharacterId id, IkChain chain) : id_(id), chain_(std::move(chain)) {}
  std::string label() const override { return "Add IK chain " + chain_.name; }
  Status apply(Document& document) override;
  void revert(Document& document) override;

 private:
  CharacterId id_;
  IkChain chain_;
};

// Removes chain `index` of a character's armature.
class RemoveIkChain : public Command {
 public:
  RemoveIkChain(CharacterId id, int index) : id_(id), index_(index) {}
  std::string label() const override { return "Remove IK chain"; }
  Status apply(Document& document) override;
  void revert(Document& document) override;

 private:
  CharacterId id_;
  int index_;
  ArmatureChain removed_;
  std::vector<int> previousOrder_;
};

// Replaces chain `index` (its solver, settings, weight, joint limits); `what` names the edit, and
// successive edits of the same chain and `what` fold into one undo step (a slider drag).
class SetIkChain : public Command {
 public:
  SetIkChain(CharacterId id, int index, IkChain chain, std::string what)
      : id_(id), index_(index), chain_(std::move(chain)), what_(std::move(what)) {}
  std::string label() const override { return what_; }
  Status apply(Document& document) override;
  void revert(Document& document) override;
  bool absorb(const Command& next) override;

 private:
  CharacterId id_;
  int index_;
  IkChain chain_;
  std::string what_;
  IkChain previous_;
};

// How a character's chains solve together (sequential, multi-FABRIK, Jacobian, priority).
class SetIkMode : public Command {
 public:
  SetIkMode(CharacterId id, ArmatureMode mode) : id_(id), mode_(mode) {}
  std::string label() const override { return std::string("IK mode ") + toString(mode_); }
  Status apply(Document& document) override;
  void revert(Document& document) override;

 private:
  CharacterId id_;
  ArmatureMode mode_;
  ArmatureMode previous_ = ArmatureMode::kSequential;
};

// A chain from `rootName` to `effectorName` on the character's first skeleton, named "<root> > <effector>",
// solved by `solver`; the error names the joint that is missing or not below the root.
Result<IkChain> makeEditorChain(const DocumentCharacter& character, const std::string& rootName,
                                const std::string& effectorName, SolverKind solver);

// One IK drag step: the character's shown pose at `timeSeconds` with chain `dragged` moved towards
// `targetWorld` (world space, metres: the character's placement is taken off) and every other chain held
// where its effector is, solved together by the armature. Returns the new local transforms of every chain
// joint, to key with SetPoseKeys, and in `reached` the dragged effector's world position after the solve.
Result<std::vector<JointKey>> solveIkDrag(const DocumentCharacter& character, int dragged,
                                          const Vec3& targetWorld, float timeSeconds,
                                          Vec3* reached = nullptr);

// The shown pose of a character at a time: its shown clip sampled (when that clip animates the first
// skeleton), else the rest pose.
Pose shownPose(const DocumentCharacter& character, float timeSeconds);

}  // namespace rigforge::editor
