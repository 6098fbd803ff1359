#include "assimp_primitive.hpp"

#include <assimp/mesh.h>

#include <cmath>

#include "assimp_context.hpp"

namespace rigforge::assimp_detail {

namespace {

constexpr float kMinLength = 1e-12f;

// A unit vector perpendicular to `normal`.
Vec3 anyPerpendicular(const Vec3& normal) {
  const Vec3 axis = std::abs(normal.x()) < 0.9f ? Vec3::UnitX() : Vec3::UnitY();
  return normal.cross(axis).normalized();
}

void copyNormals(const aiMesh& mesh, Primitive& primitive, GeometryRepairs& repairs) {
  primitive.normals.resize(mesh.mNumVertices);
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    Vec3 normal = toVec3(mesh.mNormals[v]);
    const float length = normal.norm();
    if (!std::isfinite(length) || length < kMinLength) {
      normal = Vec3::UnitY();
      ++repairs.invalidNormals;
    } else {
      normal /= length;
    }
    primitive.normals[v] = normal;
  }
}

// Tangents orthogonalized against the normal (Gram-Schmidt); w = +1 when (normal × tangent) points along
// the bitangent, −1 when the UV mapping is mirrored.
void copyTangents(const aiMesh& mesh, Primitive& primitive, GeometryRepairs& repairs) {
  primitive.tangents.resize(mesh.mNumVertices);
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const Vec3& normal = primitive.normals[v];
    Vec3 tangent = toVec3(mesh.mTangents[v]);
    tangent -= normal * normal.dot(tangent);
    const float length = tangent.norm();
    if (!std::isfinite(length) || length < 1e-6f) {
      tangent = anyPerpendicular(normal);
      ++repairs.invalidTangents;
    } else {
      tangent /= length;
    }
    const Vec3 bitangent = toVec3(mesh.mBitangents[v]);
    const float sign = normal.cross(tangent).dot(bitangent) < 0.0f ? -1.0f : 1.0f;
    primitive.tangents[v] = Vec4(tangent.x(), tangent.y(), tangent.z(), sign);
  }
}

std::vector<Vec2> copyTexcoords(const aiVector3D* source, unsigned count, GeometryRepairs& repairs) {
  std::vector<Vec2> texcoords(count);
  for (unsigned v = 0; v < count; ++v) {
    Vec2 uv(source[v].x, source[v].y);
    if (!uv.allFinite()) {
      uv = Vec2::Zero();
      ++repairs.invalidTexcoords;
    }
    texcoords[v] = uv;
  }
  return texcoords;
}

std::vector<Vec4> copyColors(const aiColor4D* source, unsigned count, GeometryRepairs& repairs) {
  std::vector<Vec4> colors(count);
  for (unsigned v = 0; v < count; ++v) {
    Vec4 color(source[v].r, source[v].g, source[v].b, source[v].a);
    const Vec4 clamped = color.allFinite() ? Vec4(color.cwiseMax(0.0f).cwiseMin(1.0f)) : Vec4(Vec4::Ones());
    if (clamped != color) ++repairs.clampedColors;
    colors[v] = clamped;
  }
  return colors;
}

}  // namespace

Primitive convertPrimitive(const aiMesh& mesh, GeometryRepairs& repairs) {
  Primitive primitive;
  const unsigned count = mesh.mNumVertices;
  primitive.positions.resize(count);
  for (unsigned v = 0; v < count; ++v) primitive.positions[v] = toVec3(mesh.mVertices[v]);
  if (mesh.mNormals != nullptr) copyNormals(mesh, primitive, repairs);
  if (mesh.mNormals != nullptr && mesh.mTangents != nullptr && mesh.mBitangents != nullptr) {
    copyTangents(mesh, primitive, repairs);
  }
  if (mesh.mTextureCoords[0] != nullptr)
    primitive.texcoords0 = copyTexcoords(mesh.mTextureCoords[0], count, repairs);
  if (mesh.mTextureCoords[1] != nullptr)
    primitive.texcoords1 = copyTexcoords(mesh.mTextureCoords[1], count, repairs);
  if (mesh.mColors[0] != nullptr) primitive.colors0 = copyColors(mesh.mColors[0], count, repairs);

  primitive.indices.reserve(static_cast<size_t>(mesh.mNumFaces) * 3);
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) {
      ++repairs.nonTriangleFaces;
      continue;
    }
    primitive.indices.insert(primitive.indices.end(), face.mIndices, face.mIndices + 3);
  }
  primitive.material = static_cast<int>(mesh.mMaterialIndex);
  return primitive;
}

}  // namespace rigforge::assimp_detail
