#include "rigforge/kinematics/pose_frames.hpp"

#include <algorithm>

namespace rigforge {

PoseFrames PoseFrames::repeat(std::span<const Transform> base, int movingJoint, size_t frames) {
  PoseFrames made;
  made.base.assign(base.begin(), base.end());
  made.movingJoint = movingJoint;
  for (size_t first = 0; first < frames; first += kBlockFrames) {
    std::vector<Quat>& block = made.blocks.emplace_back();
    const size_t count = std::min(kBlockFrames, frames - first);
    block.reserve(count * base.size());
    for (size_t f = 0; f < count; ++f) {
      for (const Transform& joint : base) block.push_back(joint.rotation);
    }
  }
  const bool moves = movingJoint >= 0 && static_cast<size_t>(movingJoint) < base.size();
  made.translations.assign(frames, moves ? base[static_cast<size_t>(movingJoint)].translation : Vec3::Zero());
  return made;
}

Transform PoseFrames::local(size_t frame, size_t joint) const {
  Transform local = base[joint];
  local.rotation = rotationsOf(frame)[joint];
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
  locals.reserve(frameCount() * base.size());
  for (size_t f = 0; f < frameCount(); ++f) {
    for (size_t j = 0; j < base.size(); ++j) locals.push_back(local(f, j));
  }
  return locals;
}

bool PoseFrames::finite() const {
  const auto finiteBlock = [](const std::vector<Quat>& block) {
    return std::all_of(block.begin(), block.end(), [](const Quat& q) { return q.coeffs().allFinite(); });
  };
  return std::all_of(blocks.begin(), blocks.end(), finiteBlock) &&
         std::all_of(translations.begin(), translations.end(), [](const Vec3& t) { return t.allFinite(); });
}

}  // namespace rigforge
