#include "foot_contact_markers.hpp"

#include <algorithm>
#include <cmath>

#include "rigforge/armature/armature_analysis.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/retarget/foot_contacts.hpp"

namespace rigforge::cli {

namespace {

const Vec4 kLeftFootColor(1.0f, 0.25f, 0.75f, 1.0f);  // display RGBA: magenta
const Vec4 kRightFootColor(0.2f, 0.9f, 0.45f, 1.0f);  // display RGBA: green

// Markers for each contact run of `track`, on `joint`, at the frame times `times`.
void appendContactRuns(const FootContactTrack& track, const std::vector<float>& times, int joint,
                       float radius, const Vec4& color, std::vector<JointMarkerSpan>& markers) {
  const size_t frames = std::min(track.contact.size(), times.size());
  size_t frame = 0;
  while (frame < frames) {
    if (!track.contact[frame]) {
      ++frame;
      continue;
    }
    const size_t first = frame;
    while (frame < frames && track.contact[frame]) ++frame;
    markers.push_back({joint, times[first], times[frame - 1], radius, color});
  }
}

}  // namespace

Result<std::vector<JointMarkerSpan>> footContactMarkers(const Character& character, const std::string& clip) {
  std::vector<JointMarkerSpan> markers;
  if (character.clips.empty() || character.skeletons.empty()) return markers;
  const int clipIndex = clip.empty() ? 0 : character.findClip(clip);
  if (clipIndex < 0) {
    return makeError(ErrorCode::kUsage, "expected a clip named \"" + clip + "\", found none",
                     character.source.file, "--clip");
  }
  const AnimationClip* played = &character.clips[clipIndex];
  if (played->skeleton != 0) return markers;
  Result<ArmatureAnalysis> analysis = analyzeArmature(character, 0);
  if (!analysis) return analysis.error();

  const Skeleton& skeleton = character.skeletons.front();
  const float fps = played->estimatedFps() > 0.0f ? played->estimatedFps() : 30.0f;
  const int frameCount = std::max(1, static_cast<int>(std::lround(played->duration() * fps)) + 1);
  std::vector<float> times(frameCount);
  std::vector<std::vector<Vec3>> positions(frameCount);
  for (int frame = 0; frame < frameCount; ++frame) {
    times[frame] = played->startTime() + static_cast<float>(frame) / fps;
    positions[frame] = computeJointPositions(skeleton, samplePose(skeleton, *played, times[frame]));
  }
  const float radius = 0.025f * analysis->frame.height;
  for (const auto& [label, color] :
       {std::pair{LimbLabel::kLegL, kLeftFootColor}, std::pair{LimbLabel::kLegR, kRightFootColor}}) {
    const int leg = analysis->limbs.find(label);
    if (leg < 0) continue;
    const int foot = analysis->limbs.limbs[leg].effector();
    std::vector<Vec3> track(frameCount);
    for (int frame = 0; frame < frameCount; ++frame) track[frame] = positions[frame][foot];
    const FootContactTrack contacts =
        detectFootContacts(track, times, analysis->frame.up, analysis->frame.height, ContactOptions{});
    appendContactRuns(contacts, times, foot, radius, color, markers);
  }
  return markers;
}

}  // namespace rigforge::cli
