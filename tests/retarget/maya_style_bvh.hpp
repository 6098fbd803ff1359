#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/retarget/clip_bake.hpp"

// Re-writes a BVH motion (a character with one skeleton and one clip, metres, +Y up) the way Maya and
// MotionBuilder pipelines export it, keeping its world motion: for tests that a source convention changes
// nothing that the retargeter produces.
namespace rigforge::testing {

struct MayaStyle {
  bool boneAxes = false;       // joint frames turned so that each joint's first child lies on its local +X
  bool rootAboveHips = false;  // a "Root" joint on the floor under the hips carries the world placement
  bool positionsEverywhere = false;  // position channels on every joint (their values replace the offsets)
  bool zUp = false;                  // the world and the joint frames are Z-up (+Y up turned onto +Z)
  bool rootOffset = false;           // the top joint's OFFSET is not where any frame puts it
  int frames = 0;                    // > 0: only the first frames
};

namespace maya_detail {

struct Joint {
  std::string name;
  int parent = -1;
  bool endSite = false;
  Quat axes = Quat::Identity();  // rotation from the original joint frame to the written one
};

inline std::string number(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", static_cast<double>(value));
  return text;
}

inline std::string triple(const Vec3& v, float scale) {
  return number(v.x() * scale) + " " + number(v.y() * scale) + " " + number(v.z() * scale);
}

}  // namespace maya_detail

// The BVH text (centimetres, "Zrotation Xrotation Yrotation" channels) of `character`'s first clip in
// `style`. Leaves named *_End become End Sites.
inline std::string mayaStyleBvh(const Character& character, const MayaStyle& style) {
  using maya_detail::Joint;
  const Skeleton& skeleton = character.skeletons[0];
  const AnimationClip& clip = character.clips[0];
  const int n = skeleton.jointCount();
  const float cm = 100.0f;
  // World rotation of the written file: +Y up onto +Z (x, y, z) → (x, −z, y).
  const Quat world = style.zUp ? Quat(Eigen::AngleAxisf(1.5707963f, Vec3::UnitX())) : Quat::Identity();

  std::vector<int> firstChild(static_cast<size_t>(n), -1);
  for (int j = n - 1; j >= 0; --j) {
    const int parent = skeleton.parents[static_cast<size_t>(j)];
    if (parent != kNoParent) firstChild[static_cast<size_t>(parent)] = j;
  }
  std::vector<Joint> joints(static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) {
    Joint& joint = joints[static_cast<size_t>(j)];
    joint.name = skeleton.jointNames[static_cast<size_t>(j)];
    joint.parent = skeleton.parents[static_cast<size_t>(j)];
    joint.endSite = firstChild[static_cast<size_t>(j)] < 0 && joint.name.size() > 4 &&
                    joint.name.compare(joint.name.size() - 4, 4, "_End") == 0;
    // A Z-up file's joint frames are the world's axes: turned by world⁻¹ from the original ones.
    joint.axes = world.conjugate();
    const int child = firstChild[static_cast<size_t>(j)];
    if (style.boneAxes && child >= 0) {
      const Vec3 offset = skeleton.restPose[static_cast<size_t>(child)].translation;
      if (offset.norm() > 1e-6f) joint.axes = Quat::FromTwoVectors(Vec3::UnitX(), offset).normalized();
    } else if (style.boneAxes && joint.parent >= 0) {
      joint.axes = joints[static_cast<size_t>(joint.parent)].axes;
    }
  }
  const auto parentAxes = [&](int j) {
    const int parent = joints[static_cast<size_t>(j)].parent;
    return parent < 0 ? Quat::Identity() : joints[static_cast<size_t>(parent)].axes;
  };

  const std::vector<float> allTimes = retargetFrameTimes(clip, 0.0f);
  const size_t frames =
      style.frames > 0 ? std::min(allTimes.size(), static_cast<size_t>(style.frames)) : allTimes.size();
  // Per frame, the written local translation and rotation of every joint.
  std::vector<std::vector<Transform>> written(frames);
  std::vector<Vec3> ground(frames, Vec3::Zero());
  for (size_t f = 0; f < frames; ++f) {
    const Pose pose = samplePose(skeleton, clip, allTimes[f]);
    written[f].resize(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
      const Transform& local = pose.local[static_cast<size_t>(j)];
      const Quat p = parentAxes(j).conjugate();
      Transform& out = written[f][static_cast<size_t>(j)];
      out.translation = p * local.translation;
      out.rotation = (p * local.rotation * joints[static_cast<size_t>(j)].axes).normalized();
      if (joints[static_cast<size_t>(j)].parent < 0) {
        if (style.rootAboveHips) {
          ground[f] = Vec3(local.translation.x(), 0.0f, local.translation.z());
          out.translation -= ground[f];
        } else {
          out.translation = world * out.translation;
          out.rotation = (world * out.rotation).normalized();
        }
      }
    }
  }

  std::string text = "HIERARCHY\n";
  const std::string channels6 = "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  const std::string channels3 = "CHANNELS 3 Zrotation Xrotation Yrotation\n";
  int depth = 0;
  const auto indent = [&] { return std::string(static_cast<size_t>(2 * depth), ' '); };
  const Vec3 offsetShift = style.rootOffset ? Vec3(0.25f, 0.0f, 0.4f) : Vec3::Zero();
  if (style.rootAboveHips) {
    text += "ROOT Root\n{\n  OFFSET " + maya_detail::triple(offsetShift, cm) + "\n  " + channels6;
    depth = 1;
  }
  // Joints in file order close their braces when the next joint is not their descendant.
  std::vector<int> open;
  const auto hasPositions = [&](int j) {
    return style.positionsEverywhere || joints[static_cast<size_t>(j)].parent < 0;
  };
  for (int j = 0; j < n; ++j) {
    const Joint& joint = joints[static_cast<size_t>(j)];
    while (!open.empty() && open.back() != joint.parent) {
      open.pop_back();
      --depth;
      text += indent() + "}\n";
    }
    Vec3 offset = parentAxes(j).conjugate() * skeleton.restPose[static_cast<size_t>(j)].translation;
    if (joint.parent < 0 && !style.rootAboveHips) offset += offsetShift;
    if (joint.endSite) {
      text += indent() + "End Site\n" + indent() + "{\n" + indent() + "  OFFSET " +
              maya_detail::triple(offset, cm) + "\n" + indent() + "}\n";
      continue;
    }
    const bool top = joint.parent < 0 && !style.rootAboveHips;
    text += indent() + (top ? "ROOT " : "JOINT ") + joint.name + "\n" + indent() + "{\n";
    ++depth;
    text += indent() + "OFFSET " + maya_detail::triple(offset, cm) + "\n" + indent() +
            (hasPositions(j) ? channels6 : channels3);
    open.push_back(j);
  }
  while (depth > 0) {
    --depth;
    text += indent() + "}\n";
  }

  const float frameTime = frames > 1 ? allTimes[1] - allTimes[0] : 1.0f / 30.0f;
  text +=
      "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: " + maya_detail::number(frameTime) + "\n";
  const auto euler = [](const Quat& rotation) {
    const Vec3 zxy = rotation.toRotationMatrix().eulerAngles(2, 0, 1) * (180.0f / 3.14159265f);
    return maya_detail::number(zxy.x()) + " " + maya_detail::number(zxy.y()) + " " +
           maya_detail::number(zxy.z());
  };
  for (size_t f = 0; f < frames; ++f) {
    std::string line;
    if (style.rootAboveHips) line += maya_detail::triple(world * ground[f], cm) + " " + euler(world) + " ";
    for (int j = 0; j < n; ++j) {
      if (joints[static_cast<size_t>(j)].endSite) continue;
      const Transform& local = written[f][static_cast<size_t>(j)];
      if (hasPositions(j)) line += maya_detail::triple(local.translation, cm) + " ";
      line += euler(local.rotation) + " ";
    }
    line.back() = '\n';
    text += line;
  }
  return text;
}

}  // namespace rigforge::testing
