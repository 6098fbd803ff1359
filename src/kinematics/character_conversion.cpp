#include "rigforge/kinematics/character_conversion.hpp"

#include <cmath>

#include "rigforge/kinematics/character_transform.hpp"
#include "rigforge/kinematics/clip_resample.hpp"

namespace rigforge {
namespace {

Status keepOnlyClip(Character& character, const std::string& clipName, const std::string& file) {
  const int clip = character.findClip(clipName);
  if (clip < 0) {
    std::string available;
    for (const AnimationClip& each : character.clips)
      available += (available.empty() ? "" : ", ") + each.name;
    return makeError(ErrorCode::kUsage, "clip: expected one of [" + available + "], found '" + clipName + "'",
                     file);
  }
  AnimationClip kept = std::move(character.clips[static_cast<size_t>(clip)]);
  character.clips.clear();
  character.clips.push_back(std::move(kept));
  return {};
}

}  // namespace

Status convertCharacter(Character& character, const CharacterConversion& conversion,
                        const std::string& file) {
  if (!std::isfinite(conversion.scale) || conversion.scale <= 0.0f)
    return makeError(ErrorCode::kUsage,
                     "scale: expected a positive factor, found " + std::to_string(conversion.scale), file);
  if (!std::isfinite(conversion.fps) || conversion.fps < 0.0f)
    return makeError(ErrorCode::kUsage,
                     "fps: expected a positive frame rate, found " + std::to_string(conversion.fps), file);
  if (!conversion.clip.empty()) {
    if (Status status = keepOnlyClip(character, conversion.clip, file); !status) return status;
  }
  if (conversion.scale != 1.0f) {
    CharacterTransform change;
    change.scale = Vec3::Constant(conversion.scale);
    if (Status status = applyCharacterTransform(character, change); !status) return status;
  }
  if (conversion.fps > 0.0f) {
    for (AnimationClip& clip : character.clips) {
      Result<AnimationClip> resampled =
          resampleClip(character.skeletons[static_cast<size_t>(clip.skeleton)], clip, conversion.fps);
      if (!resampled) return resampled.error();
      clip = std::move(*resampled);
    }
  }
  return {};
}

}  // namespace rigforge
