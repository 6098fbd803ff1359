#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <vector>

namespace rigforge::gltf {

// Packs the binary data of an exported glTF into buffer 0: one bufferView per accessor or image, each
// starting on a 4-byte boundary, tightly packed (no byteStride), with the ARRAY_BUFFER or
// ELEMENT_ARRAY_BUFFER target only where glTF expects one. Accessors get min/max when asked (POSITION,
// animation input), as the glTF-Validator requires.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) {}

  // Appends `byteCount` bytes as a new bufferView and returns its index. `target` is 0 for none.
  int addView(const void* data, size_t byteCount, int target);

  // Appends `count` elements of TINYGLTF_TYPE `type` with float components and returns the accessor index.
  int addFloats(const float* data, size_t count, int type, int target, bool withBounds);
  // Vertex indices as UNSIGNED_SHORT when every index fits below 65535 (the restart value), else
  // UNSIGNED_INT.
  int addIndices(const std::vector<std::uint32_t>& indices, size_t vertexCount);
  // VEC4 joint indices as UNSIGNED_SHORT.
  int addJoints(const std::vector<std::uint16_t>& joints);

  // Moves the packed bytes into buffer 0 (no buffer when nothing was added).
  void finish();

 private:
  int addAccessor(int view, int componentType, size_t count, int type);

  tinygltf::Model& model_;
  std::vector<unsigned char> bytes_;
};

}  // namespace rigforge::gltf
