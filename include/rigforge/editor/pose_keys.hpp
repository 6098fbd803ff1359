#pragma once

#include <string>
#include <vector>

#include "rigforge/core/animation.hpp"
#include "rigforge/core/math.hpp"
#include "rigforge/editor/command.hpp"

namespace rigforge::editor {

// One joint's local transform to key at a time (the sequencer's "set key", an IK drag's result).
struct JointKey {
  int joint = -1;   // index into the character's first skeleton
  Transform local;  // in the parent's space, metres
};

// Writes rotation and translation keys of some joints at one time into a character's shown clip: a key at
// that time (within half a millisecond) is replaced, otherwise one is inserted in order (cubic-spline tracks
// get flat tangents). A character showing its rest pose first gets a one-key clip named "pose" of its first
// skeleton, which it then shows. Successive keys on the same character at the same time fold into one undo
// step, so a whole IK drag is undone at once. Revert restores the touched tracks exactly.
class SetPoseKeys : public Command {
 public:
  SetPoseKeys(CharacterId id, float timeSeconds, std::vector<JointKey> keys, std::string what = "Key pose")
      : id_(id), time_(timeSeconds), keys_(std::move(keys)), what_(std::move(what)) {}
  std::string label() const override { return what_; }
  Status apply(Document& document) override;
  void revert(Document& document) override;
  bool absorb(const Command& next) override;

 private:
  CharacterId id_;
  float time_;
  std::vector<JointKey> keys_;
  std::string what_;
  // What apply changed, for revert.
  bool createdClip_ = false;
  int previousShownClip_ = -1;
  std::vector<JointTracks> previousTracks_;  // the touched joints' tracks before the first apply
  std::vector<bool> hadTracks_;              // per entry of previousTracks_: the joint had tracks at all
};

// Removes the keys at one time (within half a millisecond) of some joints of a character's shown clip; a
// track left without keys is removed, so the joint falls back to its rest value there.
class DeleteKeys : public Command {
 public:
  DeleteKeys(CharacterId id, float timeSeconds, std::vector<int> joints)
      : id_(id), time_(timeSeconds), joints_(std::move(joints)) {}
  std::string label() const override { return "Delete keys"; }
  Status apply(Document& document) override;
  void revert(Document& document) override;

 private:
  CharacterId id_;
  float time_;
  std::vector<int> joints_;
  std::vector<JointTracks> previousTracks_;
  std::vector<bool> hadTracks_;
};

// Inserts or replaces the key at `timeSeconds` of a track (see SetPoseKeys); returns the key's index.
template <typename Value>
int setTrackKey(Track<Value>& track, float timeSeconds, const Value& value);
// Removes the key at `timeSeconds` (within half a millisecond); false when there is none.
template <typename Value>
bool eraseTrackKey(Track<Value>& track, float timeSeconds);

}  // namespace rigforge::editor
