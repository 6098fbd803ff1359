#include "gltf_buffer_builder.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include "gltf_accessors.hpp"

namespace rigforge::gltf {

int BufferBuilder::addView(const void* data, size_t byteCount, int target) {
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = byteLength_;
  view.byteLength = byteCount;
  view.target = target;
  const std::uint8_t* begin = static_cast<const std::uint8_t*>(data);
  const size_t padded = (byteCount + 3) & ~size_t{3};
  std::vector<std::uint8_t> block;
  block.reserve(padded);
  block.assign(begin, begin + byteCount);
  block.resize(padded, 0);
  byteLength_ += block.size();
  blocks_.push_back(std::move(block));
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

template <typename Bytes>
void BufferBuilder::drainInto(Bytes& out) {
  for (std::vector<std::uint8_t>& block : blocks_) {
    out.insert(out.end(), block.begin(), block.end());
    std::vector<std::uint8_t>().swap(block);
  }
  blocks_.clear();
  byteLength_ = 0;
}

void BufferBuilder::moveInto(std::string& out) { drainInto(out); }

std::vector<std::uint8_t> BufferBuilder::takeBytes() {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(byteLength_);
  drainInto(bytes);
  return bytes;
}

}  // namespace rigforge::gltf
