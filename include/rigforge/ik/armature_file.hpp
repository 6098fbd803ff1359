#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"
#include "rigforge/ik/ik_armature.hpp"

namespace rigforge {

// The schema version this build reads and writes for "ik-armature" documents.
inline constexpr int kArmatureFileVersion = 1;

// An armature read from a file, with what the reader did not understand. The file names joints, so it is
// read against a skeleton; unknown keys are reported (and ignored) rather than silently dropped.
struct ArmatureFile {
  IkArmature armature;
  std::vector<std::string> warnings;  // one sentence per unknown key, naming its JSON path
};

// Reads an "ik-armature" JSON document (rigforge/document/json_document.hpp):
//   { "rigforge": "ik-armature", "version": 1, "name": "...", "mode": "sequential",
//     "settings": { "passes": 4, "damping": 0.1, "maxStepAngle": 0.3, "nullSpaceGain": 0 },
//     "order": ["spine", "leftArm"],
//     "chains": [ { "name": "leftArm", "root": "LeftShoulder", "effector": "LeftHand",
//                   "solver": "fabrik", "parameters": { "damping": 0.2, "poleVector": [0, 0, 1] },
//                   "weight": 1, "priority": 1,
//                   "constraints": [ { "joint": "LeftForeArm", "kind": "hinge", "axis": [1, 0, 0],
//                                      "min": -150, "max": 0 },
//                                    { "joint": "LeftArm", "kind": "ball-socket", "cone": 80 } ] } ] }
// Angles are in degrees in the file (radians in memory); "axis" is in the joint's rest frame. Errors carry
// the file and the JSON path: `arm.json:/chains/2/solver: expected one of [...], found "fabrk"`.
Result<ArmatureFile> parseArmature(std::string_view text, const std::string& nameForErrors,
                                   const Skeleton& skeleton);
Result<ArmatureFile> loadArmature(const std::string& path, const Skeleton& skeleton);

// The document text for `armature` (validated against `skeleton`, whose names it writes); solver parameters
// are written only where they differ from the defaults.
Result<std::string> armatureToText(const IkArmature& armature, const Skeleton& skeleton);
// Writes the document atomically.
Status saveArmature(const IkArmature& armature, const std::string& path, const Skeleton& skeleton);

}  // namespace rigforge
