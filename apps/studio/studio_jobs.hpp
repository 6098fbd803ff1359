#pragma once

#include <functional>
#include <memory>
#include <string>

#include "rigforge/core/progress.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/editor/command.hpp"
#include "rigforge/rig/weights_options.hpp"
#include "studio_session.hpp"

namespace rigforge::studio {

// What a background job hands back when it is done: the edit to make with its result (open the retargeted or
// rigged character, replace the weights), run like any other command.
using JobWork = std::function<Result<std::unique_ptr<editor::Command>>(const ProgressCallback& progress)>;

// Starts `work` off the window's thread (one job at a time: a second is refused with a message). Its inputs
// must be copies: the document goes on changing while it runs.
Status startJob(StudioSession& session, std::string label, JobWork work);
// Once a frame: a finished job's command runs (its error goes to the log and marks the job failed; a cancel
// is logged as a warning).
void pollJob(StudioSession& session);
bool jobRunning(const StudioSession& session);

// Rigs the selected character's static meshes with the native fitter (joint names of `profile`: "mixamo",
// "vrm", "unity", "unreal", …) or a rigger of the preferences' riggers config, with `weights` skin weights;
// the rigged character opens beside it.
Status startRig(StudioSession& session, editor::CharacterId id, const std::string& rigger,
                const std::string& profile, WeightsMethod weights);
// Recomputes a skinned character's weights by `method` on its own skeleton, replacing its skin (undoable).
Status startWeights(StudioSession& session, editor::CharacterId id, WeightsMethod method);

}  // namespace rigforge::studio
