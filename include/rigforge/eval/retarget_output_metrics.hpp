#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

// What a retargeted motion looks like to a user, measured from the files alone: the source's clip and the
// output character (its rest pose, skin and clip), whatever made it. Every method of a study (RigForge's
// retargeter or an external tool) is measured the same way; on a native run the figures follow the
// definitions of RetargetMetrics (computed from the retargeter's record), with the source's contacts taken
// from clipFootContacts instead of the retargeter's own detection. Distances in cm unless the name says mm;
// heights along each character's up (its body frame's, snapped to an axis), in its model space.
struct RetargetOutputMetrics {
  // Output frames measured: the output clip's key times, or its range at the source's frame rate when its
  // own rate is higher.
  int frames = 0;
  int contactFrames = 0;  // frames in which the SOURCE has a foot planted (clipFootContacts)

  // Feet, during the source's contact spans (cm per contact frame, mean over the feet): how far the output's
  // ankles slide, and how far the source's do, scaled by output / source height (the baseline).
  double footSlidingCm = 0.0;
  double sourceFootSlidingCm = 0.0;

  // The lowest point of the output's body hull (the skinned mesh's extremes; the joints without a skin)
  // below the output's floor, over frames, cm.
  double floorPenetrationMaxCm = 0.0;
  double floorPenetrationMeanCm = 0.0;

  // |lowest hull point of a planted foot − floor| over each foot's contact frames, cm.
  double plantedFootGapMedianCm = 0.0;
  double plantedFootGapMaxCm = 0.0;

  double boneLengthChangeMaxMm = 0.0;  // against the output's rest pose, the root-motion bone excluded, mm

  // Angle between matched source and output segments (limbs: the upper and lower bone of the two-bone core;
  // the spine: root → end) at the same time, over segments and frames, degrees.
  double divergenceMeanDeg = 0.0;
  double divergenceMaxDeg = 0.0;

  double accelerationMean = 0.0;  // output joints' second finite difference, mean magnitude, m/s²
  double jerkMean = 0.0;          // output joints' third finite difference, mean magnitude, m/s³

  // The output's floor along its up, model space, metres: its skin's lowest point at rest; for a bare
  // skeleton the source's floor (its planted feet) scaled by output / source height.
  float floorHeight = 0.0f;

  std::vector<float> times;               // per frame: output clip time, seconds
  std::vector<float> divergenceDeg;       // per frame: mean divergence over the segments, degrees
  std::vector<float> lowestFootHeightCm;  // per frame: lowest hull point of either foot above the floor, cm
};

// Measures `output`'s clip `outputClip` against `source`'s clip `sourceClip`. The source is sampled at the
// same time relative to its clip's start. Segments and feet are paired by skeleton matching (matchSkeletons
// on the two rest analyses); limbs use their two-bone cores (findTwoBoneCore); source directions are turned
// into the output's model space by alignBodyFrames, so characters facing different ways compare in their own
// body frames. Fails with kUsage for a clip index out of range, kInvalidData for an output without a clip,
// a clip naming a skeleton that does not exist, or a skeleton without two legs (the error says what the
// analysis found); errors of the armature analysis and clip validation pass through.
Result<RetargetOutputMetrics> measureRetargetOutput(const Character& source, int sourceClip,
                                                    const Character& output, int outputClip);

// The scalar metrics (and the floor height) as a JSON object with the field names above; the per-frame
// arrays are left out.
nlohmann::json toJson(const RetargetOutputMetrics& metrics);

}  // namespace rigforge
