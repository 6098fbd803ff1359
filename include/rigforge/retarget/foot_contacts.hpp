#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/retarget/retarget_options.hpp"

namespace rigforge {

// The contacts of one foot over a clip and how strongly its target is pinned at each frame. Contacts are
// detected on the source; the weights and anchors drive the target (step 6).
struct FootContactTrack {
  std::vector<std::uint8_t> contact;  // per frame: 1 while the foot is planted
  std::vector<float> weight;          // per frame: pin weight in [0, 1], ramps over blendTime around contacts
  std::vector<int> anchorFrame;       // per frame: touch-down frame of the pin the weight refers to, -1 none

  int contactFrames() const;
};

// The height of the floor under a clip: the 2nd percentile of `lowestFootHeights` (per frame, the lowest
// foot joint's height along up, metres), robust to a few frames of noise. 0 for an empty span.
float estimateFloorHeight(std::span<const float> lowestFootHeights);

// Detects contacts of one foot from its ankle's model positions (`ankle`, one per frame at `times`,
// seconds): planted when the ankle is within options.heightOn × bodyHeight of its own floor level (its
// 5th-percentile height) and slower than options.speedOn × bodyHeight per second, released above heightOff
// or speedOff (hysteresis); contacts shorter than minDuration are dropped. Weights are 1 during a contact and
// ramp linearly to 0 over blendTime before and after it. `level`, when set, is the floor level to measure
// heights from instead of the point's own 5th percentile (a hand touches the floor in only a few frames).
FootContactTrack detectFootContacts(std::span<const Vec3> ankle, std::span<const float> times, const Vec3& up,
                                    float bodyHeight, const ContactOptions& options,
                                    std::optional<float> level = std::nullopt);

// Pins one foot's effector targets (one per frame, target model space, metres) in place:
// target_f ← lerp(target_f, target_anchor, weight_f), the anchor being the free target at touch-down.
void pinFootTargets(const FootContactTrack& track, std::span<Vec3> targets);

// Raises `target` (an ankle target) so that the foot's lowest point, `clearance` metres below the ankle
// along `up`, stays on or above the floor at height `floor`.
void clampAboveFloor(Vec3& target, const Vec3& up, float floor, float clearance);

}  // namespace rigforge
