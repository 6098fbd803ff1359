#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "progress.hpp"
#include "rigforge/kinematics/clip_sampler.hpp"
#include "rigforge/kinematics/forward_kinematics.hpp"
#include "rigforge/kinematics/skinning.hpp"
#include "transforms.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

void requireMatching(const Skeleton& skeleton, const Pose& pose) {
  if (pose.jointCount() != skeleton.jointCount())
    throwUsage("pose: expected " + std::to_string(skeleton.jointCount()) +
               " joints (the skeleton's), found " + std::to_string(pose.jointCount()));
}

const Skeleton& skeletonOf(const Character& character, int skeleton) {
  if (skeleton < 0 || skeleton >= static_cast<int>(character.skeletons.size()))
    throwUsage("skeleton: expected an index below " + std::to_string(character.skeletons.size()) +
               ", found " + std::to_string(skeleton));
  return character.skeletons[static_cast<size_t>(skeleton)];
}

const AnimationClip& clipOf(const Character& character, const py::object& clip) {
  int index = -1;
  if (py::isinstance<py::str>(clip)) {
    index = character.findClip(clip.cast<std::string>());
    if (index < 0) throwUsage("clip: no clip called '" + clip.cast<std::string>() + "'");
  } else {
    if (!py::isinstance<py::int_>(clip)) throwUsage("clip: expected an index or a name");
    index = clip.cast<int>();
    if (index < 0 || index >= static_cast<int>(character.clips.size()))
      throwUsage("clip: expected an index below " + std::to_string(character.clips.size()) + ", found " +
                 std::to_string(index));
  }
  return character.clips[static_cast<size_t>(index)];
}

// Model-space vertex positions of every primitive placed on `skeleton` posed by `pose`: skinned primitives
// by linear blend skinning, rigid ones moved by their node. One (V, 3) array per primitive, instance by
// instance.
std::vector<py::array_t<float>> posedVertices(const Character& character, const Pose& pose,
                                              int skeletonIndex) {
  const Skeleton& skeleton = skeletonOf(character, skeletonIndex);
  requireMatching(skeleton, pose);
  std::vector<std::vector<Vec3>> posed;
  Status status = withoutGil([&]() -> Status {
    const std::vector<Mat4> model = computeModelMatrices(skeleton, pose);
    for (const MeshInstance& instance : character.instances) {
      if (instance.skeleton != skeletonIndex) continue;
      const Mesh& mesh = character.meshes[static_cast<size_t>(instance.mesh)];
      std::vector<Mat4> skinMatrices;
      if (instance.skin >= 0) {
        const Skin& skin = character.skins[static_cast<size_t>(instance.skin)];
        skinMatrices.resize(skin.joints.size());
        computeSkinMatrices(skin, model, skinMatrices);
      }
      for (const Primitive& primitive : mesh.primitives) {
        if (instance.skin >= 0 && !primitive.influences.empty()) {
          Primitive out;
          if (Status skinned = skinPrimitive(primitive, skinMatrices, out); !skinned) return skinned;
          posed.push_back(std::move(out.positions));
        } else {
          const Mat4 node = instance.node >= 0 ? model[static_cast<size_t>(instance.node)] : Mat4::Identity();
          std::vector<Vec3> moved(primitive.positions.size());
          for (size_t v = 0; v < moved.size(); ++v)
            moved[v] = (node * primitive.positions[v].homogeneous()).head<3>();
          posed.push_back(std::move(moved));
        }
      }
    }
    return {};
  });
  check(status);
  std::vector<py::array_t<float>> out;
  for (const std::vector<Vec3>& positions : posed) out.push_back(copyOfVectors(positions));
  return out;
}

}  // namespace

void bindKinematics(py::module_& module) {
  module.def(
      "model_matrices",
      [](const Skeleton& skeleton, const Pose& pose) {
        requireMatching(skeleton, pose);
        return matricesOf(computeModelMatrices(skeleton, pose));
      },
      py::arg("skeleton"), py::arg("pose"),
      "Forward kinematics: (J, 4, 4) float32 joint → model matrices (column vectors: m[j] @ p).");
  module.def(
      "joint_positions",
      [](const Skeleton& skeleton, const Pose& pose) {
        requireMatching(skeleton, pose);
        return copyOfVectors(computeJointPositions(skeleton, pose));
      },
      py::arg("skeleton"), py::arg("pose"), "(J, 3) float32 model-space joint positions, metres.");
  module.def(
      "sample",
      [](const Skeleton& skeleton, const AnimationClip& clip, float time) {
        if (Status valid = clip.validate(skeleton.jointCount()); !valid) check(valid);
        return samplePose(skeleton, clip, time);
      },
      py::arg("skeleton"), py::arg("clip"), py::arg("time"),
      "The clip's pose at time seconds (clamped to the clip's range).");
  module.def(
      "sample_positions",
      [](const Character& character, const py::object& clip, const std::vector<float>& times) {
        const AnimationClip& chosen = clipOf(character, clip);
        const Skeleton& skeleton = skeletonOf(character, chosen.skeleton);
        check(chosen.validate(skeleton.jointCount()));
        std::vector<Vec3> positions(times.size() * static_cast<size_t>(skeleton.jointCount()));
        withoutGil([&] {
          ClipSampler sampler(skeleton, chosen);
          Pose pose = Pose::rest(skeleton);
          std::vector<Transform> world(pose.local.size());
          for (size_t f = 0; f < times.size(); ++f) {
            sampler.sample(times[f], pose);
            computeWorldTransforms(skeleton.parents, pose.local, world);
            for (size_t j = 0; j < world.size(); ++j) positions[f * world.size() + j] = world[j].translation;
          }
          return 0;
        });
        return copyOfVectors(positions, {static_cast<py::ssize_t>(times.size()), skeleton.jointCount()});
      },
      py::arg("character"), py::arg("clip"), py::arg("times"),
      "Model-space joint positions of a clip (index or name) of the character at each time: (F, J, 3) "
      "float32, "
      "metres, on the clip's skeleton.");
  module.def(
      "posed_vertices", &posedVertices, py::arg("character"), py::arg("pose"), py::arg("skeleton") = 0,
      "Model-space positions of every primitive placed on the skeleton posed by pose: skinned primitives by "
      "linear blend skinning, rigid ones by their node. A list with one (V, 3) float32 array per primitive, "
      "instance by instance (Character.instances order).");
}

}  // namespace rigforge::python
