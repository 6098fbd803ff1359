#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sstream>

#include "arrays.hpp"
#include "bindings.hpp"
#include "errors.hpp"
#include "rigforge/core/character.hpp"
#include "transforms.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

// The elements of `items` as Python objects that refer into them (no copy) and keep `owner` alive. The
// vectors of a Character never change size from Python, so the references stay valid.
template <typename Item>
py::list referencesTo(std::vector<Item>& items, py::handle owner) {
  py::list out;
  for (Item& item : items) out.append(py::cast(&item, py::return_value_policy::reference_internal, owner));
  return out;
}

template <typename Owner, typename Item>
auto listOf(std::vector<Item> Owner::*member) {
  return [member](py::object self) { return referencesTo(self.cast<Owner&>().*member, self); };
}

void bindTransform(py::module_& module) {
  py::class_<Transform>(
      module, "Transform",
      "A rigid transform with scale, applied as T·R·S to column vectors (glTF's convention): "
      "translation in metres, rotation a unit quaternion (x, y, z, w), per-axis scale.")
      .def(py::init([](const Vec3& translation, const Vec4& rotation, const Vec3& scale) {
             return Transform{translation, quatFromXyzw(rotation, "rotation"), scale};
           }),
           py::arg("translation") = Vec3::Zero(), py::arg("rotation") = Vec4(0, 0, 0, 1),
           py::arg("scale") = Vec3::Ones())
      .def_readwrite("translation", &Transform::translation, "(3,) float32, metres in the parent's space")
      .def_property(
          "rotation", [](const Transform& t) { return xyzwOf(t.rotation); },
          [](Transform& t, const Vec4& xyzw) { t.rotation = quatFromXyzw(xyzw, "rotation"); },
          "(4,) float32 unit quaternion x, y, z, w (normalized when set)")
      .def_readwrite("scale", &Transform::scale, "(3,) float32 per-axis factors")
      .def("matrix", &Transform::matrix, "The 4 × 4 matrix T·R·S (float32).")
      .def_static(
          "from_matrix", [](const Mat4& m) { return Transform::fromMatrix(m); }, py::arg("matrix"),
          "Decomposes an affine 4 × 4 matrix into translation, rotation and scale (shear is dropped).")
      .def("apply", &Transform::apply, py::arg("point"), "The point (3,) moved by the transform.")
      .def("__mul__", [](const Transform& parent, const Transform& child) { return parent * child; })
      .def("__repr__", [](const Transform& t) {
        std::ostringstream out;
        const Vec4 q = xyzwOf(t.rotation);
        out << "Transform(translation=[" << t.translation.x() << ", " << t.translation.y() << ", "
            << t.translation.z() << "], rotation=[" << q.x() << ", " << q.y() << ", " << q.z() << ", "
            << q.w() << "], scale=[" << t.scale.x() << ", " << t.scale.y() << ", " << t.scale.z() << "])";
        return out.str();
      });
}

void bindSkeleton(py::module_& module) {
  py::class_<Skeleton>(
      module, "Skeleton",
      "A joint hierarchy in parent-before-child order with unique names and a local rest transform "
      "per joint (metres, in the parent's space). Arrays returned are copies; assigning one "
      "replaces the values.")
      .def(py::init<>())
      .def_readwrite("name", &Skeleton::name, "the skeleton's name")
      .def_property_readonly(
          "joint_names", [](const Skeleton& s) { return s.jointNames; }, "list[str]")
      .def_property_readonly(
          "parents", [](const Skeleton& s) { return intsOf(s.parents); },
          "(J,) int32: each joint's parent, -1 for a root")
      .def_property_readonly("joint_count", &Skeleton::jointCount, "joints (J)")
      .def_property_readonly(
          "rest_pose", [](const Skeleton& s) { return Pose{s.restPose}; },
          "The rest pose as a Pose (a copy).")
      .def_property(
          "rest_translations", [](const Skeleton& s) { return translationsOf(s.restPose); },
          [](Skeleton& s, const py::array& a) { setTranslations(s.restPose, a, "rest_translations"); },
          "(J, 3) float32, metres in each parent's space")
      .def_property(
          "rest_rotations", [](const Skeleton& s) { return rotationsOf(s.restPose); },
          [](Skeleton& s, const py::array& a) { setRotations(s.restPose, a, "rest_rotations"); },
          "(J, 4) float32 unit quaternions x, y, z, w")
      .def_property(
          "rest_scales", [](const Skeleton& s) { return scalesOf(s.restPose); },
          [](Skeleton& s, const py::array& a) { setScales(s.restPose, a, "rest_scales"); }, "(J, 3) float32")
      .def(
          "add_joint",
          [](Skeleton& s, std::string name, int parent, const Transform& rest) {
            if (parent < kNoParent || parent >= s.jointCount())
              throwUsage("add_joint: expected a parent in [-1, " + std::to_string(s.jointCount() - 1) +
                         "], found " + std::to_string(parent));
            if (name.empty() || s.findJoint(name) >= 0)
              throwUsage("add_joint: expected a new, non-empty joint name, found '" + name + "'");
            return s.addJoint(std::move(name), parent, rest);
          },
          py::arg("name"), py::arg("parent") = kNoParent, py::arg("rest") = Transform{},
          "Appends a joint and returns its index.")
      .def("find_joint", &Skeleton::findJoint, py::arg("name"), "Index of the joint called name, or -1.")
      .def("children", &Skeleton::children, py::arg("joint"), "Direct children of joint, in index order.")
      .def("depth", &Skeleton::depth, py::arg("joint"), "Number of ancestors of joint (0 for a root).")
      .def(
          "validate", [](const Skeleton& s) { check(s.validate()); },
          "Raises rigforge.Error naming the first joint that breaks an invariant.")
      .def("__len__", &Skeleton::jointCount)
      .def("__repr__", [](const Skeleton& s) {
        return "<rigforge.Skeleton '" + s.name + "' with " + std::to_string(s.jointCount()) + " joints>";
      });

  py::class_<Pose>(module, "Pose",
                   "Local transforms of every joint of one skeleton at one instant (in each parent's space). "
                   "Arrays returned are copies; assigning one replaces the values.")
      .def(py::init([](int joints) {
             if (joints < 0) throwUsage("Pose: expected a joint count >= 0");
             return Pose{std::vector<Transform>(static_cast<size_t>(joints))};
           }),
           py::arg("joint_count") = 0)
      .def_static("rest", &Pose::rest, py::arg("skeleton"), "The skeleton's rest pose.")
      .def_property_readonly("joint_count", &Pose::jointCount, "joints of the pose")
      .def_property(
          "translations", [](const Pose& p) { return translationsOf(p.local); },
          [](Pose& p, const py::array& a) { setTranslations(p.local, a, "translations"); }, "(J, 3) float32")
      .def_property(
          "rotations", [](const Pose& p) { return rotationsOf(p.local); },
          [](Pose& p, const py::array& a) { setRotations(p.local, a, "rotations"); },
          "(J, 4) float32 unit quaternions x, y, z, w")
      .def_property(
          "scales", [](const Pose& p) { return scalesOf(p.local); },
          [](Pose& p, const py::array& a) { setScales(p.local, a, "scales"); }, "(J, 3) float32")
      .def("__len__", &Pose::jointCount)
      .def("__getitem__",
           [](const Pose& p, int joint) {
             if (joint < 0 || joint >= p.jointCount())
               throw py::index_error("joint " + std::to_string(joint));
             return p.local[static_cast<size_t>(joint)];
           })
      .def("__setitem__",
           [](Pose& p, int joint, const Transform& t) {
             if (joint < 0 || joint >= p.jointCount())
               throw py::index_error("joint " + std::to_string(joint));
             p.local[static_cast<size_t>(joint)] = t;
           })
      .def(
          "copy", [](const Pose& p) { return p; }, "A copy of the pose.");
}

void bindMeshes(py::module_& module) {
  py::class_<Primitive>(
      module, "Primitive",
      "One drawable part of a mesh. Vertex arrays are numpy views of the character's memory "
      "(no copy): positions, normals, tangents, texcoords and colours are writable in place; "
      "indices, joints and weights are read-only (rig or weights functions replace them). "
      "Skinned primitives are in bind space, rigid ones in their node's space, metres.")
      .def_property(
          "positions",
          [](py::object self) { return viewOfVectors(self.cast<Primitive&>().positions, self, true); },
          [](Primitive& p, const py::array& a) { assignVectors(p.positions, a, "positions"); },
          "(V, 3) float32 view, metres")
      .def_property(
          "normals",
          [](py::object self) { return viewOfVectors(self.cast<Primitive&>().normals, self, true); },
          [](Primitive& p, const py::array& a) { assignVectors(p.normals, a, "normals"); },
          "(V, 3) float32 view of unit normals, or (0, 3)")
      .def_property_readonly(
          "tangents",
          [](py::object self) { return viewOfVectors(self.cast<Primitive&>().tangents, self, true); },
          "(V, 4) float32 view: xyz unit tangent, w the bitangent sign, or (0, 4)")
      .def_property_readonly(
          "texcoords0",
          [](py::object self) { return viewOfVectors(self.cast<Primitive&>().texcoords0, self, true); },
          "(V, 2) float32 view of UV set 0, or (0, 2)")
      .def_property_readonly(
          "texcoords1",
          [](py::object self) { return viewOfVectors(self.cast<Primitive&>().texcoords1, self, true); },
          "(V, 2) float32 view of UV set 1, or (0, 2)")
      .def_property_readonly(
          "colors0",
          [](py::object self) { return viewOfVectors(self.cast<Primitive&>().colors0, self, true); },
          "(V, 4) float32 view of linear RGBA, or (0, 4)")
      .def_property_readonly(
          "indices",
          [](py::object self) {
            const Primitive& p = self.cast<Primitive&>();
            return viewOf(p.indices.data(), p.indices.size() / 3, 3, 3 * sizeof(std::uint32_t), self, false);
          },
          "(T, 3) uint32 read-only view of counter-clockwise triangles")
      .def_property_readonly(
          "joints",
          [](py::object self) {
            const VertexInfluences& v = self.cast<Primitive&>().influences;
            const size_t per = static_cast<size_t>(v.perVertex);
            return viewOf(v.joints.data(), static_cast<size_t>(v.vertexCount()), per,
                          per * sizeof(std::uint16_t), self, false);
          },
          "(V, K) uint16 read-only view: indices into the skin's joints, K = 4 or 8 (0 when not skinned)")
      .def_property_readonly(
          "weights",
          [](py::object self) {
            const VertexInfluences& v = self.cast<Primitive&>().influences;
            const size_t per = static_cast<size_t>(v.perVertex);
            return viewOf(v.weights.data(), static_cast<size_t>(v.vertexCount()), per, per * sizeof(float),
                          self, false);
          },
          "(V, K) float32 read-only view: each row sorted by decreasing weight, summing to 1")
      .def_property_readonly(
          "influences_per_vertex", [](const Primitive& p) { return p.influences.perVertex; },
          "4 or 8 for a skinned primitive, 0 otherwise")
      .def_readonly("material", &Primitive::material, "index into Character.materials, -1 for the default")
      .def_property_readonly("vertex_count", &Primitive::vertexCount, "vertices (V)")
      .def_property_readonly("triangle_count", &Primitive::triangleCount, "triangles (T)");

  py::class_<Mesh>(module, "Mesh", "A named set of primitives drawn together (a glTF mesh).")
      .def_readwrite("name", &Mesh::name, "the mesh's name")
      .def_property_readonly("primitives", listOf(&Mesh::primitives),
                             "list[Primitive], referring into the mesh")
      .def_property_readonly("vertex_count", &Mesh::vertexCount, "vertices of all primitives")
      .def_property_readonly("triangle_count", &Mesh::triangleCount, "triangles of all primitives")
      .def("__repr__", [](const Mesh& m) {
        return "<rigforge.Mesh '" + m.name + "': " + std::to_string(m.primitives.size()) + " primitives, " +
               std::to_string(m.vertexCount()) + " vertices>";
      });

  py::class_<Skin>(module, "Skin", "The joints a mesh's influences index, with their inverse bind matrices.")
      .def_readonly("name", &Skin::name, "the skin's name")
      .def_readonly("skeleton", &Skin::skeleton, "index into Character.skeletons")
      .def_property_readonly(
          "joints", [](const Skin& s) { return intsOf(s.joints); },
          "(N,) int32 skeleton joint indices (a copy)")
      .def_property_readonly(
          "inverse_bind_matrices", [](const Skin& s) { return matricesOf(s.inverseBindMatrices); },
          "(N, 4, 4) float32: bind (mesh) space → joint space (a copy)");

  py::class_<MeshInstance>(module, "MeshInstance", "Places a mesh on a skeleton's joint, optionally skinned.")
      .def_readonly("mesh", &MeshInstance::mesh, "index into Character.meshes")
      .def_readonly("skeleton", &MeshInstance::skeleton, "index into Character.skeletons")
      .def_readonly("node", &MeshInstance::node, "joint the mesh hangs from, -1 for none")
      .def_readonly("skin", &MeshInstance::skin, "index into Character.skins, -1 for a rigid mesh");

  py::class_<Material>(module, "Material",
                       "A glTF metallic-roughness material (the main factors; the rest is kept "
                       "for a lossless save).")
      .def_readonly("name", &Material::name, "the material's name")
      .def_readonly("base_color_factor", &Material::baseColorFactor, "(4,) linear RGBA")
      .def_property_readonly(
          "base_color_texture", [](const Material& m) { return m.baseColorTexture.texture; },
          "index of the base-colour texture, -1 for none")
      .def_readonly("metallic_factor", &Material::metallicFactor, "in [0, 1]")
      .def_readonly("roughness_factor", &Material::roughnessFactor, "in [0, 1]")
      .def_readonly("alpha_mode", &Material::alphaMode, "'OPAQUE', 'MASK' or 'BLEND'")
      .def_readonly("double_sided", &Material::doubleSided, "both faces drawn");
}

template <typename Value>
void bindTrack(py::module_& module, const char* name, int columns) {
  py::class_<Track<Value>>(module, name,
                           "Keyframes of one property of one joint: times (K,) in seconds, values (K, N), or "
                           "(3K, N) for 'CUBICSPLINE' (in-tangent, value, out-tangent per key). Copies.")
      .def_property_readonly(
          "times", [](const Track<Value>& t) { return copyOf(t.times.data(), {t.keyCount()}); },
          "(K,) float32 key times, seconds")
      .def_property_readonly(
          "values",
          [columns](const Track<Value>& t) {
            py::array_t<float> out(
                {static_cast<py::ssize_t>(t.values.size()), static_cast<py::ssize_t>(columns)});
            float* target = out.mutable_data();
            for (const Value& v : t.values) {
              if constexpr (std::is_same_v<Value, Quat>) {
                target = std::copy(v.coeffs().data(), v.coeffs().data() + 4, target);
              } else {
                target = std::copy(v.data(), v.data() + 3, target);
              }
            }
            return out;
          },
          "(K, N) float32 key values (rotations x, y, z, w), (3K, N) for CUBICSPLINE")
      .def_property_readonly(
          "interpolation", [](const Track<Value>& t) { return toString(t.interpolation); },
          "'STEP', 'LINEAR' or 'CUBICSPLINE' (glTF's names)")
      .def_property_readonly("key_count", &Track<Value>::keyCount, "keys (K)")
      .def("__len__", &Track<Value>::keyCount);
}

void bindClips(py::module_& module) {
  bindTrack<Vec3>(module, "Vec3Track", 3);
  bindTrack<Quat>(module, "RotationTrack", 4);
  py::class_<JointTracks>(module, "JointTracks",
                          "The animated properties of one joint (each track may be empty).")
      .def_readonly("joint", &JointTracks::joint, "index into the clip's skeleton")
      .def_property_readonly(
          "translation",
          [](py::object self) {
            return py::cast(&self.cast<JointTracks&>().translation,
                            py::return_value_policy::reference_internal, self);
          },
          "Vec3Track of local translations, metres")
      .def_property_readonly(
          "rotation",
          [](py::object self) {
            return py::cast(&self.cast<JointTracks&>().rotation, py::return_value_policy::reference_internal,
                            self);
          },
          "RotationTrack of local rotations (x, y, z, w)")
      .def_property_readonly(
          "scale",
          [](py::object self) {
            return py::cast(&self.cast<JointTracks&>().scale, py::return_value_policy::reference_internal,
                            self);
          },
          "Vec3Track of per-axis scales");

  py::class_<AnimationClip>(
      module, "AnimationClip",
      "A named motion of one skeleton of a Character: per-joint tracks with their own key "
      "times. A joint without tracks holds its rest pose.")
      .def_readwrite("name", &AnimationClip::name, "the clip's name (str)")
      .def_readonly("skeleton", &AnimationClip::skeleton, "index into Character.skeletons")
      .def_property_readonly("tracks", listOf(&AnimationClip::tracks),
                             "list[JointTracks], referring into the clip")
      .def_property_readonly("start_time", &AnimationClip::startTime, "seconds")
      .def_property_readonly("end_time", &AnimationClip::endTime, "seconds")
      .def_property_readonly("duration", &AnimationClip::duration, "seconds")
      .def_property_readonly("max_key_count", &AnimationClip::maxKeyCount, "largest key count of any track")
      .def_property_readonly("estimated_fps", &AnimationClip::estimatedFps,
                             "frames per second from the median key spacing, 0 without two keys")
      .def(
          "find_tracks",
          [](py::object self, int joint) -> py::object {
            const JointTracks* tracks = self.cast<AnimationClip&>().findTracks(joint);
            if (tracks == nullptr) return py::none();
            return py::cast(tracks, py::return_value_policy::reference_internal, self);
          },
          py::arg("joint"), "The tracks of a joint, or None.")
      .def("__repr__", [](const AnimationClip& c) {
        std::ostringstream out;
        out << "<rigforge.AnimationClip '" << c.name << "': " << c.duration() << " s, " << c.maxKeyCount()
            << " keys, " << c.tracks.size() << " joints>";
        return out.str();
      });
}

void bindCharacter(py::module_& module) {
  py::class_<SourceInfo>(module, "SourceInfo",
                         "Where a Character came from and what was done to it on loading.")
      .def_readonly("file", &SourceInfo::file, "path it was loaded from")
      .def_readonly("format", &SourceInfo::format, "'glTF', 'GLB', 'BVH' or the Assimp format name")
      .def_readonly("metres_per_unit", &SourceInfo::metresPerUnit,
                    "scale applied to the file's lengths to get metres")
      .def_readonly("detected_unit", &SourceInfo::detectedUnit, "'m', 'cm', 'inch', … as detected or forced")
      .def_readonly("detected_up", &SourceInfo::detectedUp, "'+Y' or '+Z'")
      .def_readonly("conversions", &SourceInfo::conversions, "list[str]: each conversion applied")
      .def_readonly("warnings", &SourceInfo::warnings, "list[str]: each repair or dropped feature");

  py::class_<Character>(
      module, "Character",
      "Skeletons, meshes with their skins and placements, clips and materials, in metres, +Y up, "
      "facing +Z. Lists refer into the character (no copy); their lengths change only through "
      "functions that return a new Character.")
      .def(py::init<>())
      .def_readwrite("name", &Character::name, "the character's name (str)")
      .def_property_readonly("skeletons", listOf(&Character::skeletons), "list[Skeleton]")
      .def_property_readonly("meshes", listOf(&Character::meshes), "list[Mesh]")
      .def_property_readonly("instances", listOf(&Character::instances), "list[MeshInstance]")
      .def_property_readonly("skins", listOf(&Character::skins), "list[Skin]")
      .def_property_readonly("clips", listOf(&Character::clips), "list[AnimationClip]")
      .def_property_readonly("materials", listOf(&Character::materials), "list[Material]")
      .def_property_readonly(
          "texture_count", [](const Character& c) { return c.textures.size(); },
          "textures kept for a lossless save")
      .def_property_readonly(
          "image_count", [](const Character& c) { return c.images.size(); },
          "encoded images kept for a lossless save")
      .def_property_readonly(
          "source",
          [](py::object self) {
            return py::cast(&self.cast<Character&>().source, py::return_value_policy::reference_internal,
                            self);
          },
          "SourceInfo: the file, its format and what loading converted, repaired or dropped")
      .def("find_clip", &Character::findClip, py::arg("name"), "Index of the clip called name, or -1.")
      .def(
          "validate", [](const Character& c) { check(c.validate()); },
          "Raises rigforge.Error naming the first element that breaks an invariant.")
      .def(
          "copy", [](const Character& c) { return c; }, "A deep copy.")
      .def("__copy__", [](const Character& c) { return c; })
      .def(
          "__deepcopy__", [](const Character& c, py::dict) { return c; }, py::arg("memo"))
      .def("__repr__", [](const Character& c) {
        int vertices = 0;
        for (const Mesh& mesh : c.meshes) vertices += mesh.vertexCount();
        std::ostringstream out;
        out << "<rigforge.Character '" << c.name << "': " << c.skeletons.size() << " skeletons ("
            << (c.skeletons.empty() ? 0 : c.skeletons.front().jointCount()) << " joints in the first), "
            << c.meshes.size() << " meshes (" << vertices << " vertices), " << c.clips.size() << " clips>";
        return out.str();
      });
}

}  // namespace

void bindCore(py::module_& module) {
  bindTransform(module);
  bindSkeleton(module);
  bindMeshes(module);
  bindClips(module);
  bindCharacter(module);
}

}  // namespace rigforge::python
