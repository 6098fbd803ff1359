#pragma once

#include <memory>

#include "rigforge/core/result.hpp"
#include "rigforge/editor/command.hpp"
#include "rigforge/editor/gizmo.hpp"

namespace rigforge::editor {

// A gizmo drag on one joint as it began: where the joint and its parent were (world space, the character's
// placement included) and whether the edit keys the shown clip at `time` (a clip is shown) or moves the
// rest pose (the rest pose is shown).
struct JointEditStart {
  CharacterId character = kNoCharacter;
  int joint = -1;
  float time = 0.0f;       // seconds on the shown clip
  bool keyed = false;      // true: SetPoseKeys at `time`; false: SetJointRest
  Transform parentWorld;   // world space, metres: the parent's transform (the placement for a root)
  Transform localAtPress;  // the joint's local transform at the press, parent space
  Transform worldAtPress;  // the joint's world transform at the press
};

// The joint's world transform in the shown pose at `timeSeconds` (placement included).
Transform shownJointWorld(const DocumentCharacter& character, int joint, float timeSeconds);

// Starts a gizmo edit of `joint` of the character's first skeleton. Fails on a joint it does not have.
Result<JointEditStart> beginJointEdit(const DocumentCharacter& character, int joint, float timeSeconds);

// The command that puts the joint where the drag's `delta` (from the press) asks: a SetPoseKeys named
// "Move joint" on a shown clip, a SetJointRest otherwise; successive ones of a drag fold into one undo step.
std::unique_ptr<Command> jointEditCommand(const JointEditStart& start, const GizmoDelta& delta);

}  // namespace rigforge::editor
