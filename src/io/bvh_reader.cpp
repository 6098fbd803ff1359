#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <unordered_set>
#include <vector>

#include "bvh_euler.hpp"
#include "bvh_parser.hpp"
#include "rigforge/document/atomic_file.hpp"
#include "rigforge/io/bvh.hpp"
#include "rigforge/kinematics/character_transform.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "unit_detection.hpp"

namespace rigforge {

namespace {

using bvh::ParsedFile;
using bvh::ParsedJoint;

// Names every End Site "<parent>_End", adding a number when that name is taken.
void nameEndSites(std::vector<ParsedJoint>& joints) {
  std::unordered_set<std::string> taken;
  for (const ParsedJoint& joint : joints) {
    if (!joint.endSite) taken.insert(joint.name);
  }
  for (ParsedJoint& joint : joints) {
    if (!joint.endSite) continue;
    const std::string base = joints[joint.parent].name + "_End";
    std::string name = base;
    for (int n = 2; taken.count(name) != 0; ++n) name = base + std::to_string(n);
    joint.name = name;
    taken.insert(name);
  }
}

// The local transform of `joint` in `frame`: position channels replace the matching OFFSET components, and
// the rotation channels compose in the order written, R = R_first · R_second · R_third.
void frameTransform(const ParsedJoint& joint, const float* values, Vec3* translation, Quat* rotation) {
  *translation = joint.offset;
  *rotation = Quat::Identity();
  for (int c = 0; c < joint.channelCount; ++c) {
    const bvh::Channel channel = joint.channels[c];
    const float value = values[joint.firstValue + c];
    if (bvh::isPosition(channel)) {
      (*translation)[bvh::axisOf(channel)] = value;
    } else {
      *rotation = *rotation * bvh::axisRotation(bvh::axisOf(channel), value);
    }
  }
  rotation->normalize();
}

Character buildCharacter(ParsedFile& parsed, const std::string& stem) {
  Character character;
  character.name = stem;
  Skeleton skeleton;
  skeleton.name = stem;
  for (const ParsedJoint& joint : parsed.joints) {
    skeleton.addJoint(joint.name, joint.parent, Transform{joint.offset});
  }
  AnimationClip clip;
  clip.name = stem;
  clip.skeleton = 0;
  std::vector<float> times(static_cast<std::size_t>(parsed.frameCount));
  for (int f = 0; f < parsed.frameCount; ++f)
    times[f] = static_cast<float>(static_cast<double>(f) * parsed.frameTime);
  for (int j = 0; j < static_cast<int>(parsed.joints.size()); ++j) {
    const ParsedJoint& joint = parsed.joints[j];
    if (joint.channelCount == 0 || parsed.frameCount == 0) continue;
    const bool hasPosition =
        std::any_of(joint.channels.begin(), joint.channels.begin() + joint.channelCount, bvh::isPosition);
    const bool hasRotation =
        !std::all_of(joint.channels.begin(), joint.channels.begin() + joint.channelCount, bvh::isPosition);
    JointTracks& tracks = clip.tracksFor(j);
    if (hasPosition) {
      tracks.translation.times = times;
      tracks.translation.values.resize(times.size());
    }
    if (hasRotation) {
      tracks.rotation.times = times;
      tracks.rotation.values.resize(times.size());
    }
    Quat previous = Quat::Identity();
    for (int f = 0; f < parsed.frameCount; ++f) {
      Vec3 translation;
      Quat rotation;
      frameTransform(joint, parsed.values.data() + static_cast<std::size_t>(f) * parsed.valuesPerFrame,
                     &translation, &rotation);
      if (rotation.dot(previous) < 0.0f) rotation.coeffs() = -rotation.coeffs();
      previous = rotation;
      if (hasPosition) tracks.translation.values[f] = translation;
      if (hasRotation) tracks.rotation.values[f] = rotation;
    }
  }
  character.skeletons.push_back(std::move(skeleton));
  character.clips.push_back(std::move(clip));
  return character;
}

// Joint positions (file units) for unit and up detection: the rest pose when it is tallest along Y or Z (a
// figure standing in a Y-up or Z-up file), else the first frame: a rest pose without height, or one
// stretched along X (Maya and MotionBuilder exports whose zero pose lies along the bones), says nothing of
// the figure's height or up.
std::vector<Vec3> detectionPoints(const Character& character, const ParsedFile& parsed) {
  const Skeleton& skeleton = character.skeletons[0];
  std::vector<Vec3> points = computeJointPositions(skeleton, Pose::rest(skeleton));
  Eigen::AlignedBox3f box;
  for (const Vec3& p : points) box.extend(p);
  const Vec3 extent = box.sizes();
  const bool standing =
      std::max(extent.y(), extent.z()) > 0.0f && std::max(extent.y(), extent.z()) >= extent.x();
  if (standing || parsed.frameCount == 0) return points;
  Pose first = Pose::rest(skeleton);
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    frameTransform(parsed.joints[j], parsed.values.data(), &first.local[j].translation,
                   &first.local[j].rotation);
  }
  return computeJointPositions(skeleton, first);
}

}  // namespace

Result<Character> parseBvh(std::string_view text, const std::string& nameForErrors,
                           const ImportOptions& options) {
  if (options.metresPerUnit && !(*options.metresPerUnit > 0.0f && std::isfinite(*options.metresPerUnit))) {
    return makeError(ErrorCode::kUsage,
                     "expected a positive metresPerUnit, found " + std::to_string(*options.metresPerUnit),
                     nameForErrors);
  }
  Result<ParsedFile> parsed = bvh::parseBvhText(text, nameForErrors);
  if (!parsed) return parsed.error();
  nameEndSites(parsed->joints);
  const std::string stem = std::filesystem::path(nameForErrors).stem().string();
  Character character = buildCharacter(*parsed, stem.empty() ? std::string("bvh") : stem);
  character.source.file = nameForErrors;
  character.source.format = "BVH";
  if (parsed->extraFrames > 0) {
    character.source.warnings.push_back("Ignored " + std::to_string(parsed->extraFrames) +
                                        " frame line(s) from line " + std::to_string(parsed->firstExtraLine) +
                                        " on, after the " + std::to_string(parsed->frameCount) +
                                        " frames that 'Frames:' declares.");
  }

  const std::vector<Vec3> points = detectionPoints(character, *parsed);
  const UnitDetection detection = detectUnitsAndUp(points, true, options);
  character.source.detectedUnit = detection.unit;
  character.source.detectedUp = toString(detection.up);
  character.source.metresPerUnit = detection.metresPerUnit;
  character.source.conversions.push_back("Detected: " + detection.reason);
  if (options.convertToMetresYUp) {
    if (Status s = convertUnitsAndAxes(character, detection.metresPerUnit, detection.up); !s) {
      Error e = s.error();
      e.file = nameForErrors;
      return e;
    }
  } else {
    character.source.warnings.push_back("Lengths and axes kept as in the file (" + detection.unit + ", " +
                                        toString(detection.up) + " up) because conversion was turned off.");
  }
  if (Status s = character.validate(); !s) {
    Error e = s.error();
    e.file = nameForErrors;
    return e;
  }
  return character;
}

Result<Character> loadBvh(const std::string& path, const ImportOptions& options) {
  Result<std::string> text = readFileText(path);
  if (!text) return text.error();
  return parseBvh(*text, path, options);
}

}  // namespace rigforge
