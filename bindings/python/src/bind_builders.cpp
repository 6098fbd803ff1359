#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "errors.hpp"
#include "rigforge/core/character.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "transforms.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

// `array` as a C-contiguous array of `ndim` dimensions whose trailing extents are `trailing` (−1: any), or a
// usage error naming `what`.
template <typename Array>
Array shaped(const py::object& object, std::vector<py::ssize_t> trailing, const std::string& what,
             const std::string& expected) {
  Array array = Array::ensure(object);
  bool ok = array && array.ndim() == static_cast<py::ssize_t>(trailing.size()) + 1;
  for (size_t d = 0; ok && d < trailing.size(); ++d)
    ok = trailing[d] < 0 || array.shape(static_cast<py::ssize_t>(d + 1)) == trailing[d];
  if (!ok) throwUsage(what + ": expected an array of shape " + expected);
  return array;
}

std::vector<Vec3> vec3sOf(const py::object& object, const std::string& what) {
  const FloatArray array = shaped<FloatArray>(object, {3}, what, "(N, 3)");
  std::vector<Vec3> out(static_cast<size_t>(array.shape(0)));
  for (size_t i = 0; i < out.size(); ++i) {
    out[i] = Vec3(array.at(i, 0), array.at(i, 1), array.at(i, 2));
    if (!out[i].allFinite()) throwUsage(what + "[" + std::to_string(i) + "]: expected finite values");
  }
  return out;
}

// The primitive of `positions` and `triangles`, with normals and skin influences when given.
Primitive primitiveOf(const py::object& positions, const py::object& triangles, const py::object& normals,
                      const py::object& joints, const py::object& weights, int jointCount) {
  Primitive primitive;
  primitive.positions = vec3sOf(positions, "positions");
  const IndexArray faces = shaped<IndexArray>(triangles, {3}, "triangles", "(T, 3)");
  const std::int64_t vertices = primitive.vertexCount();
  primitive.indices.reserve(static_cast<size_t>(faces.size()));
  for (py::ssize_t i = 0; i < faces.size(); ++i) {
    const std::int64_t index = faces.data()[i];
    if (index < 0 || index >= vertices)
      throwUsage("triangles: expected vertex indices in [0, " + std::to_string(vertices - 1) + "], found " +
                 std::to_string(index));
    primitive.indices.push_back(static_cast<std::uint32_t>(index));
  }
  if (!normals.is_none()) {
    primitive.normals = vec3sOf(normals, "normals");
    if (primitive.normals.size() != primitive.positions.size())
      throwUsage("normals: expected one per vertex");
  }
  if (joints.is_none() != weights.is_none()) throwUsage("joints and weights: expected both or neither");
  if (!joints.is_none()) {
    const IndexArray jointArray = shaped<IndexArray>(joints, {-1}, "joints", "(V, K)");
    const FloatArray weightArray = shaped<FloatArray>(weights, {-1}, "weights", "(V, K)");
    const py::ssize_t per = jointArray.shape(1);
    if (jointArray.shape(0) != vertices || weightArray.shape(0) != vertices || weightArray.shape(1) != per ||
        per < 1 || per > kMaxInfluences) {
      throwUsage("joints and weights: expected arrays of shape (V, K) with V the vertex count and K in 1–8");
    }
    const int slots = per <= 4 ? 4 : 8;
    VertexInfluences& influences = primitive.influences;
    influences.perVertex = slots;
    influences.joints.assign(static_cast<size_t>(vertices * slots), 0);
    influences.weights.assign(static_cast<size_t>(vertices * slots), 0.0f);
    for (std::int64_t v = 0; v < vertices; ++v) {
      for (py::ssize_t k = 0; k < per; ++k) {
        const std::int64_t joint = jointArray.at(v, k);
        const float weight = weightArray.at(v, k);
        if (joint < 0 || joint >= jointCount || !std::isfinite(weight) || weight < 0.0f)
          throwUsage("joints and weights: vertex " + std::to_string(v) + " has joint " +
                     std::to_string(joint) + " (expected below " + std::to_string(jointCount) +
                     ") or weight " + std::to_string(weight) + " (expected finite, >= 0)");
        influences.joints[static_cast<size_t>(v * slots + k)] = static_cast<std::uint16_t>(joint);
        influences.weights[static_cast<size_t>(v * slots + k)] = weight;
      }
      normalizeInfluences(&influences.joints[static_cast<size_t>(v * slots)],
                          &influences.weights[static_cast<size_t>(v * slots)], slots);
    }
  }
  return primitive;
}

Character characterFromParts(const std::optional<Skeleton>& skeleton, const py::object& positions,
                             const py::object& triangles, const py::object& normals, const py::object& joints,
                             const py::object& weights, const std::vector<AnimationClip>& clips,
                             const std::string& name) {
  Character character;
  character.name = name;
  character.source.format = "python";
  if (skeleton) {
    check(skeleton->validate());
    character.skeletons.push_back(*skeleton);
  }
  if (!positions.is_none()) {
    const int jointCount = skeleton ? skeleton->jointCount() : 0;
    if (!joints.is_none() && !skeleton) throwUsage("joints: expected a skeleton for a skinned mesh");
    Mesh mesh;
    mesh.name = name.empty() ? "mesh" : name;
    mesh.primitives.push_back(primitiveOf(positions, triangles, normals, joints, weights, jointCount));
    character.meshes.push_back(std::move(mesh));
    MeshInstance instance{0, 0, -1, -1};
    if (!joints.is_none()) {
      Skin skin;
      skin.name = mesh.name;
      const std::vector<Mat4> model = computeModelMatrices(*skeleton, Pose::rest(*skeleton));
      for (int j = 0; j < jointCount; ++j) {
        skin.joints.push_back(j);
        skin.inverseBindMatrices.push_back(model[static_cast<size_t>(j)].inverse());
      }
      character.skins.push_back(std::move(skin));
      instance.skin = 0;
    }
    character.instances.push_back(instance);
  }
  for (const AnimationClip& clip : clips) {
    if (!skeleton) throwUsage("clips: expected a skeleton for them to move");
    check(clip.validate(skeleton->jointCount()));
    character.clips.push_back(clip);
    character.clips.back().skeleton = 0;
  }
  check(character.validate());
  return character;
}

AnimationClip clipFromPoses(const Skeleton& skeleton, const py::object& timesObject,
                            const py::object& translationsObject, const py::object& rotationsObject,
                            const py::object& scalesObject, const std::string& name) {
  const FloatArray times = shaped<FloatArray>(timesObject, {}, "times", "(F,)");
  const py::ssize_t frames = times.shape(0);
  const py::ssize_t joints = skeleton.jointCount();
  const std::string shape3 = "(" + std::to_string(frames) + ", " + std::to_string(joints) + ", 3)";
  const FloatArray translations = shaped<FloatArray>(translationsObject, {joints, 3}, "translations", shape3);
  const FloatArray rotations =
      shaped<FloatArray>(rotationsObject, {joints, 4}, "rotations",
                         "(" + std::to_string(frames) + ", " + std::to_string(joints) + ", 4)");
  std::optional<FloatArray> scales;
  if (!scalesObject.is_none()) scales = shaped<FloatArray>(scalesObject, {joints, 3}, "scales", shape3);
  if (translations.shape(0) != frames || rotations.shape(0) != frames ||
      (scales && scales->shape(0) != frames))
    throwUsage("translations, rotations and scales: expected one row per time (" + std::to_string(frames) +
               ")");
  AnimationClip clip;
  clip.name = name;
  for (py::ssize_t j = 0; j < joints; ++j) {
    JointTracks& tracks = clip.tracksFor(static_cast<int>(j));
    for (py::ssize_t f = 0; f < frames; ++f) {
      tracks.translation.times.push_back(times.at(f));
      tracks.translation.values.emplace_back(translations.at(f, j, 0), translations.at(f, j, 1),
                                             translations.at(f, j, 2));
      tracks.rotation.times.push_back(times.at(f));
      tracks.rotation.values.push_back(quatFromXyzw(
          Vec4(rotations.at(f, j, 0), rotations.at(f, j, 1), rotations.at(f, j, 2), rotations.at(f, j, 3)),
          "rotations[" + std::to_string(f) + ", " + std::to_string(j) + "]"));
      if (scales) {
        tracks.scale.times.push_back(times.at(f));
        tracks.scale.values.emplace_back(scales->at(f, j, 0), scales->at(f, j, 1), scales->at(f, j, 2));
      }
    }
  }
  check(clip.validate(skeleton.jointCount()));
  return clip;
}

}  // namespace

void bindBuilders(py::module_& module) {
  module.def(
      "make_character", &characterFromParts, py::kw_only(), py::arg("skeleton") = py::none(),
      py::arg("positions") = py::none(), py::arg("triangles") = py::none(), py::arg("normals") = py::none(),
      py::arg("joints") = py::none(), py::arg("weights") = py::none(),
      py::arg("clips") = std::vector<AnimationClip>{}, py::arg("name") = "",
      "A Character built from numpy data: an optional Skeleton, an optional mesh (positions (V, 3) metres "
      "in model space, triangles (T, 3) vertex indices counter-clockwise, normals (V, 3)), skinned to the "
      "skeleton at its rest pose when joints (V, K) skeleton joint indices and weights (V, K) are given "
      "(K up to 8; each row is sorted and normalized), rigid at the origin otherwise; and clips of that "
      "skeleton (from clip_from_poses). Raises UsageError for shapes or values that do not fit.");
  module.def(
      "clip_from_poses", &clipFromPoses, py::arg("skeleton"), py::arg("times"), py::arg("translations"),
      py::arg("rotations"), py::arg("scales") = py::none(), py::arg("name") = "",
      "An AnimationClip of linear keys from per-frame local poses: times (F,) seconds, strictly "
      "increasing; translations (F, J, 3) metres in each parent's space; rotations (F, J, 4) x, y, z, w "
      "(normalized); scales (F, J, 3) or None for no scale track.");
}

}  // namespace rigforge::python
