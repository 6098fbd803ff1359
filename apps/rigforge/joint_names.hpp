#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/character.hpp"

namespace rigforge::cli {

// Joint names given on the command line. Names may contain ':' (Mixamo's "mixamorig:LeftArm"), so a pair
// ROOT:EFFECTOR is split at the ':' that leaves two joints of the skeleton, and a name that is not a joint
// gets an error naming the argument, the file and the closest joint names.
struct JointPair {
  std::string root;      // joint name before the chosen ':'
  std::string effector;  // joint name after it
};

// Up to three names of `names` closest to `wanted` by edit distance (case-insensitive, each name also taken
// without its namespace prefix such as "mixamorig:"), quoted and comma-separated; "none" when `names` is
// empty.
std::string closeJointNames(const std::vector<std::string>& names, std::string_view wanted);

// Index of the joint called `name` in `skeleton`, or a kUsage error located at `argument` in `file`.
Result<int> findArgumentJoint(const Skeleton& skeleton, const std::string& name, const std::string& argument,
                              const std::string& file);

// Success when some skeleton of `character` has a joint called `name`; otherwise a kUsage error located at
// `argument` in `file`, with the closest names of every skeleton.
Status requireCharacterJoint(const Character& character, const std::string& name, const std::string& argument,
                             const std::string& file);

// `text` split at the one ':' whose two sides are both joints of `skeleton`. kUsage errors located at
// `argument` in `file` when no split or several splits name two joints; they list the splits tried.
Result<JointPair> splitJointPair(const Skeleton& skeleton, const std::string& text,
                                 const std::string& argument, const std::string& file);

}  // namespace rigforge::cli
