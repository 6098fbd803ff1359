#include "rigforge/retarget/foot_contacts.hpp"

#include <algorithm>
#include <cmath>

namespace rigforge {

namespace {

float percentile(std::vector<float> values, float fraction) {
  if (values.empty()) return 0.0f;
  const size_t index = static_cast<size_t>(fraction * static_cast<float>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index), values.end());
  return values[index];
}

}  // namespace

int FootContactTrack::contactFrames() const {
  return static_cast<int>(std::count(contact.begin(), contact.end(), std::uint8_t{1}));
}

float estimateFloorHeight(std::span<const float> lowestFootHeights) {
  return percentile(std::vector<float>(lowestFootHeights.begin(), lowestFootHeights.end()), 0.02f);
}

FootContactTrack detectFootContacts(std::span<const Vec3> ankle, std::span<const float> times, const Vec3& up,
                                    float bodyHeight, const ContactOptions& options,
                                    std::optional<float> floorLevel) {
  const size_t frames = ankle.size();
  FootContactTrack track;
  track.contact.assign(frames, 0);
  track.weight.assign(frames, 0.0f);
  track.anchorFrame.assign(frames, -1);
  if (frames < 2) return track;
  const Vec3 unitUp = up.normalized();
  std::vector<float> heights(frames);
  for (size_t f = 0; f < frames; ++f) heights[f] = ankle[f].dot(unitUp);
  const float level = floorLevel ? *floorLevel : percentile(heights, 0.05f);
  bool planted = false;
  for (size_t f = 0; f < frames; ++f) {
    const size_t before = f == 0 ? 0 : f - 1;
    const size_t after = f + 1 == frames ? f : f + 1;
    const float dt = times[after] - times[before];
    const float speed = dt > 0.0f ? (ankle[after] - ankle[before]).norm() / dt / bodyHeight : 0.0f;
    const float height = (heights[f] - level) / bodyHeight;
    if (planted) {
      planted = height <= options.heightOff && speed <= options.speedOff;
    } else {
      planted = height < options.heightOn && speed < options.speedOn;
    }
    track.contact[f] = planted ? 1 : 0;
  }
  // Drop short contacts, then set weights and anchors with blends around each contact.
  size_t f = 0;
  while (f < frames) {
    if (!track.contact[f]) {
      ++f;
      continue;
    }
    size_t end = f;
    while (end + 1 < frames && track.contact[end + 1]) ++end;
    if (times[end] - times[f] < options.minDuration) {
      std::fill(track.contact.begin() + static_cast<std::ptrdiff_t>(f),
                track.contact.begin() + static_cast<std::ptrdiff_t>(end + 1), std::uint8_t{0});
      f = end + 1;
      continue;
    }
    const int anchor = static_cast<int>(f);
    for (size_t g = 0; g < frames; ++g) {
      float weight = 0.0f;
      if (g >= f && g <= end) {
        weight = 1.0f;
      } else if (options.blendTime > 0.0f) {
        const float gap = g < f ? times[f] - times[g] : times[g] - times[end];
        weight = std::max(0.0f, 1.0f - gap / options.blendTime);
      }
      if (weight > track.weight[g]) {
        track.weight[g] = weight;
        track.anchorFrame[g] = anchor;
      }
    }
    f = end + 1;
  }
  return track;
}

void pinFootTargets(const FootContactTrack& track, std::span<Vec3> targets) {
  // Anchors are read before they are overwritten: the anchor frame of a pin is its own touch-down frame,
  // whose weight is 1 and whose pinned value equals its free value.
  for (size_t f = 0; f < targets.size(); ++f) {
    const int anchor = track.anchorFrame[f];
    if (anchor < 0 || track.weight[f] <= 0.0f) continue;
    targets[f] = lerp(targets[f], targets[static_cast<size_t>(anchor)], track.weight[f]);
  }
}

void clampAboveFloor(Vec3& target, const Vec3& up, float floor, float clearance) {
  const Vec3 unitUp = up.normalized();
  const float lowest = target.dot(unitUp) - clearance;
  if (lowest < floor) target += (floor - lowest) * unitUp;
}

}  // namespace rigforge
