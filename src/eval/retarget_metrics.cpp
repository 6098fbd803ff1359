#include "rigforge/eval/retarget_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "motion_metrics.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

namespace rigforge {

namespace {

std::vector<Vec3> column(std::span<const Vec3> values, size_t count, size_t index) {
  std::vector<Vec3> out(count > 0 ? values.size() / count : 0);
  for (size_t f = 0; f < out.size(); ++f) out[f] = values[f * count + index];
  return out;
}

}  // namespace

RetargetMetrics computeRetargetMetrics(const Retargeter& retargeter, const RetargetRecord& record) {
  RetargetMetrics metrics;
  const size_t frames = static_cast<size_t>(record.frames);
  const size_t nc = static_cast<size_t>(record.chains);
  metrics.frames = record.frames;
  metrics.secondsPerFrame = frames > 0 ? record.seconds / static_cast<double>(frames) : 0.0;

  double errorSum = 0.0;
  for (size_t f = 0; f < frames; ++f) {
    for (size_t c = 0; c < nc; ++c) {
      const double error = (record.effectors[f * nc + c] - record.goals[f * nc + c]).norm();
      errorSum += error;
      metrics.effectorErrorMax = std::max(metrics.effectorErrorMax, error);
      if (retargeter.chains()[c].foot >= 0) metrics.footErrorMax = std::max(metrics.footErrorMax, error);
    }
  }
  if (frames * nc > 0) metrics.effectorErrorMean = errorSum / static_cast<double>(frames * nc);

  // Rotation divergence of matched joints: baked against imitated model rotations (the same joints every
  // frame).
  double angleSum = 0.0;
  for (size_t f = 0; f < record.rotationDivergenceMean.size(); ++f) {
    angleSum += record.rotationDivergenceMean[f];
    metrics.rotationDivergenceMax =
        std::max(metrics.rotationDivergenceMax, static_cast<double>(record.rotationDivergenceMax[f]));
  }
  if (!record.rotationDivergenceMean.empty())
    metrics.rotationDivergenceMean = angleSum / static_cast<double>(record.rotationDivergenceMean.size());

  // Feet: sliding before/after, penetration.
  std::vector<std::uint8_t> anyContact(frames, 0);
  double before = 0.0;
  double after = 0.0;
  double sourceSliding = 0.0;
  const size_t nf = retargeter.feet().size();
  std::vector<float> gaps;
  for (size_t k = 0; k < nf; ++k) {
    const RetargetFoot& foot = retargeter.feet()[k];
    const FootContactTrack& track = record.feet[k];
    for (size_t f = 0; f < frames; ++f) anyContact[f] = anyContact[f] || track.contact[f];
    before += footSlidingCm(column(record.freeTargets, nc, static_cast<size_t>(foot.chain)), track.contact,
                            record.up);
    after += footSlidingCm(column(record.ankles, nf, k), track.contact, record.up);
    sourceSliding += footSlidingCm(column(record.sourceAnkles, nf, k), track.contact, record.up);
    for (size_t f = 0; f < frames; ++f) {
      if (track.contact[f]) gaps.push_back(std::abs(record.soleHeights[f * nf + k] - record.floorHeight));
    }
  }
  const Penetration penetration = floorPenetration(record.lowestPoints, record.floorHeight);
  metrics.floorPenetrationMax = penetration.max;
  metrics.floorPenetrationMean = penetration.mean;
  if (!gaps.empty()) {
    std::sort(gaps.begin(), gaps.end());
    metrics.plantedFootGapMedian = gaps[gaps.size() / 2];
    metrics.plantedFootGapMax = gaps.back();
  }
  std::vector<std::uint8_t> anyHand(frames, 0);
  for (const FootContactTrack& track : record.hands) {
    for (size_t f = 0; f < frames; ++f) anyHand[f] = anyHand[f] || track.contact[f];
  }
  metrics.handContactFrames = static_cast<int>(std::count(anyHand.begin(), anyHand.end(), std::uint8_t{1}));
  for (float lift : record.lifts) metrics.liftMax = std::max(metrics.liftMax, static_cast<double>(lift));
  metrics.bodyRestFrames = record.body.contactFrames();
  for (size_t f = 0; f < frames; ++f) {
    bool swivelled = false;
    for (size_t c = 0; c < nc; ++c) {
      const double angle = std::abs(record.swivels[f * nc + c]);
      swivelled = swivelled || angle > 0.0;
      metrics.limbSwivelMax = std::max(metrics.limbSwivelMax, angle);
    }
    metrics.limbSwivelFrames += swivelled ? 1 : 0;
  }
  if (nf > 0) {
    metrics.footSlidingBeforeCm = before / static_cast<double>(nf);
    metrics.footSlidingAfterCm = after / static_cast<double>(nf);
    metrics.sourceFootSlidingCm = sourceSliding / static_cast<double>(nf);
  }
  metrics.contactFrames = static_cast<int>(std::count(anyContact.begin(), anyContact.end(), std::uint8_t{1}));
  metrics.boneLengthChangeMax = record.boneLengthChangeMax;
  metrics.jitter = record.jointAccelerationMean;
  return metrics;
}

nlohmann::json toJson(const RetargetMetrics& m) {
  return {{"frames", m.frames},
          {"contactFrames", m.contactFrames},
          {"secondsPerFrame", m.secondsPerFrame},
          {"effectorErrorMean", m.effectorErrorMean},
          {"effectorErrorMax", m.effectorErrorMax},
          {"footErrorMax", m.footErrorMax},
          {"rotationDivergenceMean", m.rotationDivergenceMean},
          {"rotationDivergenceMax", m.rotationDivergenceMax},
          {"footSlidingBeforeCm", m.footSlidingBeforeCm},
          {"footSlidingAfterCm", m.footSlidingAfterCm},
          {"sourceFootSlidingCm", m.sourceFootSlidingCm},
          {"floorPenetrationMax", m.floorPenetrationMax},
          {"floorPenetrationMean", m.floorPenetrationMean},
          {"plantedFootGapMedian", m.plantedFootGapMedian},
          {"plantedFootGapMax", m.plantedFootGapMax},
          {"handContactFrames", m.handContactFrames},
          {"liftMax", m.liftMax},
          {"bodyRestFrames", m.bodyRestFrames},
          {"limbSwivelFrames", m.limbSwivelFrames},
          {"limbSwivelMax", m.limbSwivelMax},
          {"boneLengthChangeMax", m.boneLengthChangeMax},
          {"jitter", m.jitter}};
}

}  // namespace rigforge
