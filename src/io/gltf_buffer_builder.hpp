#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rigforge::gltf {

// Packs the binary data of an exported glTF into buffer 0: one bufferView per accessor or image, each
// starting on a 4-byte boundary, tightly packed (no byteStride), with the ARRAY_BUFFER or
// ELEMENT_ARRAY_BUFFER target only where glTF expects one. Accessors get min/max when asked (POSITION,
// animation input), as the glTF-Validator requires. The bytes are kept one block per view (each padded to
// 4 bytes), not in one growing array: a long clip's buffer is never copied while it grows, and the GLB is
// assembled from the blocks, each released once copied, so that the buffer is in memory about once.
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

  // Length of the packed buffer, bytes (a multiple of 4; 0 when nothing was added).
  size_t byteLength() const { return byteLength_; }
  // Appends the packed buffer to `out` block by block, releasing each block once copied.
  void moveInto(std::string& out);
  // The packed buffer as one array (for a data URI), releasing the blocks.
  std::vector<std::uint8_t> takeBytes();

 private:
  int addAccessor(int view, int componentType, size_t count, int type);
  // Appends every block to `out` (a string or a byte array), releasing each once copied.
  template <typename Bytes>
  void drainInto(Bytes& out);

  tinygltf::Model& model_;
  std::vector<std::vector<std::uint8_t>> blocks_;  // one per view, in order, each padded to 4 bytes
  size_t byteLength_ = 0;                          // sum of the blocks' sizes, bytes
};

}  // namespace rigforge::gltf
