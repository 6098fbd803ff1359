#pragma once

#include "rigforge/core/mesh.hpp"

struct aiMesh;

namespace rigforge::assimp_detail {

// Repairs made while copying vertex data, summed over a whole import so each kind is reported once.
struct GeometryRepairs {
  int nonTriangleFaces = 0;  // point and line faces left in a triangle mesh, dropped
  int invalidNormals = 0;    // zero or non-finite normals replaced
  int invalidTangents = 0;   // zero, non-finite or parallel-to-normal tangents replaced
  int invalidTexcoords = 0;  // non-finite UVs set to 0
  int clampedColors = 0;     // vertex colours outside [0, 1] or non-finite, clamped
};

// Copies an aiMesh's vertex data into a Primitive: positions, unit normals, tangents with the bitangent sign
// in w (only with normals), UV sets 0 and 1 (u, v with Assimp's FlipUVs applied, so v = 0 is the top of the
// image as in glTF), vertex colours 0 and the triangle indices. The material index is the aiMesh's own.
// Influences are left empty: they depend on the skin (see assimp_skin.hpp).
Primitive convertPrimitive(const aiMesh& mesh, GeometryRepairs& repairs);

}  // namespace rigforge::assimp_detail
