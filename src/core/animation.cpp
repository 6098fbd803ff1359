#include "rigforge/core/animation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rigforge {

const char* toString(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::kStep:
      return "STEP";
    case Interpolation::kLinear:
      return "LINEAR";
    case Interpolation::kCubicSpline:
      return "CUBICSPLINE";
  }
  return "LINEAR";
}

namespace {

template <typename Visit>
void forEachTimeline(const AnimationClip& clip, Visit&& visit) {
  for (const JointTracks& tracks : clip.tracks) {
    visit(tracks.translation.times);
    visit(tracks.rotation.times);
    visit(tracks.scale.times);
  }
}

template <typename Value>
bool valueFinite(const Value& value) {
  if constexpr (std::is_same_v<Value, Quat>) {
    return value.coeffs().allFinite();
  } else {
    return value.allFinite();
  }
}

template <typename Value>
Status validateTrack(const Track<Value>& track, const std::string& where) {
  const size_t expected = track.interpolation == Interpolation::kCubicSpline ? 3 * track.times.size()
                                                                             : track.times.size();
  if (track.values.size() != expected) {
    return makeError(ErrorCode::kInvalidData,
                     "expected " + std::to_string(expected) + " values for " +
                         std::to_string(track.times.size()) + " " + toString(track.interpolation) +
                         " keys, found " + std::to_string(track.values.size()),
                     {}, where);
  }
  for (size_t k = 0; k < track.times.size(); ++k) {
    if (!std::isfinite(track.times[k])) {
      return makeError(ErrorCode::kInvalidData, "expected finite key times", {}, where + " key " + std::to_string(k));
    }
    if (k > 0 && !(track.times[k] > track.times[k - 1])) {
      return makeError(ErrorCode::kInvalidData, "expected strictly increasing key times", {},
                       where + " key " + std::to_string(k));
    }
  }
  for (size_t v = 0; v < track.values.size(); ++v) {
    if (!valueFinite(track.values[v])) {
      return makeError(ErrorCode::kInvalidData, "expected finite key values", {}, where + " value " + std::to_string(v));
    }
  }
  return {};
}

}  // namespace

float AnimationClip::startTime() const {
  float start = std::numeric_limits<float>::infinity();
  forEachTimeline(*this, [&](const std::vector<float>& times) {
    if (!times.empty()) start = std::min(start, times.front());
  });
  return std::isfinite(start) ? start : 0.0f;
}

float AnimationClip::endTime() const {
  float end = -std::numeric_limits<float>::infinity();
  forEachTimeline(*this, [&](const std::vector<float>& times) {
    if (!times.empty()) end = std::max(end, times.back());
  });
  return std::isfinite(end) ? end : 0.0f;
}

int AnimationClip::maxKeyCount() const {
  size_t count = 0;
  forEachTimeline(*this, [&](const std::vector<float>& times) { count = std::max(count, times.size()); });
  return static_cast<int>(count);
}

float AnimationClip::estimatedFps() const {
  const std::vector<float>* densest = nullptr;
  forEachTimeline(*this, [&](const std::vector<float>& times) {
    if (densest == nullptr || times.size() > densest->size()) densest = &times;
  });
  if (densest == nullptr || densest->size() < 2) return 0.0f;
  std::vector<float> steps;
  steps.reserve(densest->size() - 1);
  for (size_t k = 1; k < densest->size(); ++k) steps.push_back((*densest)[k] - (*densest)[k - 1]);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const float median = steps[steps.size() / 2];
  return median > 0.0f ? 1.0f / median : 0.0f;
}

const JointTracks* AnimationClip::findTracks(int joint) const {
  for (const JointTracks& entry : tracks) {
    if (entry.joint == joint) return &entry;
  }
  return nullptr;
}

JointTracks& AnimationClip::tracksFor(int joint) {
  for (JointTracks& entry : tracks) {
    if (entry.joint == joint) return entry;
  }
  tracks.push_back(JointTracks{});
  tracks.back().joint = joint;
  return tracks.back();
}

Status AnimationClip::validate(int jointCount) const {
  std::vector<bool> seen(static_cast<size_t>(std::max(jointCount, 0)), false);
  for (size_t i = 0; i < tracks.size(); ++i) {
    const JointTracks& entry = tracks[i];
    const std::string where = "clip '" + name + "' tracks[" + std::to_string(i) + "]";
    if (entry.joint < 0 || entry.joint >= jointCount) {
      return makeError(ErrorCode::kInvalidData,
                       "expected a joint index below " + std::to_string(jointCount) + ", found " +
                           std::to_string(entry.joint),
                       {}, where);
    }
    if (seen[entry.joint]) {
      return makeError(ErrorCode::kInvalidData, "expected one track entry per joint", {}, where);
    }
    seen[entry.joint] = true;
    if (Status s = validateTrack(entry.translation, where + ".translation"); !s) return s;
    if (Status s = validateTrack(entry.rotation, where + ".rotation"); !s) return s;
    if (Status s = validateTrack(entry.scale, where + ".scale"); !s) return s;
  }
  return {};
}

}  // namespace rigforge
