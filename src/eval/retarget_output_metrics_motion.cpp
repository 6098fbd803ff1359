#include <algorithm>
#include <cmath>

#include "retarget_output_metrics_parts.hpp"

namespace rigforge {

namespace {

// The second finite difference of point `j` at interior frame `f` (meanAcceleration's), m/s²; false where a
// time step is not positive.
bool accelerationAt(std::span<const Vec3> positions, size_t count, std::span<const float> times, size_t f,
                    size_t j, Eigen::Vector3d& acceleration) {
  const double before = times[f] - times[f - 1];
  const double after = times[f + 1] - times[f];
  if (before <= 0.0 || after <= 0.0) return false;
  const Eigen::Vector3d velocityIn =
      (positions[f * count + j] - positions[(f - 1) * count + j]).cast<double>() / before;
  const Eigen::Vector3d velocityOut =
      (positions[(f + 1) * count + j] - positions[f * count + j]).cast<double>() / after;
  acceleration = (velocityOut - velocityIn) / (0.5 * (before + after));
  return true;
}

}  // namespace

double meanJerk(std::span<const Vec3> positions, int count, std::span<const float> times) {
  const size_t n = static_cast<size_t>(count);
  const size_t frames = n > 0 ? positions.size() / n : 0;
  double total = 0.0;
  size_t samples = 0;
  for (size_t f = 1; f + 2 < frames; ++f) {
    const double step = times[f + 1] - times[f];
    for (size_t j = 0; j < n; ++j) {
      Eigen::Vector3d now;
      Eigen::Vector3d next;
      if (!accelerationAt(positions, n, times, f, j, now) ||
          !accelerationAt(positions, n, times, f + 1, j, next))
        continue;
      total += ((next - now) / step).norm();
      ++samples;
    }
  }
  return samples > 0 ? total / static_cast<double>(samples) : 0.0;
}

int rootMotionJoint(const Skeleton& skeleton, const AnimationClip& clip) {
  const auto depth = [&](int joint) {
    int levels = 0;
    for (int j = skeleton.parents[static_cast<size_t>(joint)]; j != kNoParent;
         j = skeleton.parents[static_cast<size_t>(j)])
      ++levels;
    return levels;
  };
  int best = -1;
  for (const JointTracks& tracks : clip.tracks) {
    const Track<Vec3>& translation = tracks.translation;
    bool varies = false;
    for (int k = 1; k < translation.keyCount() && !varies; ++k)
      varies = (translation.keyValue(k) - translation.keyValue(0)).cwiseAbs().maxCoeff() > 1e-6f;
    if (!varies) continue;
    if (best < 0 || depth(tracks.joint) < depth(best) ||
        (depth(tracks.joint) == depth(best) && tracks.joint < best))
      best = tracks.joint;
  }
  return best;
}

}  // namespace rigforge
