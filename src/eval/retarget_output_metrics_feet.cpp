#include <algorithm>
#include <cmath>
#include <limits>

#include "motion_metrics.hpp"
#include "retarget_output_metrics_parts.hpp"
#include "rigforge/retarget/foot_contacts.hpp"

namespace rigforge {

float sourceFloor(const SampledMotion& motion, size_t feet) {
  if (feet == 0) return 0.0f;
  std::vector<float> planted;
  std::vector<float> lowest(motion.sourceFootLowest.size() / feet, std::numeric_limits<float>::max());
  for (size_t i = 0; i < motion.sourceFootLowest.size(); ++i) {
    if (motion.contact[i]) planted.push_back(motion.sourceFootLowest[i]);
    lowest[i / feet] = std::min(lowest[i / feet], motion.sourceFootLowest[i]);
  }
  if (planted.empty()) return estimateFloorHeight(lowest);
  std::nth_element(planted.begin(), planted.begin() + static_cast<std::ptrdiff_t>(planted.size() / 2),
                   planted.end());
  return planted[planted.size() / 2];
}

void measureFeet(const MeasureSetup& setup, const SampledMotion& motion, float heightScale,
                 RetargetOutputMetrics& metrics) {
  const size_t frames = metrics.times.size();
  const size_t ns = static_cast<size_t>(setup.sourceSkeleton.jointCount());
  const size_t no = static_cast<size_t>(setup.outputSkeleton.jointCount());
  const size_t nf = setup.parts.feet.size();
  std::vector<std::uint8_t> contact(frames);
  std::vector<std::uint8_t> anyContact(frames, 0);
  std::vector<Vec3> sourceAnkle(frames);
  std::vector<Vec3> outputAnkle(frames);
  std::vector<float> gaps;
  double sliding = 0.0;
  double sourceSliding = 0.0;
  for (size_t k = 0; k < nf; ++k) {
    const OutputFoot& foot = setup.parts.feet[k];
    for (size_t f = 0; f < frames; ++f) {
      contact[f] = motion.contact[f * nf + k];
      anyContact[f] = anyContact[f] || contact[f];
      sourceAnkle[f] = motion.sourcePositions[f * ns + static_cast<size_t>(foot.sourceAnkle)];
      outputAnkle[f] = motion.outputPositions[f * no + static_cast<size_t>(foot.outputAnkle)];
      if (contact[f]) gaps.push_back(std::abs(motion.soles[f * nf + k] - metrics.floorHeight));
    }
    sliding += footSlidingCm(outputAnkle, contact, setup.outputUp);
    sourceSliding += heightScale * footSlidingCm(sourceAnkle, contact, setup.sourceUp);
  }
  if (nf > 0) {
    metrics.footSlidingCm = sliding / static_cast<double>(nf);
    metrics.sourceFootSlidingCm = sourceSliding / static_cast<double>(nf);
  }
  metrics.contactFrames = static_cast<int>(std::count(anyContact.begin(), anyContact.end(), std::uint8_t{1}));
  if (!gaps.empty()) {
    std::sort(gaps.begin(), gaps.end());
    metrics.plantedFootGapMedianCm = 100.0 * gaps[gaps.size() / 2];
    metrics.plantedFootGapMaxCm = 100.0 * gaps.back();
  }
  metrics.lowestFootHeightCm.assign(frames, 0.0f);
  for (size_t f = 0; f < frames && nf > 0; ++f) {
    const auto first = motion.soles.begin() + static_cast<std::ptrdiff_t>(f * nf);
    metrics.lowestFootHeightCm[f] =
        100.0f * (*std::min_element(first, first + static_cast<std::ptrdiff_t>(nf)) - metrics.floorHeight);
  }
}

}  // namespace rigforge
