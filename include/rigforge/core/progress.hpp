#pragma once

#include <functional>
#include <string_view>

#include "rigforge/core/result.hpp"

namespace rigforge {

// How a long call reports how far it got and learns that its caller wants it to stop: the call invokes the
// callback now and then (every few percent, never per vertex) with the fraction done in [0, 1], rising and
// ending at 1 on success, and the stage it is in ("solving", "weights"); returning false cancels, and the
// call then returns an Error with ErrorCode::kCancelled at once, leaving its outputs untouched. Long calls
// take one as the `progress` field of their options; an empty callback (the default) costs a null check.
using ProgressCallback = std::function<bool(float fraction, std::string_view stage)>;

// Reports `fraction` (clamped to [0, 1]) and `stage` to `progress`; true when the call should go on (always
// when `progress` is empty).
bool reportProgress(const ProgressCallback& progress, float fraction, std::string_view stage);

// A callback for one step of a larger job: the step's own fractions 0–1 reach `progress` as `begin`–`end`
// (a step that is 0.2–0.7 of the job reports 0.5 as 0.45). Empty when `progress` is empty, so the step skips
// its reports too. The result holds a copy of `progress`.
ProgressCallback progressRange(const ProgressCallback& progress, float begin, float end);

// The error a call returns when its progress callback cancelled it during `stage`.
Error cancelledError(std::string_view stage);

}  // namespace rigforge
