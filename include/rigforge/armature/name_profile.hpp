#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rigforge/armature/canonical_joint.hpp"
#include "rigforge/core/result.hpp"
#include "rigforge/core/skeleton.hpp"

namespace rigforge {

// One humanoid naming convention (Mixamo, CMU BVH, VRM 1.0, Unity, SMPL, Unreal, Godot, …): which joint
// names mean which canonical joint. Loaded from a JSON data file (kind "name-profile", version 1; the
// built-in ones live in data/profiles/ and are compiled into the library). Names compare case-insensitively,
// ignoring separators ("left_hip" = "LeftHip"), a namespace up to the last ':' or '|', and any of
// `prefixes` ("mixamorig_").
struct NameProfile {
  std::string name;                                  // short id, e.g. "mixamo"
  std::string description;                           // one line for people
  std::vector<std::string> prefixes;                 // optional name prefixes, e.g. "mixamorig:"
  std::vector<std::vector<std::string>> jointNames;  // per CanonicalJoint: accepted names, first = preferred
  std::vector<std::pair<std::string, CanonicalJoint>> keys;  // sorted comparison keys of every accepted name

  // The canonical joint a skeleton joint name stands for, or nullopt.
  std::optional<CanonicalJoint> find(std::string_view jointName) const;
  // The preferred name of `joint` in this convention (with the first prefix when `withPrefix`), or "" when
  // the convention has no such joint.
  std::string jointName(CanonicalJoint joint, bool withPrefix = false) const;
};

// A name profile read from a document, with what the reader did not understand.
struct NameProfileFile {
  NameProfile profile;
  std::vector<std::string> warnings;  // one per unknown top-level key, as "file: unknown key /colour"
};

// Parses a name-profile document; errors carry `nameForErrors` and the JSON path ("/joints/upperArm.X").
// Unknown top-level keys are warnings.
Result<NameProfileFile> parseNameProfile(std::string_view text, const std::string& nameForErrors);

// The profiles compiled into the library, in a fixed order (mixamo, cmu, biovision, vrm, unity, godot, smpl,
// unreal).
std::span<const NameProfile> builtinNameProfiles();
// The built-in profile called `name`, or nullptr.
const NameProfile* findNameProfile(std::string_view name);

// For the rig layer and others that generate skeletons: the preferred name of `joint` in built-in profile
// `profile` (e.g. ("mixamo", kUpperArmL) → "LeftArm", or "mixamorig:LeftArm" with `withPrefix`). Fails for
// an unknown profile or a joint the convention lacks.
Result<std::string> profileJointName(std::string_view profile, CanonicalJoint joint, bool withPrefix = false);

// The renaming from one convention to another, for CharacterRigOptions::jointNames and other generated
// skeletons: every name `from` accepts, as written and with each of its prefixes, → `to`'s preferred name of
// the same canonical joint (without prefix). Joints `to` lacks are left out.
std::map<std::string, std::string> profileRenaming(const NameProfile& from, const NameProfile& to);

// How well a skeleton's names follow a profile. `canonical` is filled for every joint whose name the profile
// knows (also when the fraction stays below the threshold, so callers can still use partial evidence).
struct ProfileMatch {
  const NameProfile* profile = nullptr;  // the best profile, nullptr when none reaches the threshold
  std::string bestName;   // name of the best-scoring profile even below the threshold, "" if none
  float fraction = 0.0f;  // matched / considered for the best profile, in [0, 1]
  int matched = 0;        // considered joints whose name the best profile knows
  int considered = 0;     // joints taken into account (not end sites, not set aside)
  std::vector<std::optional<CanonicalJoint>> canonical;  // per skeleton joint, from the best profile
};

// Scores every profile on the joints of `skeleton` for which `consider` is true (all joints when empty) and
// keeps the best: highest fraction of names known, ties broken by exact-case matches, then by the order of
// `profiles`. A profile counts as matched when its fraction reaches `threshold`.
ProfileMatch detectNameProfile(const Skeleton& skeleton, const std::vector<bool>& consider = {},
                               float threshold = 0.6f,
                               std::span<const NameProfile> profiles = builtinNameProfiles());

// The canonical joint any built-in profile assigns to `jointName` (first profile that knows it), or nullopt:
// the evidence chain extraction uses to keep knees, elbows, ankles and wrists whatever the convention.
std::optional<CanonicalJoint> guessCanonicalJoint(std::string_view jointName);

}  // namespace rigforge
