// Turns glTF animations into clips: one track per (node, path) channel, key times checked, rotations unit.
#include <cmath>
#include <unordered_set>

#include "gltf_accessors.hpp"
#include "gltf_read.hpp"

namespace rigforge::gltf {

namespace {

Result<Interpolation> interpolationOf(const std::string& name, const std::string& file,
                                      const std::string& where) {
  if (name == "LINEAR" || name.empty()) return Interpolation::kLinear;
  if (name == "STEP") return Interpolation::kStep;
  if (name == "CUBICSPLINE") return Interpolation::kCubicSpline;
  return makeError(ErrorCode::kInvalidData, "expected LINEAR, STEP or CUBICSPLINE, found '" + name + "'",
                   file, where + ".interpolation");
}

// Reads one sampler into `track`; Value is Vec3 (translation, scale) or Quat (rotation).
template <typename Value>
Status readTrack(ReadContext& context, const tinygltf::AnimationSampler& sampler, const std::string& where,
                 Track<Value>& track) {
  Result<Interpolation> interpolation = interpolationOf(sampler.interpolation, context.file, where);
  if (!interpolation) return interpolation.error();
  Result<AccessorData<float>> input =
      readFloatAccessor(context.model, sampler.input, {TINYGLTF_TYPE_SCALAR}, context.file, where + ".input");
  if (!input) return input.error();
  for (size_t k = 1; k < input->values.size(); ++k) {
    if (!(input->values[k] > input->values[k - 1])) {
      return makeError(ErrorCode::kInvalidData,
                       "expected strictly increasing key times, found " + std::to_string(input->values[k]) +
                           " after " + std::to_string(input->values[k - 1]) + " at key " + std::to_string(k),
                       context.file, where + ".input");
    }
  }
  constexpr bool isRotation = std::is_same_v<Value, Quat>;
  Result<AccessorData<float>> output =
      readFloatAccessor(context.model, sampler.output, {isRotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3},
                        context.file, where + ".output");
  if (!output) return output.error();
  const size_t perKey = *interpolation == Interpolation::kCubicSpline ? 3 : 1;
  if (output->count != input->count * perKey) {
    return makeError(ErrorCode::kInvalidData,
                     "expected " + std::to_string(input->count * perKey) + " output values for " +
                         std::to_string(input->count) + " " + toString(*interpolation) + " keys, found " +
                         std::to_string(output->count),
                     context.file, where + ".output");
  }
  track.interpolation = *interpolation;
  track.times = std::move(input->values);
  track.values.resize(output->count);
  for (size_t v = 0; v < output->count; ++v) {
    const float* value = output->element(v);
    if constexpr (isRotation) {
      Quat rotation(value[3], value[0], value[1], value[2]);
      const bool isKeyValue = perKey == 1 || v % 3 == 1;
      if (isKeyValue) {
        if (!(rotation.norm() > 1e-6f)) {
          return makeError(ErrorCode::kInvalidData,
                           "expected unit quaternions, found one of length 0 at element " + std::to_string(v),
                           context.file, where + ".output");
        }
        rotation.normalize();
      }
      track.values[v] = rotation;
    } else {
      track.values[v] = Vec3(value[0], value[1], value[2]);
    }
  }
  return {};
}

}  // namespace

Status readAnimations(ReadContext& context) {
  const tinygltf::Model& model = context.model;
  int morphChannels = 0;
  std::unordered_set<std::string> clipNames;
  for (size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& animation = model.animations[a];
    AnimationClip clip;
    clip.skeleton = 0;
    clip.name = animation.name.empty() ? "animation_" + std::to_string(a) : animation.name;
    for (int k = 1; clipNames.count(clip.name) != 0; ++k) {
      clip.name = (animation.name.empty() ? "animation_" + std::to_string(a) : animation.name) + "_" +
                  std::to_string(k);
    }
    if (!animation.name.empty() && clip.name != animation.name) {
      context.warn(jsonIndex("animations", a) + ": duplicate animation name '" + animation.name +
                   "' renamed to '" + clip.name + "'");
    }
    clipNames.insert(clip.name);
    for (size_t c = 0; c < animation.channels.size(); ++c) {
      const tinygltf::AnimationChannel& channel = animation.channels[c];
      const std::string where = jsonIndex("animations", a) + "." + jsonIndex("channels", c);
      if (channel.target_path == "weights") {
        ++morphChannels;
        continue;
      }
      if (channel.target_path != "translation" && channel.target_path != "rotation" &&
          channel.target_path != "scale") {
        context.warn(where + ": dropped a channel with target path '" + channel.target_path + "'");
        continue;
      }
      if (channel.target_node < 0) {
        context.warn(where + ": dropped a channel without a target node");
        continue;
      }
      if (static_cast<size_t>(channel.target_node) >= model.nodes.size()) {
        return makeError(ErrorCode::kInvalidData,
                         "expected a node index below " + std::to_string(model.nodes.size()) + ", found " +
                             std::to_string(channel.target_node),
                         context.file, where + ".target.node");
      }
      if (channel.sampler < 0 || static_cast<size_t>(channel.sampler) >= animation.samplers.size()) {
        return makeError(ErrorCode::kInvalidData,
                         "expected a sampler index below " + std::to_string(animation.samplers.size()) +
                             ", found " + std::to_string(channel.sampler),
                         context.file, where + ".sampler");
      }
      const tinygltf::AnimationSampler& sampler = animation.samplers[static_cast<size_t>(channel.sampler)];
      const std::string samplerWhere =
          jsonIndex("animations", a) + "." + jsonIndex("samplers", static_cast<size_t>(channel.sampler));
      JointTracks& tracks = clip.tracksFor(context.nodeToJoint[static_cast<size_t>(channel.target_node)]);
      const bool duplicate = (channel.target_path == "translation" && !tracks.translation.empty()) ||
                             (channel.target_path == "rotation" && !tracks.rotation.empty()) ||
                             (channel.target_path == "scale" && !tracks.scale.empty());
      if (duplicate) {
        context.warn(where + ": dropped a second channel for the same node and path");
        continue;
      }
      Status status =
          channel.target_path == "rotation"
              ? readTrack(context, sampler, samplerWhere, tracks.rotation)
              : readTrack(context, sampler, samplerWhere,
                          channel.target_path == "translation" ? tracks.translation : tracks.scale);
      if (!status) return status;
    }
    std::erase_if(clip.tracks, [](const JointTracks& tracks) {
      return tracks.translation.empty() && tracks.rotation.empty() && tracks.scale.empty();
    });
    if (clip.tracks.empty()) {
      context.warn(jsonIndex("animations", a) + " ('" + clip.name +
                   "'): dropped, it has no translation, rotation or scale channel");
      continue;
    }
    context.character.clips.push_back(std::move(clip));
  }
  if (morphChannels > 0) {
    context.warn("dropped " + std::to_string(morphChannels) + " morph-weight animation channel(s)");
  }
  return {};
}

}  // namespace rigforge::gltf
