#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "retarget_output_metrics_parts.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {

namespace {

// Whether the source frame nearest clip time `time` lies in one of `leg`'s spans.
bool plantedAt(const ClipFootContacts& contacts, LimbLabel leg, float time, float halfFrame) {
  return std::any_of(contacts.spans.begin(), contacts.spans.end(), [&](const FootContactSpan& span) {
    return span.leg == leg && time >= span.start - halfFrame && time < span.end + halfFrame;
  });
}

// The angle between two directions, degrees; negative when either is (nearly) zero.
double angleDegrees(const Vec3& a, const Vec3& b) {
  if (a.norm() < 1e-6f || b.norm() < 1e-6f) return -1.0;
  return 180.0 / std::numbers::pi *
         std::atan2(static_cast<double>(a.cross(b).norm()), static_cast<double>(a.dot(b)));
}

}  // namespace

SampledMotion sampleMotion(const MeasureSetup& setup, const ClipFootContacts& contacts,
                           RetargetOutputMetrics& metrics) {
  const std::vector<float>& times = metrics.times;
  const size_t frames = times.size();
  const size_t ns = static_cast<size_t>(setup.sourceSkeleton.jointCount());
  const size_t no = static_cast<size_t>(setup.outputSkeleton.jointCount());
  const size_t nf = setup.parts.feet.size();
  SampledMotion motion;
  motion.sourcePositions.resize(frames * ns);
  motion.outputPositions.resize(frames * no);
  motion.bodyLowest.resize(frames);
  motion.soles.resize(frames * nf);
  motion.sourceFootLowest.resize(frames * nf);
  motion.contact.resize(frames * nf);
  ClipSampler sourceSampler(setup.sourceSkeleton, setup.sourceClip);
  ClipSampler outputSampler(setup.outputSkeleton, setup.outputClip);
  Pose sourcePose = Pose::rest(setup.sourceSkeleton);
  Pose outputPose = Pose::rest(setup.outputSkeleton);
  std::vector<Transform> sourceWorld(ns);
  std::vector<Transform> outputWorld(no);
  HullHeights heights;
  const auto lowestOf = [&](int joint) { return heights.lowest(setup.hull, joint); };
  double angleSum = 0.0;
  size_t angles = 0;
  metrics.divergenceDeg.assign(frames, 0.0f);
  for (size_t f = 0; f < frames; ++f) {
    const float sourceTime = setup.sourceClip.startTime() + (times[f] - setup.outputClip.startTime());
    sourceSampler.sample(sourceTime, sourcePose);
    outputSampler.sample(times[f], outputPose);
    computeWorldTransforms(setup.sourceSkeleton.parents, sourcePose.local, sourceWorld);
    computeWorldTransforms(setup.outputSkeleton.parents, outputPose.local, outputWorld);
    heights.measure(outputWorld, setup.outputUp);
    for (size_t j = 0; j < ns; ++j) motion.sourcePositions[f * ns + j] = sourceWorld[j].translation;
    for (size_t j = 0; j < no; ++j) motion.outputPositions[f * no + j] = outputWorld[j].translation;
    float lowest = std::numeric_limits<float>::max();
    for (size_t j = 0; j < no; ++j) lowest = std::min(lowest, lowestOf(static_cast<int>(j)));
    motion.bodyLowest[f] = lowest;
    for (size_t k = 0; k < nf; ++k) {
      const OutputFoot& foot = setup.parts.feet[k];
      float sole = std::numeric_limits<float>::max();
      for (int joint : foot.outputJoints) sole = std::min(sole, lowestOf(joint));
      float sourceLowest = std::numeric_limits<float>::max();
      for (int joint : foot.sourceJoints)
        sourceLowest =
            std::min(sourceLowest, sourceWorld[static_cast<size_t>(joint)].translation.dot(setup.sourceUp));
      motion.soles[f * nf + k] = sole;
      motion.sourceFootLowest[f * nf + k] = sourceLowest;
      motion.contact[f * nf + k] = plantedAt(contacts, foot.leg, sourceTime, 0.5f / setup.sourceFps) ? 1 : 0;
    }
    double frameSum = 0.0;
    int frameAngles = 0;
    for (const SegmentPair& segment : setup.parts.segments) {
      const double angle =
          angleDegrees(setup.alignment * (sourceWorld[static_cast<size_t>(segment.sourceTo)].translation -
                                          sourceWorld[static_cast<size_t>(segment.sourceFrom)].translation),
                       outputWorld[static_cast<size_t>(segment.outputTo)].translation -
                           outputWorld[static_cast<size_t>(segment.outputFrom)].translation);
      if (angle < 0.0) continue;
      frameSum += angle;
      ++frameAngles;
      metrics.divergenceMaxDeg = std::max(metrics.divergenceMaxDeg, angle);
    }
    angleSum += frameSum;
    angles += static_cast<size_t>(frameAngles);
    if (frameAngles > 0) metrics.divergenceDeg[f] = static_cast<float>(frameSum / frameAngles);
  }
  if (angles > 0) metrics.divergenceMeanDeg = angleSum / static_cast<double>(angles);
  return motion;
}

}  // namespace rigforge
