#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rigforge/core/math.hpp"
#include "rigforge/core/result.hpp"

namespace rigforge {

inline constexpr int kMaxInfluences = 8;

// Per-vertex joint influences of a skinned primitive, stored flat with a fixed count per vertex (4 or 8) so
// skinning streams through them. `joints` index the Skin's joint list (like glTF's JOINTS_n), not the
// skeleton. Within a vertex, influences are sorted by decreasing weight and the weights sum to one; unused
// slots have weight 0 and joint 0.
struct VertexInfluences {
  int perVertex = 0;                  // 0 (not skinned), 4 or 8
  std::vector<std::uint16_t> joints;  // vertexCount × perVertex indices into Skin::joints
  std::vector<float> weights;         // vertexCount × perVertex weights in [0, 1]

  bool empty() const { return perVertex == 0; }
  int vertexCount() const { return perVertex == 0 ? 0 : static_cast<int>(weights.size()) / perVertex; }
};

// One drawable part of a mesh: vertex attributes, triangles and a material. Attributes other than positions
// are either empty or have one entry per vertex. Vertex space follows glTF: a rigid primitive is in the space
// of the node its MeshInstance hangs from; a skinned primitive is in bind space (the space the skin's inverse
// bind matrices map from, model space at bind time), and its node's transform does not apply.
struct Primitive {
  std::vector<Vec3> positions;         // #V in node space (rigid) or bind space (skinned), metres
  std::vector<Vec3> normals;           // #V unit vectors, same space
  std::vector<Vec4> tangents;          // #V xyz unit tangent, w = ±1 bitangent sign
  std::vector<Vec2> texcoords0;        // #V UV set 0
  std::vector<Vec2> texcoords1;        // #V UV set 1
  std::vector<Vec4> colors0;           // #V linear RGBA in [0, 1]
  std::vector<std::uint32_t> indices;  // 3 × #triangles vertex indices, counter-clockwise front faces
  VertexInfluences influences;         // skin weights, empty for a static primitive
  int material = -1;                   // index into Character::materials, -1 for the default material

  int vertexCount() const { return static_cast<int>(positions.size()); }
  int triangleCount() const { return static_cast<int>(indices.size() / 3); }
};

// A named set of primitives drawn together (a glTF mesh). Placed in a scene by a MeshInstance.
struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;

  int vertexCount() const;
  int triangleCount() const;
};

// Binds a mesh to joints: the joint list the mesh's influences index into, and for each of those joints the
// inverse bind matrix that takes mesh-space positions into that joint's space at bind time.
struct Skin {
  std::string name;
  int skeleton = 0;                       // index into Character::skeletons
  std::vector<int> joints;                // skeleton joint indices, referenced by VertexInfluences::joints
  std::vector<Mat4> inverseBindMatrices;  // one per entry of `joints`: mesh (bind) space → joint space
};

// Places a mesh in the scene: attached to a joint (glTF node) of a skeleton and optionally deformed by a
// skin.
struct MeshInstance {
  int mesh = 0;      // index into Character::meshes
  int skeleton = 0;  // index into Character::skeletons
  int node = -1;     // joint the mesh hangs from, -1 for none (the mesh sits at the origin)
  int skin = -1;     // index into Character::skins, -1 for a rigid mesh
};

// Sorts a vertex's influences by decreasing weight and rescales the weights to sum to one. Returns the sum
// before normalization (0 when every weight was zero: the vertex is then bound fully to its first joint).
float normalizeInfluences(std::uint16_t* joints, float* weights, int count);

// Area-weighted vertex normals of a triangle mesh: `positions` (#V), `indices` (3 × #T into positions). Unit
// length; (0, 1, 0) for a vertex of zero-area faces only. Indices out of range are skipped.
std::vector<Vec3> computeVertexNormals(std::span<const Vec3> positions,
                                       std::span<const std::uint32_t> indices);

}  // namespace rigforge
