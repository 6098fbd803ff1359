#include "gltf_buffer_builder.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include "gltf_accessors.hpp"

namespace rigforge::gltf {

int BufferBuilder::addView(const void* data, size_t byteCount, int target) {
  bytes_.resize((bytes_.size() + 3) & ~size_t{3}, 0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = bytes_.size();
  view.byteLength = byteCount;
  view.target = target;
  const unsigned char* begin = static_cast<const unsigned char*>(data);
  bytes_.insert(bytes_.end(), begin, begin + byteCount);
  model_.bufferViews.push_back(std::move(view));
  return static_cast<int>(model_.bufferViews.size()) - 1;
}

int BufferBuilder::addAccessor(int view, int componentType, size_t count, int type) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.byteOffset = 0;
  accessor.componentType = componentType;
  accessor.count = count;
  accessor.type = type;
  model_.accessors.push_back(std::move(accessor));
  return static_cast<int>(model_.accessors.size()) - 1;
}

int BufferBuilder::addFloats(const float* data, size_t count, int type, int target, bool withBounds) {
  const size_t components = static_cast<size_t>(componentCount(type));
  const int view = addView(data, count * components * sizeof(float), target);
  const int index = addAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, count, type);
  if (withBounds) {
    tinygltf::Accessor& accessor = model_.accessors.back();
    accessor.minValues.assign(components, std::numeric_limits<double>::infinity());
    accessor.maxValues.assign(components, -std::numeric_limits<double>::infinity());
    for (size_t e = 0; e < count; ++e) {
      for (size_t c = 0; c < components; ++c) {
        const double value = data[e * components + c];
        accessor.minValues[c] = std::min(accessor.minValues[c], value);
        accessor.maxValues[c] = std::max(accessor.maxValues[c], value);
      }
    }
  }
  return index;
}

int BufferBuilder::addIndices(const std::vector<std::uint32_t>& indices, size_t vertexCount) {
  if (vertexCount <= 0xFFFF) {
    std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
    const int view =
        addView(narrow.data(), narrow.size() * sizeof(std::uint16_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    return addAccessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, indices.size(), TINYGLTF_TYPE_SCALAR);
  }
  const int view =
      addView(indices.data(), indices.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  return addAccessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, indices.size(), TINYGLTF_TYPE_SCALAR);
}

int BufferBuilder::addJoints(const std::vector<std::uint16_t>& joints) {
  const int view =
      addView(joints.data(), joints.size() * sizeof(std::uint16_t), TINYGLTF_TARGET_ARRAY_BUFFER);
  return addAccessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, joints.size() / 4, TINYGLTF_TYPE_VEC4);
}

void BufferBuilder::finish() {
  if (bytes_.empty()) return;
  bytes_.resize((bytes_.size() + 3) & ~size_t{3}, 0);
  tinygltf::Buffer buffer;
  buffer.data = std::move(bytes_);
  model_.buffers.push_back(std::move(buffer));
}

}  // namespace rigforge::gltf
