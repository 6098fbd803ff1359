#include "rigforge/kinematics/pose_frames.hpp"

#include <algorithm>

namespace rigforge {

PoseFrames PoseFrames::repeat(std::span<const Transform> base, int movingJoint, size_t frames) {
  PoseFrames made;
  made.base.assign(base.begin(), base.end());
  made.movingJoint = movingJoint;
  made.rotations.resize(frames * base.size());
  for (size_t f = 0; f < frames; ++f) {
    for (size_t j = 0; j < base.size(); ++j) made.rotations[f * base.size() + j] = base[j].rotation;
  }
  const bool moves = movingJoint >= 0 && static_cast<size_t>(movingJoint) < base.size();
  made.translations.assign(frames, moves ? base[static_cast<size_t>(movingJoint)].translation : Vec3::Zero());
  return made;
}

Transform PoseFrames::local(size_t frame, size_t joint) const {
  Transform local = base[joint];
  local.rotation = rotations[frame * base.size() + joint];
  if (static_cast<int>(joint) == movingJoint) local.translation = translations[frame];
  return local;
}

void PoseFrames::load(size_t frame, Pose& pose) const {
  const std::span<const Quat> frameRotations = rotationsOf(frame);
  for (size_t j = 0; j < frameRotations.size(); ++j) pose.local[j].rotation = frameRotations[j];
  if (movingJoint >= 0) pose.local[static_cast<size_t>(movingJoint)].translation = translations[frame];
}

void PoseFrames::store(size_t frame, const Pose& pose) {
  const std::span<Quat> frameRotations = rotationsOf(frame);
  for (size_t j = 0; j < frameRotations.size(); ++j) frameRotations[j] = pose.local[j].rotation;
  if (movingJoint >= 0) translations[frame] = pose.local[static_cast<size_t>(movingJoint)].translation;
}

std::vector<Transform> PoseFrames::toTransforms() const {
  std::vector<Transform> locals;
  locals.reserve(rotations.size());
  for (size_t f = 0; f < frameCount(); ++f) {
    for (size_t j = 0; j < base.size(); ++j) locals.push_back(local(f, j));
  }
  return locals;
}

bool PoseFrames::finite() const {
  return std::all_of(rotations.begin(), rotations.end(),
                     [](const Quat& q) { return q.coeffs().allFinite(); }) &&
         std::all_of(translations.begin(), translations.end(), [](const Vec3& t) { return t.allFinite(); });
}

}  // namespace rigforge
