#include "assimp_animation.hpp"

#include <assimp/anim.h>
#include <assimp/scene.h>

#include <cmath>
#include <type_traits>
#include <unordered_set>

namespace rigforge::assimp_detail {

namespace {

constexpr double kDefaultTicksPerSecond = 25.0;  // Assimp's documented default when a file gives none

// Keys dropped or merged over an import, each kind reported once.
struct KeyRepairs {
  int mergedKeys = 0;         // keys at the time of the previous key, which they replaced
  int backwardKeys = 0;       // keys earlier than the previous key, dropped
  int nonFiniteKeys = 0;      // keys with a NaN or infinite time or value, dropped
  int zeroQuaternions = 0;    // rotation keys of zero length, dropped
  int unknownChannels = 0;    // channels naming no node
  int duplicateChannels = 0;  // second channel of the same node in one animation
  int meshChannels = 0;       // mesh and morph-mesh channels, not imported
  int defaultedRates = 0;     // animations with mTicksPerSecond 0, read at 25 ticks per second
};

Vec3 valueOf(const aiVectorKey& key) { return toVec3(key.mValue); }
Quat valueOf(const aiQuatKey& key) { return toQuat(key.mValue); }

bool finite(const Vec3& value) { return value.allFinite(); }
bool finite(const Quat& value) { return value.coeffs().allFinite(); }

template <typename Value, typename Key>
Track<Value> convertKeys(const Key* keys, unsigned count, double ticksPerSecond, KeyRepairs& repairs) {
  Track<Value> track;
  track.interpolation = Interpolation::kLinear;
  track.times.reserve(count);
  track.values.reserve(count);
  for (unsigned k = 0; k < count; ++k) {
    const float time = static_cast<float>(keys[k].mTime / ticksPerSecond);
    Value value = valueOf(keys[k]);
    if (!std::isfinite(time) || !finite(value)) {
      ++repairs.nonFiniteKeys;
      continue;
    }
    if constexpr (std::is_same_v<Value, Quat>) {
      if (value.norm() < 1e-12f) {
        ++repairs.zeroQuaternions;
        continue;
      }
      value.normalize();
    }
    if (!track.times.empty() && time <= track.times.back()) {
      if (time == track.times.back()) {
        track.values.back() = value;
        ++repairs.mergedKeys;
      } else {
        ++repairs.backwardKeys;
      }
      continue;
    }
    track.times.push_back(time);
    track.values.push_back(value);
  }
  return track;
}

std::string uniqueClipName(std::string name, int index, std::unordered_set<std::string>& taken) {
  if (name.empty()) name = "clip" + std::to_string(index);
  std::string unique = name;
  for (int suffix = 1; taken.contains(unique); ++suffix) unique = name + "_" + std::to_string(suffix);
  taken.insert(unique);
  return unique;
}

void reportRepairs(ImportContext& context, const KeyRepairs& repairs) {
  const auto note = [&](int count, const std::string& text) {
    if (count > 0) context.warn(std::to_string(count) + " " + text);
  };
  note(repairs.mergedKeys, "animation keys shared a time with the previous key and replaced it");
  note(repairs.backwardKeys, "animation keys went back in time and were dropped");
  note(repairs.nonFiniteKeys, "animation keys had a NaN or infinite time or value and were dropped");
  note(repairs.zeroQuaternions, "rotation keys were zero quaternions and were dropped");
  note(repairs.unknownChannels, "animation channels named no node and were ignored");
  note(repairs.duplicateChannels, "animation channels repeated a node already animated and were ignored");
  note(repairs.meshChannels, "mesh or morph animation channels were not imported (not supported)");
  note(repairs.defaultedRates, "animations gave 0 ticks per second and were read at 25");
}

}  // namespace

void buildClips(ImportContext& context) {
  const aiScene& scene = context.scene;
  KeyRepairs repairs;
  std::unordered_set<std::string> taken;
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    const aiAnimation* animation = scene.mAnimations[a];
    if (animation == nullptr) continue;
    double ticksPerSecond = animation->mTicksPerSecond;
    if (!(ticksPerSecond > 0.0) || !std::isfinite(ticksPerSecond)) {
      ticksPerSecond = kDefaultTicksPerSecond;
      ++repairs.defaultedRates;
    }
    AnimationClip clip;
    clip.name = uniqueClipName(toString(animation->mName), static_cast<int>(a), taken);
    clip.skeleton = 0;
    repairs.meshChannels += static_cast<int>(animation->mNumMeshChannels + animation->mNumMorphMeshChannels);
    std::unordered_set<int> animated;
    for (unsigned c = 0; c < animation->mNumChannels; ++c) {
      const aiNodeAnim* channel = animation->mChannels[c];
      if (channel == nullptr) continue;
      const auto joint = context.nodes.jointOfOriginalName.find(toString(channel->mNodeName));
      if (joint == context.nodes.jointOfOriginalName.end()) {
        ++repairs.unknownChannels;
        continue;
      }
      if (!animated.insert(joint->second).second) {
        ++repairs.duplicateChannels;
        continue;
      }
      JointTracks tracks;
      tracks.joint = joint->second;
      tracks.translation =
          convertKeys<Vec3>(channel->mPositionKeys, channel->mNumPositionKeys, ticksPerSecond, repairs);
      tracks.rotation =
          convertKeys<Quat>(channel->mRotationKeys, channel->mNumRotationKeys, ticksPerSecond, repairs);
      tracks.scale =
          convertKeys<Vec3>(channel->mScalingKeys, channel->mNumScalingKeys, ticksPerSecond, repairs);
      if (tracks.translation.empty() && tracks.rotation.empty() && tracks.scale.empty()) continue;
      clip.tracks.push_back(std::move(tracks));
    }
    context.character.clips.push_back(std::move(clip));
  }
  reportRepairs(context, repairs);
}

}  // namespace rigforge::assimp_detail
