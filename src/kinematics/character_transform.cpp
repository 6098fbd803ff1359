#include "rigforge/kinematics/character_transform.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"

// How the change is distributed (x' = A·x with A = T·R·S in model space):
//
// * Roots: rest and tracks get x' = t + R·S·x for translations and q' = R·q for rotations (tangents of cubic
//   tracks are derivatives and get R·S, respectively R, without the offset).
// * Other joints keep their rotations and scales; their translations t (rest and tracks) become C·t with
//   C = L⁻¹·S·L, L the linear part of the parent's old model matrix. For a uniform scale C = s·I, so this is
//   plain scaling and every model matrix becomes A·M·S⁻¹: joint positions, skinned and rigid geometry are
//   exact in every pose, and tracks keep their keys. For a per-axis scale L depends on the pose: a joint
//   whose ancestors have no rotation or scale track uses the rest L (exact at all times, keys kept);
//   otherwise its translation track is resampled at the union of its own keys and those ancestors'
//   rotation/scale keys with L sampled there (exact joint positions at those keys, linear in between).
// * Inverse bind matrices become D·IBM·A⁻¹ and skinned vertices A·v, with D = M'⁻¹·A·M the per-joint
//   difference between the new and the transformed old rest model matrices (S for uniform scale). Rigid
//   meshes hanging from joint n get D(n)·v, rigid meshes at the origin A·v. With a per-axis scale D is taken
//   at the rest pose, so skinned and rigid geometry is exact at rest; in another pose it is exact where the
//   joint's rotation from rest commutes with S, otherwise each part keeps its rest-frame scaling
//   (approximate).

namespace rigforge {

namespace {

Mat4 affineMatrix(const CharacterTransform& change) {
  Mat4 m = Mat4::Identity();
  m.topLeftCorner<3, 3>() = change.rotation.toRotationMatrix() * change.scale.asDiagonal();
  m.topRightCorner<3, 1>() = change.translation;
  return m;
}

bool isUniform(const Vec3& scale) { return scale.x() == scale.y() && scale.y() == scale.z(); }

// C = L⁻¹·S·L: the old model-frame scale S expressed in the frame whose model linear part is L.
Mat3 scaleInFrame(const Mat3& frame, const Vec3& scale) {
  const float determinant = frame.determinant();
  if (!std::isfinite(determinant) || std::abs(determinant) < 1e-12f) return scale.asDiagonal();
  return frame.inverse() * scale.asDiagonal() * frame;
}

// Applies `mapValue` to every key value of `track` and `mapTangent` to the tangents of a cubic spline.
template <typename Value, typename ValueMap, typename TangentMap>
void mapTrackValues(Track<Value>& track, ValueMap&& mapValue, TangentMap&& mapTangent) {
  const bool cubic = track.interpolation == Interpolation::kCubicSpline;
  for (size_t v = 0; v < track.values.size(); ++v) {
    const bool tangent = cubic && v % 3 != 1;
    track.values[v] = tangent ? mapTangent(track.values[v]) : mapValue(track.values[v]);
  }
}

// Sorted union of the key times of `timelines`.
std::vector<float> unionTimes(const std::vector<const std::vector<float>*>& timelines) {
  std::vector<float> times;
  for (const std::vector<float>* timeline : timelines)
    times.insert(times.end(), timeline->begin(), timeline->end());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

// Per-axis scale of one clip's non-root translations (see the note at the top of this file).
void scaleTranslationsPerAxis(const Skeleton& oldSkeleton, const std::vector<Mat4>& oldRestModel,
                              const AnimationClip& oldClip, const Vec3& scale, AnimationClip& clip) {
  const int jointCount = oldSkeleton.jointCount();
  std::vector<bool> animated(static_cast<size_t>(jointCount), false);  // has a rotation or scale track
  for (const JointTracks& tracks : oldClip.tracks) {
    animated[tracks.joint] = !tracks.rotation.empty() || !tracks.scale.empty();
  }
  struct Resampled {
    int joint;
    std::vector<float> times;
    bool step;
    Track<Vec3> track;
  };
  std::vector<Resampled> resampled;
  for (int joint = 0; joint < jointCount; ++joint) {
    const int parent = oldSkeleton.parents[joint];
    if (parent == kNoParent) continue;
    const JointTracks* own = oldClip.findTracks(joint);
    std::vector<const std::vector<float>*> timelines;
    bool step =
        own == nullptr || own->translation.empty() || own->translation.interpolation == Interpolation::kStep;
    for (int ancestor = parent; ancestor != kNoParent; ancestor = oldSkeleton.parents[ancestor]) {
      if (!animated[ancestor]) continue;
      const JointTracks* tracks = oldClip.findTracks(ancestor);
      if (!tracks->rotation.empty()) {
        timelines.push_back(&tracks->rotation.times);
        step = step && tracks->rotation.interpolation == Interpolation::kStep;
      }
      if (!tracks->scale.empty()) {
        timelines.push_back(&tracks->scale.times);
        step = step && tracks->scale.interpolation == Interpolation::kStep;
      }
    }
    const Mat3 restScale = scaleInFrame(oldRestModel[parent].topLeftCorner<3, 3>(), scale);
    if (timelines.empty()) {
      if (own == nullptr || own->translation.empty()) continue;
      Track<Vec3>& track = clip.tracksFor(joint).translation;
      const auto apply = [&](const Vec3& t) -> Vec3 { return restScale * t; };
      mapTrackValues(track, apply, apply);
      continue;
    }
    if (own != nullptr && !own->translation.empty()) timelines.push_back(&own->translation.times);
    resampled.push_back(Resampled{joint, unionTimes(timelines), step, {}});
  }
  if (resampled.empty()) return;
  // One pass over every key time of the clip: sample the old pose once per time and feed each joint's track.
  std::vector<const std::vector<float>*> all;
  for (const Resampled& entry : resampled) all.push_back(&entry.times);
  const std::vector<float> times = unionTimes(all);
  ClipSampler sampler(oldSkeleton, oldClip);
  Pose pose = Pose::rest(oldSkeleton);
  std::vector<Mat4> model(static_cast<size_t>(jointCount));
  std::vector<size_t> next(resampled.size(), 0);
  for (float time : times) {
    sampler.sample(time, pose);
    const ForwardKinematicsJob job{oldSkeleton.parents, pose.local, model};
    job.run();
    for (size_t r = 0; r < resampled.size(); ++r) {
      Resampled& entry = resampled[r];
      if (next[r] >= entry.times.size() || entry.times[next[r]] != time) continue;
      ++next[r];
      const int parent = oldSkeleton.parents[entry.joint];
      const Mat3 frameScale = scaleInFrame(model[parent].topLeftCorner<3, 3>(), scale);
      entry.track.times.push_back(time);
      entry.track.values.push_back(frameScale * pose.local[entry.joint].translation);
    }
  }
  for (Resampled& entry : resampled) {
    entry.track.interpolation = entry.step ? Interpolation::kStep : Interpolation::kLinear;
    clip.tracksFor(entry.joint).translation = std::move(entry.track);
  }
}

// The clip after the change: root tracks rotated and translated, every other translation scaled.
AnimationClip transformClip(const Skeleton& oldSkeleton, const std::vector<Mat4>& oldRestModel,
                            const AnimationClip& oldClip, const CharacterTransform& change) {
  AnimationClip clip = oldClip;
  const Mat3 linear = change.rotation.toRotationMatrix() * change.scale.asDiagonal();
  for (JointTracks& tracks : clip.tracks) {
    if (oldSkeleton.parents[tracks.joint] != kNoParent) continue;
    const auto point = [&](const Vec3& p) -> Vec3 { return change.translation + linear * p; };
    const auto direction = [&](const Vec3& d) -> Vec3 { return linear * d; };
    mapTrackValues(tracks.translation, point, direction);
    const auto rotate = [&](const Quat& q) -> Quat { return change.rotation * q; };
    mapTrackValues(tracks.rotation, rotate, rotate);
  }
  if (isUniform(change.scale)) {
    const float s = change.scale.x();
    for (JointTracks& tracks : clip.tracks) {
      if (oldSkeleton.parents[tracks.joint] == kNoParent) continue;
      for (Vec3& value : tracks.translation.values) value *= s;
    }
  } else {
    scaleTranslationsPerAxis(oldSkeleton, oldRestModel, oldClip, change.scale, clip);
  }
  return clip;
}

Skeleton transformSkeleton(const Skeleton& oldSkeleton, const std::vector<Mat4>& oldRestModel,
                           const CharacterTransform& change) {
  Skeleton skeleton = oldSkeleton;
  const Mat3 linear = change.rotation.toRotationMatrix() * change.scale.asDiagonal();
  for (int joint = 0; joint < skeleton.jointCount(); ++joint) {
    Transform& rest = skeleton.restPose[joint];
    const int parent = skeleton.parents[joint];
    if (parent == kNoParent) {
      rest.translation = change.translation + linear * rest.translation;
      rest.rotation = (change.rotation * rest.rotation).normalized();
    } else {
      rest.translation =
          scaleInFrame(oldRestModel[parent].topLeftCorner<3, 3>(), change.scale) * rest.translation;
    }
  }
  return skeleton;
}

// The vertex transform of one mesh and the matching transforms of its directions.
struct VertexMap {
  Mat4 points = Mat4::Identity();    // positions
  Mat3 normals = Mat3::Identity();   // inverse transpose of the linear part
  Mat3 tangents = Mat3::Identity();  // the linear part

  static VertexMap from(const Mat4& points) {
    VertexMap map;
    map.points = points;
    map.tangents = points.topLeftCorner<3, 3>();
    map.normals = map.tangents.inverse().transpose();
    return map;
  }
};

Vec3 unitOr(const Vec3& direction, const Vec3& fallback) {
  const float length = direction.norm();
  return length > 0.0f && std::isfinite(length) ? Vec3(direction / length) : fallback;
}

void transformMesh(Mesh& mesh, const VertexMap& map) {
  const Mat3 linear = map.points.topLeftCorner<3, 3>();
  const Vec3 offset = map.points.topRightCorner<3, 1>();
  for (Primitive& primitive : mesh.primitives) {
    for (Vec3& p : primitive.positions) p = linear * p + offset;
    for (Vec3& n : primitive.normals) n = unitOr(map.normals * n, n);
    for (Vec4& t : primitive.tangents) t.head<3>() = unitOr(map.tangents * t.head<3>(), t.head<3>());
  }
}

std::string describe(const CharacterTransform& change) {
  const Eigen::AngleAxisf angleAxis(change.rotation);
  char text[512];
  std::snprintf(
      text, sizeof text,
      "Applied a character transform: rotation %.3g° about (%.3g, %.3g, %.3g), scale (%.6g, %.6g, %.6g), "
      "translation (%.6g, %.6g, %.6g) m, to meshes, skeleton rest poses, inverse bind matrices and clips.",
      angleAxis.angle() * 180.0 / 3.14159265358979323846, angleAxis.axis().x(), angleAxis.axis().y(),
      angleAxis.axis().z(), change.scale.x(), change.scale.y(), change.scale.z(), change.translation.x(),
      change.translation.y(), change.translation.z());
  return text;
}

Status transformCharacter(Character& character, const CharacterTransform& requested, std::string sentence) {
  CharacterTransform change = requested;
  if (!change.rotation.coeffs().allFinite() || change.rotation.norm() < 1e-6f || !change.scale.allFinite() ||
      !change.translation.allFinite()) {
    return makeError(ErrorCode::kUsage, "expected a finite transform with a non-zero rotation quaternion");
  }
  if (change.scale.minCoeff() <= 0.0f) {
    return makeError(ErrorCode::kUsage,
                     "expected positive scale factors, found (" + std::to_string(change.scale.x()) + ", " +
                         std::to_string(change.scale.y()) + ", " + std::to_string(change.scale.z()) + ")");
  }
  change.rotation.normalize();
  if (Status status = character.validate(); !status) return status;
  const Mat4 affine = affineMatrix(change);
  const Mat4 affineInverse = affine.inverse();

  // Skeletons and clips, computed aside so nothing changes if a step fails.
  const size_t skeletonCount = character.skeletons.size();
  std::vector<std::vector<Mat4>> oldRest(skeletonCount), newRest(skeletonCount), difference(skeletonCount);
  std::vector<Skeleton> skeletons;
  skeletons.reserve(skeletonCount);
  for (size_t s = 0; s < skeletonCount; ++s) {
    const Skeleton& old = character.skeletons[s];
    oldRest[s] = computeModelMatrices(old, Pose::rest(old));
    skeletons.push_back(transformSkeleton(old, oldRest[s], change));
    newRest[s] = computeModelMatrices(skeletons[s], Pose::rest(skeletons[s]));
    difference[s].resize(oldRest[s].size());
    for (size_t joint = 0; joint < oldRest[s].size(); ++joint) {
      difference[s][joint] = newRest[s][joint].inverse() * affine * oldRest[s][joint];
      if (!difference[s][joint].allFinite()) {
        return makeError(ErrorCode::kInvalidData, "expected invertible rest matrices, found a singular one",
                         {}, "skeleton '" + old.name + "' joint '" + old.jointNames[joint] + "'");
      }
    }
  }
  std::vector<AnimationClip> clips;
  clips.reserve(character.clips.size());
  for (const AnimationClip& clip : character.clips) {
    clips.push_back(transformClip(character.skeletons[clip.skeleton], oldRest[clip.skeleton], clip, change));
  }

  // How each instance's vertices move; a mesh placed by instances that need different maps is duplicated.
  const VertexMap modelMap = VertexMap::from(affine);
  std::vector<VertexMap> meshMaps(character.meshes.size(), modelMap);
  std::vector<bool> assigned(character.meshes.size(), false);
  std::vector<Mesh> extraMeshes;
  for (MeshInstance& instance : character.instances) {
    VertexMap map = modelMap;
    if (instance.skin == -1 && instance.node != -1)
      map = VertexMap::from(difference[instance.skeleton][instance.node]);
    if (!assigned[instance.mesh]) {
      assigned[instance.mesh] = true;
      meshMaps[instance.mesh] = map;
      continue;
    }
    if ((meshMaps[instance.mesh].points - map.points).cwiseAbs().maxCoeff() <= 1e-6f) continue;
    extraMeshes.push_back(character.meshes[instance.mesh]);
    transformMesh(extraMeshes.back(), map);
    instance.mesh = static_cast<int>(character.meshes.size() + extraMeshes.size() - 1);
  }

  for (Skin& skin : character.skins) {
    for (size_t i = 0; i < skin.joints.size(); ++i) {
      skin.inverseBindMatrices[i] =
          difference[skin.skeleton][skin.joints[i]] * skin.inverseBindMatrices[i] * affineInverse;
    }
  }
  for (size_t m = 0; m < character.meshes.size(); ++m) transformMesh(character.meshes[m], meshMaps[m]);
  for (Mesh& mesh : extraMeshes) character.meshes.push_back(std::move(mesh));
  character.skeletons = std::move(skeletons);
  character.clips = std::move(clips);
  character.source.conversions.push_back(sentence.empty() ? describe(change) : std::move(sentence));
  return {};
}

}  // namespace

Status applyCharacterTransform(Character& character, const CharacterTransform& change) {
  return transformCharacter(character, change, {});
}

Status convertUnitsAndAxes(Character& character, float metresPerUnit, UpAxis fromUp) {
  if (!std::isfinite(metresPerUnit) || metresPerUnit <= 0.0f) {
    return makeError(ErrorCode::kUsage,
                     "expected a positive metres-per-unit factor, found " + std::to_string(metresPerUnit));
  }
  constexpr float kQuarterTurn = 1.57079632679489661923f;
  CharacterTransform change;
  change.scale = Vec3::Constant(metresPerUnit);
  switch (fromUp) {
    case UpAxis::kY:
      break;
    case UpAxis::kZ:  // +Z up → +Y up, −Y forward → +Z
      change.rotation = Quat(Eigen::AngleAxisf(-kQuarterTurn, Vec3::UnitX()));
      break;
    case UpAxis::kNegZ:  // −Z up → +Y up, +Y forward → +Z
      change.rotation = Quat(Eigen::AngleAxisf(kQuarterTurn, Vec3::UnitX()));
      break;
    case UpAxis::kX:  // +X up → +Y up
      change.rotation = Quat(Eigen::AngleAxisf(kQuarterTurn, Vec3::UnitZ()));
      break;
  }
  if (metresPerUnit == 1.0f && fromUp == UpAxis::kY) return {};
  char text[160];
  std::snprintf(text, sizeof text, "Converted lengths to metres (x %.6g) and the up axis from %s to +Y.",
                metresPerUnit, toString(fromUp));
  return transformCharacter(character, change, text);
}

}  // namespace rigforge
