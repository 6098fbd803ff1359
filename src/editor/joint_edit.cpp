#include "rigforge/editor/joint_edit.hpp"

#include "rigforge/editor/document_commands.hpp"
#include "rigforge/editor/ik_edit.hpp"
#include "rigforge/editor/pose_keys.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge::editor {
namespace {

// World transforms of every joint of the first skeleton in the shown pose.
std::vector<Transform> jointEditWorlds(const DocumentCharacter& character, float timeSeconds, Pose& pose) {
  const Skeleton& skeleton = character.character.skeletons[0];
  pose = shownPose(character, timeSeconds);
  std::vector<Transform> world(pose.local.size());
  Transform placement;
  placement.translation = character.placement;
  for (size_t j = 0; j < world.size(); ++j) {
    const int parent = skeleton.parents[j];
    world[j] = (parent == kNoParent ? placement : world[static_cast<size_t>(parent)]) * pose.local[j];
  }
  return world;
}

}  // namespace

Transform shownJointWorld(const DocumentCharacter& character, int joint, float timeSeconds) {
  Pose pose;
  return jointEditWorlds(character, timeSeconds, pose)[static_cast<size_t>(joint)];
}

Result<JointEditStart> beginJointEdit(const DocumentCharacter& character, int joint, float timeSeconds) {
  if (character.character.skeletons.empty() || joint < 0 ||
      joint >= character.character.skeletons[0].jointCount()) {
    return makeError(ErrorCode::kUsage, "expected a joint of " + character.character.name + ", found index " +
                                            std::to_string(joint));
  }
  const Skeleton& skeleton = character.character.skeletons[0];
  Pose pose;
  const std::vector<Transform> world = jointEditWorlds(character, timeSeconds, pose);
  JointEditStart start;
  start.character = character.id;
  start.joint = joint;
  start.time = timeSeconds;
  start.keyed =
      character.clip >= 0 && character.character.clips[static_cast<size_t>(character.clip)].skeleton == 0;
  const int parent = skeleton.parents[static_cast<size_t>(joint)];
  if (parent == kNoParent) {
    start.parentWorld.translation = character.placement;
  } else {
    start.parentWorld = world[static_cast<size_t>(parent)];
  }
  start.localAtPress =
      start.keyed ? pose.local[static_cast<size_t>(joint)] : skeleton.restPose[static_cast<size_t>(joint)];
  start.worldAtPress = world[static_cast<size_t>(joint)];
  return start;
}

std::unique_ptr<Command> jointEditCommand(const JointEditStart& start, const GizmoDelta& delta) {
  const Transform local = applyWorldDelta(start.parentWorld, start.localAtPress, delta);
  if (start.keyed) {
    return std::make_unique<SetPoseKeys>(start.character, start.time,
                                         std::vector<JointKey>{{start.joint, local}}, "Move joint");
  }
  return std::make_unique<SetJointRest>(start.character, start.joint, local);
}

}  // namespace rigforge::editor
