#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rigforge/core/result.hpp"
#include "rigforge/retarget/retarget_options.hpp"

namespace rigforge {

// RetargetOptions as a JSON object, for study methods and any file that names a retarget configuration. Keys
// are the fields' names (camelCase), one nested object per step; enums by their command-line names
// ("arc-length", "two-bone", "leg"); solver settings by the names setSolverParameter takes:
//   {"alignBodyFrames": true, "restAlignment": true, "indexing": "arc-length", "keyJointAnchors": true,
//    "root": {"inPlace", "rootScale"}, "limbScale": 1, "limbScaleByLabel": {"arm.L": 0.5},
//    "ik": {"enabled", "solver", "otherSolver", "settings": {"damping": 0.1}, "parameters": {"maxIterations",
//           "tolerance", "orientationTolerance", "minProgress"}, "warmStart", "spine",
//           "keepEffectorOrientation", "byKind": {"leg": {"solver", "settings"}}},
//    "contacts": {"enabled", "heightOn", "heightOff", "speedOn", "speedOff", "minDuration", "blendTime",
//                 "clampToFloor", "lowerToReach", "mapFloor"},
//    "smoothing": {"enabled", "sigma"}, "bake": {"fps", "clipName", "keepTargetClips"}}

// Reads `object` over `options` (absent keys keep their value). A wrong type, an unknown name or an unknown
// key is a kInvalidData error naming `file` and the key's JSON path under `path` ("/methods/0/retarget").
Status readRetargetOptions(const nlohmann::json& object, const std::string& path, const std::string& file,
                           RetargetOptions& options);

// Every field of `options`, in the form readRetargetOptions reads back to the same options.
nlohmann::json toJson(const RetargetOptions& options);

}  // namespace rigforge
