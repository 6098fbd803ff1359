#include "rigforge/retarget/clip_foot_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/retarget/foot_contacts.hpp"
#include "rigforge/retarget/rest_alignment.hpp"

namespace rigforge {

namespace {

// One span per contact run of `track`, on `joint`, at the frame times `times`.
void appendContactRuns(const FootContactTrack& track, const std::vector<float>& times, LimbLabel leg,
                       int joint, std::vector<FootContactSpan>& spans) {
  const size_t frames = std::min(track.contact.size(), times.size());
  size_t frame = 0;
  while (frame < frames) {
    if (!track.contact[frame]) {
      ++frame;
      continue;
    }
    const size_t first = frame;
    while (frame < frames && track.contact[frame]) ++frame;
    spans.push_back({leg, joint, times[first], times[frame - 1]});
  }
}

}  // namespace

Result<ClipFootContacts> clipFootContacts(const Character& character, int clipIndex) {
  if (clipIndex < 0 || clipIndex >= static_cast<int>(character.clips.size())) {
    return makeError(ErrorCode::kUsage,
                     "expected a clip index below " + std::to_string(character.clips.size()) + ", found " +
                         std::to_string(clipIndex),
                     character.source.file);
  }
  const AnimationClip& played = character.clips[static_cast<size_t>(clipIndex)];
  Result<ArmatureAnalysis> analysis = analyzeArmature(character, played.skeleton);
  if (!analysis) return analysis.error();

  const Skeleton& skeleton = character.skeletons[static_cast<size_t>(played.skeleton)];
  const float fps = played.estimatedFps() > 0.0f ? played.estimatedFps() : 30.0f;
  const int frameCount = std::max(1, static_cast<int>(std::lround(played.duration() * fps)) + 1);
  std::vector<float> times(frameCount);
  std::vector<std::vector<Vec3>> positions(frameCount);
  for (int frame = 0; frame < frameCount; ++frame) {
    times[frame] = played.startTime() + static_cast<float>(frame) / fps;
    positions[frame] = computeJointPositions(skeleton, samplePose(skeleton, played, times[frame]));
  }
  ClipFootContacts contacts;
  contacts.height = analysis->frame.height;
  const Vec3 up = snappedUp(analysis->frame);
  for (const LimbLabel label : {LimbLabel::kLegL, LimbLabel::kLegR}) {
    const int leg = analysis->limbs.find(label);
    if (leg < 0) continue;
    const int foot = analysis->limbs.limbs[static_cast<size_t>(leg)].effector();
    std::vector<Vec3> track(frameCount);
    for (int frame = 0; frame < frameCount; ++frame) track[frame] = positions[frame][foot];
    const FootContactTrack planted =
        detectFootContacts(track, times, up, analysis->frame.height, ContactOptions{});
    appendContactRuns(planted, times, label, foot, contacts.spans);
  }
  return contacts;
}

}  // namespace rigforge
