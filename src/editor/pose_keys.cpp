#include "rigforge/editor/pose_keys.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge::editor {
namespace {

constexpr float kKeyTimeTolerance = 5e-4f;  // seconds: keys closer than this are the same key

template <typename Value>
Value poseKeysZero();
template <>
Vec3 poseKeysZero<Vec3>() {
  return Vec3::Zero();
}
template <>
Quat poseKeysZero<Quat>() {
  return Quat(0.0f, 0.0f, 0.0f, 0.0f);
}

// The clip a key edit of `character` goes into: its shown clip, or nullptr when it shows its rest pose.
AnimationClip* poseKeysShownClip(DocumentCharacter& character) {
  if (character.clip < 0 || character.clip >= static_cast<int>(character.character.clips.size()))
    return nullptr;
  return &character.character.clips[static_cast<size_t>(character.clip)];
}

// Saves the tracks of `joints` (once per joint) before an edit changes them.
void poseKeysRemember(const AnimationClip& clip, int joint, std::vector<JointTracks>& previous,
                      std::vector<bool>& had) {
  for (const JointTracks& saved : previous) {
    if (saved.joint == joint) return;
  }
  const JointTracks* tracks = clip.findTracks(joint);
  JointTracks copy = tracks != nullptr ? *tracks : JointTracks{};
  copy.joint = joint;
  previous.push_back(std::move(copy));
  had.push_back(tracks != nullptr);
}

void poseKeysRestore(AnimationClip& clip, const std::vector<JointTracks>& previous,
                     const std::vector<bool>& had) {
  for (size_t i = 0; i < previous.size(); ++i) {
    const int joint = previous[i].joint;
    std::erase_if(clip.tracks, [joint](const JointTracks& tracks) { return tracks.joint == joint; });
    if (had[i]) clip.tracks.push_back(previous[i]);
  }
  std::sort(clip.tracks.begin(), clip.tracks.end(),
            [](const JointTracks& a, const JointTracks& b) { return a.joint < b.joint; });
}

Error poseKeysNotOpen(CharacterId id) {
  return makeError(ErrorCode::kUsage,
                   "expected an open character with a skeleton, found id " + std::to_string(id));
}

}  // namespace

template <typename Value>
int setTrackKey(Track<Value>& track, float timeSeconds, const Value& value) {
  const auto at = std::lower_bound(track.times.begin(), track.times.end(), timeSeconds - kKeyTimeTolerance);
  const int index = static_cast<int>(at - track.times.begin());
  const bool cubic = track.interpolation == Interpolation::kCubicSpline;
  if (at != track.times.end() && std::abs(*at - timeSeconds) <= kKeyTimeTolerance) {
    track.values[static_cast<size_t>(cubic ? 3 * index + 1 : index)] = value;
    return index;
  }
  track.times.insert(at, timeSeconds);
  if (cubic) {
    const auto where = track.values.begin() + 3 * index;
    track.values.insert(where, {poseKeysZero<Value>(), value, poseKeysZero<Value>()});
  } else {
    track.values.insert(track.values.begin() + index, value);
  }
  return index;
}

template <typename Value>
bool eraseTrackKey(Track<Value>& track, float timeSeconds) {
  const auto at = std::lower_bound(track.times.begin(), track.times.end(), timeSeconds - kKeyTimeTolerance);
  if (at == track.times.end() || std::abs(*at - timeSeconds) > kKeyTimeTolerance) return false;
  const long index = at - track.times.begin();
  track.times.erase(at);
  if (track.interpolation == Interpolation::kCubicSpline) {
    track.values.erase(track.values.begin() + 3 * index, track.values.begin() + 3 * index + 3);
  } else {
    track.values.erase(track.values.begin() + index);
  }
  return true;
}

template int setTrackKey<Vec3>(Track<Vec3>&, float, const Vec3&);
template int setTrackKey<Quat>(Track<Quat>&, float, const Quat&);
template bool eraseTrackKey<Vec3>(Track<Vec3>&, float);
template bool eraseTrackKey<Quat>(Track<Quat>&, float);

Status SetPoseKeys::apply(Document& document) {
  DocumentCharacter* character = document.find(id_);
  if (character == nullptr || character->character.skeletons.empty()) return poseKeysNotOpen(id_);
  const Skeleton& skeleton = character->character.skeletons[0];
  for (const JointKey& key : keys_) {
    if (key.joint < 0 || key.joint >= skeleton.jointCount() || !isFinite(key.local)) {
      return makeError(ErrorCode::kUsage, "expected keys of joints of " + character->character.name +
                                              " with finite transforms, found joint " +
                                              std::to_string(key.joint));
    }
  }
  previousShownClip_ = character->clip;
  AnimationClip* clip = poseKeysShownClip(*character);
  createdClip_ = clip == nullptr || clip->skeleton != 0;
  if (createdClip_) {
    AnimationClip& made = character->character.clips.emplace_back();
    made.name = "pose";
    made.skeleton = 0;
    character->clip = static_cast<int>(character->character.clips.size()) - 1;
    clip = &made;
  }
  previousTracks_.clear();
  hadTracks_.clear();
  for (const JointKey& key : keys_) {
    poseKeysRemember(*clip, key.joint, previousTracks_, hadTracks_);
    JointTracks& tracks = clip->tracksFor(key.joint);
    setTrackKey(tracks.rotation, time_, key.local.rotation.normalized());
    setTrackKey(tracks.translation, time_, key.local.translation);
  }
  return {};
}

void SetPoseKeys::revert(Document& document) {
  DocumentCharacter* character = document.find(id_);
  if (character == nullptr) return;
  if (createdClip_) {
    character->character.clips.pop_back();
  } else if (AnimationClip* clip = poseKeysShownClip(*character); clip != nullptr) {
    poseKeysRestore(*clip, previousTracks_, hadTracks_);
  }
  character->clip = previousShownClip_;
}

bool SetPoseKeys::absorb(const Command& next) {
  const auto* same = dynamic_cast<const SetPoseKeys*>(&next);
  if (same == nullptr || same->id_ != id_ || std::abs(same->time_ - time_) > kKeyTimeTolerance ||
      same->what_ != what_ || same->createdClip_) {
    return false;
  }
  // `next` was applied over this one: keep this command's saved tracks (they predate both) and add those of
  // joints only `next` touched, so that one revert undoes the two.
  for (size_t i = 0; i < same->previousTracks_.size(); ++i) {
    const int joint = same->previousTracks_[i].joint;
    const bool known = std::any_of(previousTracks_.begin(), previousTracks_.end(),
                                   [joint](const JointTracks& saved) { return saved.joint == joint; });
    if (!known) {
      previousTracks_.push_back(same->previousTracks_[i]);
      hadTracks_.push_back(same->hadTracks_[i]);
    }
  }
  for (const JointKey& key : same->keys_) {
    auto existing =
        std::find_if(keys_.begin(), keys_.end(), [&](const JointKey& k) { return k.joint == key.joint; });
    if (existing != keys_.end()) {
      existing->local = key.local;
    } else {
      keys_.push_back(key);
    }
  }
  return true;
}

Status DeleteKeys::apply(Document& document) {
  DocumentCharacter* character = document.find(id_);
  if (character == nullptr) return poseKeysNotOpen(id_);
  AnimationClip* clip = poseKeysShownClip(*character);
  if (clip == nullptr) {
    return makeError(ErrorCode::kUsage,
                     "expected a clip shown on " + character->character.name + " to delete keys from");
  }
  previousTracks_.clear();
  hadTracks_.clear();
  bool erased = false;
  for (int joint : joints_) {
    if (clip->findTracks(joint) == nullptr) continue;
    poseKeysRemember(*clip, joint, previousTracks_, hadTracks_);
    JointTracks& tracks = clip->tracksFor(joint);
    erased = eraseTrackKey(tracks.rotation, time_) || erased;
    erased = eraseTrackKey(tracks.translation, time_) || erased;
    erased = eraseTrackKey(tracks.scale, time_) || erased;
    if (tracks.rotation.empty() && tracks.translation.empty() && tracks.scale.empty()) {
      std::erase_if(clip->tracks, [joint](const JointTracks& each) { return each.joint == joint; });
    }
  }
  if (!erased) {
    poseKeysRestore(*clip, previousTracks_, hadTracks_);
    return makeError(ErrorCode::kUsage,
                     "expected a key at " + std::to_string(time_) + " s on the selected joints, found none");
  }
  return {};
}

void DeleteKeys::revert(Document& document) {
  DocumentCharacter* character = document.find(id_);
  if (character == nullptr) return;
  if (AnimationClip* clip = poseKeysShownClip(*character); clip != nullptr) {
    poseKeysRestore(*clip, previousTracks_, hadTracks_);
  }
}

}  // namespace rigforge::editor
