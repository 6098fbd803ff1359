#pragma once

#include <assimp/matrix4x4.h>
#include <assimp/quaternion.h>
#include <assimp/types.h>
#include <assimp/vector3.h>

#include <string>
#include <unordered_map>
#include <vector>

#include "rigforge/core/character.hpp"

struct aiNode;
struct aiScene;

namespace rigforge::assimp_detail {

// How the aiNode tree maps onto the one skeleton of the imported Character: a joint per node, and the lookups
// that bones and animation channels need (they name nodes by their original, possibly duplicate, names).
struct NodeMapping {
  std::unordered_map<const aiNode*, int> jointOfNode;        // every node → its joint
  std::unordered_map<std::string, int> jointOfOriginalName;  // a node name as in the file → first such joint
  std::vector<const aiNode*> nodeOfJoint;                    // joint → the node it came from
};

// State shared by the steps of one Assimp import: the scene being read, where it came from, the Character
// being filled and the node mapping the later steps look joints up in. Warnings go to character.source.
struct ImportContext {
  const aiScene& scene;
  std::string path;       // the file being read, for messages
  std::string directory;  // folder of the file, where external textures are looked for
  Character& character;
  NodeMapping nodes;

  void warn(std::string message) { character.source.warnings.push_back(std::move(message)); }
};

// Assimp stores matrices row-major with a1..a4 as the first row; Eigen's comma initializer is row-wise too.
inline Mat4 toMat4(const aiMatrix4x4& m) {
  Mat4 result;
  result << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return result;
}

inline Vec3 toVec3(const aiVector3D& v) { return Vec3(v.x, v.y, v.z); }

inline Quat toQuat(const aiQuaternion& q) { return Quat(q.w, q.x, q.y, q.z); }

inline std::string toString(const aiString& s) { return std::string(s.data, s.length); }

}  // namespace rigforge::assimp_detail
