#include "gltf_tangents.hpp"

#include <cmath>

namespace rigforge::gltf {

void generateTangents(Primitive& primitive) {
  const size_t count = primitive.positions.size();
  if (primitive.normals.size() != count) return;
  std::vector<Vec3> tangents(count, Vec3::Zero());
  std::vector<Vec3> bitangents(count, Vec3::Zero());
  if (primitive.texcoords0.size() == count) {
    for (size_t t = 0; t + 2 < primitive.indices.size(); t += 3) {
      const std::uint32_t i0 = primitive.indices[t];
      const std::uint32_t i1 = primitive.indices[t + 1];
      const std::uint32_t i2 = primitive.indices[t + 2];
      const Vec3 e1 = primitive.positions[i1] - primitive.positions[i0];
      const Vec3 e2 = primitive.positions[i2] - primitive.positions[i0];
      const Vec2 d1 = primitive.texcoords0[i1] - primitive.texcoords0[i0];
      const Vec2 d2 = primitive.texcoords0[i2] - primitive.texcoords0[i0];
      const float determinant = d1.x() * d2.y() - d2.x() * d1.y();
      if (std::abs(determinant) < 1e-12f) continue;
      const Vec3 tangent = (e1 * d2.y() - e2 * d1.y()) / determinant;
      const Vec3 bitangent = (e2 * d1.x() - e1 * d2.x()) / determinant;
      for (std::uint32_t i : {i0, i1, i2}) {
        tangents[i] += tangent;
        bitangents[i] += bitangent;
      }
    }
  }
  primitive.tangents.resize(count);
  for (size_t v = 0; v < count; ++v) {
    const Vec3& normal = primitive.normals[v];
    Vec3 tangent = tangents[v] - normal * normal.dot(tangents[v]);
    if (!(tangent.norm() > 1e-8f) || !tangent.allFinite()) {
      tangent = normal.unitOrthogonal();
    }
    tangent.normalize();
    const float sign = normal.cross(tangent).dot(bitangents[v]) < 0.0f ? -1.0f : 1.0f;
    primitive.tangents[v] = Vec4(tangent.x(), tangent.y(), tangent.z(), sign);
  }
}

}  // namespace rigforge::gltf
