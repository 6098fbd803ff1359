#pragma once

#include <nlohmann/json.hpp>

#include "rigforge/retarget/retargeter.hpp"

namespace rigforge {

// The quality figures of one retarget run, computed from its record. Distances in
// metres unless the name says cm; angles in radians.
struct RetargetMetrics {
  int frames = 0;
  int contactFrames = 0;                // frames with any foot planted
  double secondsPerFrame = 0.0;         // wall time of the run / frames
  double effectorErrorMean = 0.0;       // |effector − goal| over every IK chain and frame (goals: rescaled,
  double effectorErrorMax = 0.0;        // pinned and floor-clamped targets)
  double footErrorMax = 0.0;            // the same for the feet only
  double rotationDivergenceMean = 0.0;  // angle between each matched joint's baked model rotation and its
  double rotationDivergenceMax = 0.0;   // imitated one (what IK and contacts changed)
  double footSlidingBeforeCm = 0.0;     // ankle sliding in contact frames of the free (unpinned) targets
  double footSlidingAfterCm = 0.0;      // the same for the baked ankles
  double sourceFootSlidingCm = 0.0;     // the same for the source's ankles, scaled into the target
  double floorPenetrationMax = 0.0;     // the body's lowest point (skin or joints) below the target's floor
  double floorPenetrationMean = 0.0;
  double plantedFootGapMedian = 0.0;  // |lowest point of a planted foot − floor| over contact frames
  double plantedFootGapMax = 0.0;
  int handContactFrames = 0;         // frames with a hand held on the floor
  double liftMax = 0.0;              // most the body was raised to stay above the floor
  int bodyRestFrames = 0;            // frames with the body resting on the floor (sitting, lying, kneeling)
  int limbSwivelFrames = 0;          // frames with an arm or a leg turned to stay above the floor
  double limbSwivelMax = 0.0;        // the largest such turn, radians
  double boneLengthChangeMax = 0.0;  // ~0
  double jitter = 0.0;               // mean joint acceleration, metres per second²
};

RetargetMetrics computeRetargetMetrics(const Retargeter& retargeter, const RetargetRecord& record);

// The metrics as a JSON object with the field names above.
nlohmann::json toJson(const RetargetMetrics& metrics);

}  // namespace rigforge
