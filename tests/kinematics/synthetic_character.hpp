#pragma once

#include <random>
#include <string>
#include <vector>

#include "rigforge/core/character.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/skinning.hpp"

// A deterministic random character for kinematics tests: a branching skeleton with two roots, a skin over
// every joint of the first tree bound at the rest pose, a skinned mesh with four influences per vertex
// (normals and tangents included), a rigid mesh hanging from one joint, and one clip with linear, step and
// cubic tracks. Also the helpers that measure a character's world-space geometry (joint positions, skinned
// and rigid vertices) so tests compare characters before and after an edit.
namespace rigforge::testing {

struct SyntheticOptions {
  unsigned seed = 7;
  int joints = 12;                // joints of the main tree (a second, two-joint root tree is added)
  int vertices = 200;             // skinned vertices
  int frames = 31;                // keys of the clip, at 30 frames per second
  bool translationTracks = true;  // every joint gets a translation track (as in BVH files with full channels)
  bool jointScales = false;       // random uniform local scales in the rest pose
};

inline Quat randomRotation(std::mt19937& random, float maxAngle) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Vec3 axis(unit(random), unit(random), unit(random));
  if (axis.norm() < 1e-3f) axis = Vec3::UnitY();
  return Quat(Eigen::AngleAxisf(maxAngle * unit(random), axis.normalized()));
}

inline Vec3 randomVector(std::mt19937& random, float extent) {
  std::uniform_real_distribution<float> unit(-extent, extent);
  return Vec3(unit(random), unit(random), unit(random));
}

inline Character makeSyntheticCharacter(const SyntheticOptions& options = {}) {
  std::mt19937 random(options.seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  Character character;
  character.name = "synthetic";
  Skeleton& skeleton = character.skeletons.emplace_back();
  skeleton.name = "body";
  skeleton.addJoint("root", kNoParent, Transform{Vec3(0.2f, 1.0f, -0.1f), randomRotation(random, 1.0f)});
  for (int joint = 1; joint < options.joints; ++joint) {
    const int parent = static_cast<int>(unit(random) * static_cast<float>(joint)) % joint;
    Transform rest{randomVector(random, 0.3f), randomRotation(random, 1.5f)};
    if (options.jointScales) rest.scale = Vec3::Constant(0.8f + 0.4f * unit(random));
    skeleton.addJoint("joint" + std::to_string(joint), parent, rest);
  }
  const int prop =
      skeleton.addJoint("prop", kNoParent, Transform{Vec3(-0.5f, 0.0f, 0.3f), randomRotation(random, 1.0f)});
  skeleton.addJoint("propTip", prop, Transform{Vec3(0.0f, 0.25f, 0.0f), randomRotation(random, 0.5f)});

  const std::vector<Mat4> restModel = computeModelMatrices(skeleton, Pose::rest(skeleton));
  Skin& skin = character.skins.emplace_back();
  skin.name = "bodySkin";
  for (int joint = 0; joint < options.joints; ++joint) {
    skin.joints.push_back(joint);
    skin.inverseBindMatrices.push_back(restModel[joint].inverse());
  }

  Mesh& body = character.meshes.emplace_back();
  body.name = "body";
  Primitive& primitive = body.primitives.emplace_back();
  primitive.influences.perVertex = 4;
  for (int v = 0; v < options.vertices; ++v) {
    const int anchor = static_cast<int>(unit(random) * static_cast<float>(options.joints)) % options.joints;
    primitive.positions.push_back(restModel[anchor].topRightCorner<3, 1>() + randomVector(random, 0.1f));
    primitive.normals.push_back(randomVector(random, 1.0f).normalized());
    primitive.tangents.push_back(Vec4(0, 0, 0, unit(random) < 0.5f ? -1.0f : 1.0f));
    primitive.tangents.back().head<3>() = primitive.normals.back().unitOrthogonal();
    std::uint16_t joints[4];
    float weights[4];
    for (int i = 0; i < 4; ++i) {
      joints[i] = static_cast<std::uint16_t>(
          i == 0 ? anchor : static_cast<int>(unit(random) * options.joints) % options.joints);
      weights[i] = i == 0 ? 1.0f : unit(random);
    }
    normalizeInfluences(joints, weights, 4);
    primitive.influences.joints.insert(primitive.influences.joints.end(), joints, joints + 4);
    primitive.influences.weights.insert(primitive.influences.weights.end(), weights, weights + 4);
  }
  for (int v = 0; v + 2 < options.vertices; v += 3) {
    primitive.indices.insert(primitive.indices.end(),
                             {std::uint32_t(v), std::uint32_t(v + 1), std::uint32_t(v + 2)});
  }
  character.instances.push_back(MeshInstance{0, 0, -1, 0});

  Mesh& hat = character.meshes.emplace_back();
  hat.name = "hat";
  Primitive& rigid = hat.primitives.emplace_back();
  for (int v = 0; v < 6; ++v) {
    rigid.positions.push_back(randomVector(random, 0.1f));
    rigid.normals.push_back(randomVector(random, 1.0f).normalized());
  }
  character.instances.push_back(MeshInstance{1, 0, options.joints - 1, -1});

  AnimationClip& clip = character.clips.emplace_back();
  clip.name = "wiggle";
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    JointTracks& tracks = clip.tracksFor(joint);
    const Transform& rest = skeleton.restPose[joint];
    tracks.rotation.interpolation = joint % 5 == 3 ? Interpolation::kStep : Interpolation::kLinear;
    for (int frame = 0; frame < options.frames; ++frame) {
      tracks.rotation.times.push_back(static_cast<float>(frame) / 30.0f);
      tracks.rotation.values.push_back(rest.rotation * randomRotation(random, 0.6f));
    }
    if (options.translationTracks || joint == 0) {
      tracks.translation.interpolation =
          joint % 4 == 2 ? Interpolation::kCubicSpline : Interpolation::kLinear;
      for (int frame = 0; frame < options.frames; frame += 2) {
        tracks.translation.times.push_back(static_cast<float>(frame) / 30.0f);
        const Vec3 value = rest.translation + randomVector(random, 0.05f);
        if (tracks.translation.interpolation == Interpolation::kCubicSpline) {
          tracks.translation.values.push_back(randomVector(random, 0.2f));
          tracks.translation.values.push_back(value);
          tracks.translation.values.push_back(randomVector(random, 0.2f));
        } else {
          tracks.translation.values.push_back(value);
        }
      }
    }
  }
  return character;
}

// Model-space joint positions of skeleton `skeleton` in `pose`.
inline std::vector<Vec3> jointPositions(const Character& character, const Pose& pose, int skeleton = 0) {
  return computeJointPositions(character.skeletons[skeleton], pose);
}

// Model-space vertices of every instance in `poses` (one pose per skeleton): skinned vertices by linear blend
// skinning, rigid ones by their node's model matrix. Normals go to `normals` when given.
inline std::vector<Vec3> worldVertices(const Character& character, const std::vector<Pose>& poses,
                                       std::vector<Vec3>* normals = nullptr) {
  std::vector<Vec3> result;
  for (const MeshInstance& instance : character.instances) {
    const std::vector<Mat4> model =
        computeModelMatrices(character.skeletons[instance.skeleton], poses[instance.skeleton]);
    for (const Primitive& primitive : character.meshes[instance.mesh].primitives) {
      if (instance.skin >= 0) {
        const Skin& skin = character.skins[instance.skin];
        std::vector<Mat4> skinMatrices(skin.joints.size());
        computeSkinMatrices(skin, model, skinMatrices);
        Primitive skinned;
        if (!skinPrimitive(primitive, skinMatrices, skinned).ok()) return {};
        result.insert(result.end(), skinned.positions.begin(), skinned.positions.end());
        if (normals != nullptr)
          normals->insert(normals->end(), skinned.normals.begin(), skinned.normals.end());
        continue;
      }
      const Mat4 place = instance.node >= 0 ? model[instance.node] : Mat4::Identity();
      const Mat3 normalMatrix = place.topLeftCorner<3, 3>().inverse().transpose();
      for (size_t v = 0; v < primitive.positions.size(); ++v) {
        result.push_back((place * primitive.positions[v].homogeneous()).head<3>());
        if (normals != nullptr) normals->push_back((normalMatrix * primitive.normals[v]).normalized());
      }
    }
  }
  return result;
}

inline std::vector<Pose> restPoses(const Character& character) {
  std::vector<Pose> poses;
  for (const Skeleton& skeleton : character.skeletons) poses.push_back(Pose::rest(skeleton));
  return poses;
}

// Poses of every skeleton at `time` of clip `clip` (skeletons without that clip stay at rest).
inline std::vector<Pose> clipPoses(const Character& character, int clip, float time) {
  std::vector<Pose> poses = restPoses(character);
  const AnimationClip& animation = character.clips[clip];
  poses[animation.skeleton] = samplePose(character.skeletons[animation.skeleton], animation, time);
  return poses;
}

// Largest distance between corresponding points.
inline float maxDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return 1e30f;
  float worst = 0.0f;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).norm());
  return worst;
}

}  // namespace rigforge::testing
