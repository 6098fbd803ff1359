#include "rigforge/retarget/rest_alignment.hpp"

#include <cmath>

namespace rigforge {

namespace {

Vec3 snapped(const Vec3& axis) {
  int largest = 0;
  axis.cwiseAbs().maxCoeff(&largest);
  Vec3 principal = Vec3::Zero();
  principal[largest] = axis[largest] < 0.0f ? -1.0f : 1.0f;
  return axis.normalized().dot(principal) > std::cos(25.0f * 3.14159265f / 180.0f) ? principal
                                                                                   : Vec3(axis.normalized());
}

// Columns left, up, forward of an orthonormal right-handed basis built from up and forward.
Mat3 basis(const BodyFrame& frame, bool snapToAxes) {
  Vec3 up = snapToAxes ? snapped(frame.up) : Vec3(frame.up.normalized());
  Vec3 forward = frame.facing - frame.facing.dot(up) * up;
  if (forward.squaredNorm() < 1e-12f) forward = up.unitOrthogonal();
  forward = snapToAxes ? snapped(forward) : Vec3(forward.normalized());
  forward = (forward - forward.dot(up) * up).normalized();
  Mat3 result;
  result.col(0) = up.cross(forward);
  result.col(1) = up;
  result.col(2) = forward;
  return result;
}

}  // namespace

Vec3 snappedUp(const BodyFrame& frame) { return snapped(frame.up); }

Quat alignBodyFrames(const BodyFrame& source, const BodyFrame& target, bool snapToAxes) {
  const Mat3 rotation = basis(target, snapToAxes) * basis(source, snapToAxes).transpose();
  return Quat(rotation).normalized();
}

std::vector<Vec3> restBoneDirections(const LimbSet& limbs, std::span<const Vec3> restPositions) {
  std::vector<Vec3> directions(restPositions.size(), Vec3::Zero());
  for (const Limb& limb : limbs.limbs) {
    for (int i = 0; i < limb.jointCount(); ++i) {
      const int joint = limb.joints[static_cast<size_t>(i)];
      const int next = i + 1 < limb.jointCount() ? limb.joints[static_cast<size_t>(i + 1)] : limb.tip;
      if (next < 0) continue;
      const Vec3 bone = restPositions[static_cast<size_t>(next)] - restPositions[static_cast<size_t>(joint)];
      if (bone.squaredNorm() > 1e-12f) directions[static_cast<size_t>(joint)] = bone.normalized();
    }
  }
  return directions;
}

Quat restCorrection(const Vec3& targetDirection, const Vec3& alignedSourceDirection) {
  if (targetDirection.squaredNorm() < 1e-12f || alignedSourceDirection.squaredNorm() < 1e-12f)
    return Quat::Identity();
  return Quat::FromTwoVectors(targetDirection, alignedSourceDirection).normalized();
}

Vec3 sampleDirection(const JointSample& sample, std::span<const Vec3> sourceDirections) {
  if (!sample.valid()) return Vec3::Zero();
  const Vec3& a = sourceDirections[static_cast<size_t>(sample.a)];
  const Vec3& b = sourceDirections[static_cast<size_t>(sample.b)];
  Vec3 blended = a.squaredNorm() == 0.0f ? b : (b.squaredNorm() == 0.0f ? a : Vec3(a + sample.t * (b - a)));
  return blended.squaredNorm() > 1e-12f ? Vec3(blended.normalized()) : Vec3::Zero();
}

void computeRestCorrections(std::span<const int> targetParents, std::span<const Vec3> targetDirections,
                            std::span<const Vec3> sourceDirections, const Quat& alignment, bool enabled,
                            std::span<JointCorrespondence> correspondences) {
  for (size_t k = 0; k < correspondences.size(); ++k) {
    JointCorrespondence& joint = correspondences[k];
    const int parent = targetParents[k];
    const Quat inherited =
        parent == kNoParent ? Quat::Identity() : correspondences[static_cast<size_t>(parent)].restCorrection;
    if (!enabled) {
      joint.restCorrection = Quat::Identity();
      continue;
    }
    const Vec3 source = sampleDirection(joint.source, sourceDirections);
    const Vec3& target = targetDirections[k];
    if (!joint.source.valid() || source.squaredNorm() == 0.0f || target.squaredNorm() == 0.0f) {
      joint.restCorrection = inherited;
      continue;
    }
    joint.restCorrection = restCorrection(target, alignment * source);
  }
}

}  // namespace rigforge
