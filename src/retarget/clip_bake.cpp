#include "rigforge/retarget/clip_bake.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge {

std::vector<float> retargetFrameTimes(const AnimationClip& clip, float fps) {
  if (fps > 0.0f) {
    const float start = clip.startTime();
    const float duration = clip.duration();
    const int count = static_cast<int>(std::ceil(duration * fps - 1e-4f)) + 1;
    std::vector<float> times(static_cast<size_t>(std::max(count, 1)));
    for (int k = 0; k < count; ++k)
      times[static_cast<size_t>(k)] = std::min(start + static_cast<float>(k) / fps, start + duration);
    return times;
  }
  const std::vector<float>* densest = nullptr;
  for (const JointTracks& tracks : clip.tracks) {
    for (const std::vector<float>* times :
         {&tracks.translation.times, &tracks.rotation.times, &tracks.scale.times}) {
      if (!densest || times->size() > densest->size()) densest = times;
    }
  }
  if (!densest || densest->empty()) return {0.0f};
  return *densest;
}

Character withRetargetedClip(Character target, AnimationClip clip, bool keepTargetClips) {
  const std::string name = clip.name;
  const std::string skeletonName = target.skeletons[static_cast<size_t>(clip.skeleton)].name;
  if (keepTargetClips) {
    const int existing = target.findClip(name);
    if (existing >= 0) {
      target.clips[static_cast<size_t>(existing)] = std::move(clip);
    } else {
      target.clips.push_back(std::move(clip));
    }
  } else {
    target.clips.clear();
    target.clips.push_back(std::move(clip));
  }
  target.source.conversions.push_back("Retargeted clip '" + name + "' onto skeleton '" + skeletonName + "'.");
  return target;
}

}  // namespace rigforge
