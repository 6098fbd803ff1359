#include "gltf_accessors.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "rigforge/core/coordinate_limit.hpp"

namespace rigforge::gltf {

namespace {

// Largest number of values one accessor may decode to; a file claiming more is rejected rather than allowed
// to exhaust memory (2^28 floats is 1 GiB).
constexpr std::uint64_t kMaxAccessorValues = std::uint64_t{1} << 28;

int componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// Byte offsets of each component inside one element. Matrix columns start on 4-byte boundaries (glTF's
// rule for MAT2/MAT3 with 1- or 2-byte components), so the element may be larger than components × size.
struct ElementLayout {
  std::array<std::uint32_t, 16> offsets{};
  std::uint32_t size = 0;
};

ElementLayout layoutOf(int type, int bytesPerComponent) {
  ElementLayout layout;
  const int components = componentCount(type);
  int rows = components;
  int columns = 1;
  if (type == TINYGLTF_TYPE_MAT2 || type == TINYGLTF_TYPE_MAT3 || type == TINYGLTF_TYPE_MAT4) {
    rows = type == TINYGLTF_TYPE_MAT2 ? 2 : (type == TINYGLTF_TYPE_MAT3 ? 3 : 4);
    columns = rows;
  }
  const std::uint32_t columnBytes = static_cast<std::uint32_t>(rows * bytesPerComponent);
  const std::uint32_t columnStride = columns > 1 ? (columnBytes + 3u) & ~3u : columnBytes;
  for (int c = 0; c < columns; ++c) {
    for (int r = 0; r < rows; ++r) {
      layout.offsets[static_cast<size_t>(c * rows + r)] =
          static_cast<std::uint32_t>(c) * columnStride + static_cast<std::uint32_t>(r * bytesPerComponent);
    }
  }
  layout.size = columnStride * static_cast<std::uint32_t>(columns);
  return layout;
}

template <typename Raw>
Raw load(const unsigned char* bytes) {
  Raw value;
  std::memcpy(&value, bytes, sizeof(Raw));
  return value;
}

float decodeFloat(const unsigned char* bytes, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const float v = load<std::int8_t>(bytes);
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const float v = load<std::uint8_t>(bytes);
      return normalized ? v / 255.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const float v = load<std::int16_t>(bytes);
      return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const float v = load<std::uint16_t>(bytes);
      return normalized ? v / 65535.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return static_cast<float>(load<std::uint32_t>(bytes));
    default:
      return load<float>(bytes);
  }
}

std::uint32_t decodeUint(const unsigned char* bytes, int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return load<std::uint8_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return load<std::uint16_t>(bytes);
    default:
      return load<std::uint32_t>(bytes);
  }
}

// A checked window into a buffer: the bytes of one bufferView.
struct ViewBytes {
  const unsigned char* data = nullptr;
  std::uint64_t length = 0;
  std::uint64_t stride = 0;  // 0 when the view does not set byteStride
};

Result<ViewBytes> viewBytes(const tinygltf::Model& model, int viewIndex, const std::string& file,
                            const std::string& referencedFrom) {
  if (viewIndex < 0 || static_cast<size_t>(viewIndex) >= model.bufferViews.size()) {
    return makeError(ErrorCode::kInvalidData,
                     "expected a bufferView index below " + std::to_string(model.bufferViews.size()) +
                         ", found " + std::to_string(viewIndex),
                     file, referencedFrom);
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(viewIndex)];
  const std::string where = jsonIndex("bufferViews", static_cast<size_t>(viewIndex));
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size()) {
    return makeError(ErrorCode::kInvalidData,
                     "expected a buffer index below " + std::to_string(model.buffers.size()) + ", found " +
                         std::to_string(view.buffer),
                     file, where + ".buffer");
  }
  const tinygltf::Buffer& buffer = model.buffers[static_cast<size_t>(view.buffer)];
  const std::uint64_t end = static_cast<std::uint64_t>(view.byteOffset) + view.byteLength;
  if (view.byteOffset > buffer.data.size() || end > buffer.data.size()) {
    return makeError(ErrorCode::kInvalidData,
                     "expected byteOffset + byteLength <= " + std::to_string(buffer.data.size()) +
                         " (the size of " + jsonIndex("buffers", static_cast<size_t>(view.buffer)) +
                         "), found " + std::to_string(view.byteOffset) + " + " +
                         std::to_string(view.byteLength),
                     file, where);
  }
  if (view.byteStride != 0 && (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0)) {
    return makeError(
        ErrorCode::kInvalidData,
        "expected byteStride a multiple of 4 in [4, 252], found " + std::to_string(view.byteStride), file,
        where + ".byteStride");
  }
  return ViewBytes{buffer.data.data() + view.byteOffset, view.byteLength, view.byteStride};
}

template <typename Value>
Value decode(const unsigned char* bytes, int componentType, bool normalized) {
  if constexpr (std::is_same_v<Value, float>) {
    return decodeFloat(bytes, componentType, normalized);
  } else {
    return decodeUint(bytes, componentType);
  }
}

template <typename Value>
Status applySparse(const tinygltf::Model& model, const tinygltf::Accessor& accessor, const std::string& where,
                   const std::string& file, const ElementLayout& layout, AccessorData<Value>& out) {
  const auto& sparse = accessor.sparse;
  if (sparse.count <= 0 || static_cast<size_t>(sparse.count) > accessor.count) {
    return makeError(ErrorCode::kInvalidData,
                     "expected a sparse count in [1, " + std::to_string(accessor.count) + "], found " +
                         std::to_string(sparse.count),
                     file, where + ".sparse.count");
  }
  const int indexSize = componentSize(sparse.indices.componentType);
  if (sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || indexSize == 0 ||
      sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
      sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT) {
    return makeError(ErrorCode::kInvalidData,
                     "expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT sparse indices, found " +
                         componentTypeName(sparse.indices.componentType),
                     file, where + ".sparse.indices.componentType");
  }
  Result<ViewBytes> indices =
      viewBytes(model, sparse.indices.bufferView, file, where + ".sparse.indices.bufferView");
  if (!indices) return indices.error();
  Result<ViewBytes> values =
      viewBytes(model, sparse.values.bufferView, file, where + ".sparse.values.bufferView");
  if (!values) return values.error();
  const std::uint64_t count = static_cast<std::uint64_t>(sparse.count);
  if (sparse.indices.byteOffset < 0 ||
      static_cast<std::uint64_t>(sparse.indices.byteOffset) + count * static_cast<std::uint64_t>(indexSize) >
          indices->length) {
    return makeError(ErrorCode::kInvalidData, "expected the sparse indices to fit in their bufferView", file,
                     where + ".sparse.indices");
  }
  if (sparse.values.byteOffset < 0 ||
      static_cast<std::uint64_t>(sparse.values.byteOffset) + count * layout.size > values->length) {
    return makeError(ErrorCode::kInvalidData, "expected the sparse values to fit in their bufferView", file,
                     where + ".sparse.values");
  }
  const int components = out.components;
  for (std::uint64_t s = 0; s < count; ++s) {
    const std::uint32_t target =
        decodeUint(indices->data + sparse.indices.byteOffset + s * static_cast<std::uint64_t>(indexSize),
                   sparse.indices.componentType);
    if (target >= accessor.count) {
      return makeError(ErrorCode::kInvalidData,
                       "expected sparse indices below " + std::to_string(accessor.count) + ", found " +
                           std::to_string(target) + " at " + std::to_string(s),
                       file, where + ".sparse.indices");
    }
    const unsigned char* element = values->data + sparse.values.byteOffset + s * layout.size;
    for (int c = 0; c < components; ++c) {
      out.values[static_cast<size_t>(target) * components + c] = decode<Value>(
          element + layout.offsets[static_cast<size_t>(c)], accessor.componentType, accessor.normalized);
    }
  }
  return {};
}

template <typename Value>
Result<AccessorData<Value>> readAccessor(const tinygltf::Model& model, int index,
                                         std::initializer_list<int> allowedTypes, const std::string& file,
                                         const std::string& usedAs) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    return makeError(ErrorCode::kInvalidData,
                     "expected an accessor index below " + std::to_string(model.accessors.size()) +
                         ", found " + std::to_string(index),
                     file, usedAs);
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
  const std::string where = jsonIndex("accessors", static_cast<size_t>(index));
  if (std::find(allowedTypes.begin(), allowedTypes.end(), accessor.type) == allowedTypes.end()) {
    std::string expected;
    for (int type : allowedTypes) expected += (expected.empty() ? "" : " or ") + typeName(type);
    return makeError(
        ErrorCode::kInvalidData,
        "expected a " + expected + " accessor for " + usedAs + ", found " + typeName(accessor.type), file,
        where + ".type");
  }
  const int bytesPerComponent = componentSize(accessor.componentType);
  const bool uintOnly = !std::is_same_v<Value, float>;
  const bool isUnsignedInt = accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                             accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                             accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  if (bytesPerComponent == 0 || (uintOnly && !isUnsignedInt)) {
    return makeError(
        ErrorCode::kInvalidData,
        std::string("expected ") +
            (uintOnly ? "UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT" : "a glTF component type") +
            " components for " + usedAs + ", found " + componentTypeName(accessor.componentType),
        file, where + ".componentType");
  }
  const int components = componentCount(accessor.type);
  if (accessor.count == 0 || accessor.count * static_cast<std::uint64_t>(components) > kMaxAccessorValues) {
    return makeError(ErrorCode::kInvalidData,
                     "expected a count in [1, " + std::to_string(kMaxAccessorValues / components) +
                         "], found " + std::to_string(accessor.count),
                     file, where + ".count");
  }
  const ElementLayout layout = layoutOf(accessor.type, bytesPerComponent);
  AccessorData<Value> out;
  out.count = accessor.count;
  out.components = components;
  out.values.assign(accessor.count * static_cast<size_t>(components), Value{});

  if (accessor.bufferView >= 0) {
    Result<ViewBytes> view = viewBytes(model, accessor.bufferView, file, where + ".bufferView");
    if (!view) return view.error();
    const std::uint64_t stride = view->stride != 0 ? view->stride : layout.size;
    if (stride < layout.size) {
      return makeError(ErrorCode::kInvalidData,
                       "expected a byteStride of at least " + std::to_string(layout.size) + " bytes, found " +
                           std::to_string(stride),
                       file,
                       jsonIndex("bufferViews", static_cast<size_t>(accessor.bufferView)) + ".byteStride");
    }
    const std::uint64_t needed =
        static_cast<std::uint64_t>(accessor.byteOffset) + stride * (accessor.count - 1) + layout.size;
    if (accessor.byteOffset > view->length || needed > view->length) {
      return makeError(
          ErrorCode::kInvalidData,
          "expected byteOffset + stride × (count - 1) + element size <= " + std::to_string(view->length) +
              " (the byteLength of " + jsonIndex("bufferViews", static_cast<size_t>(accessor.bufferView)) +
              "), found " + std::to_string(needed),
          file, where);
    }
    const unsigned char* base = view->data + accessor.byteOffset;
    Value* target = out.values.data();
    for (size_t e = 0; e < accessor.count; ++e) {
      const unsigned char* element = base + e * stride;
      for (int c = 0; c < components; ++c) {
        *target++ = decode<Value>(element + layout.offsets[static_cast<size_t>(c)], accessor.componentType,
                                  accessor.normalized);
      }
    }
  }
  if (accessor.sparse.isSparse) {
    if (Status s = applySparse(model, accessor, where, file, layout, out); !s) return s.error();
  }
  if constexpr (std::is_same_v<Value, float>) {
    for (size_t v = 0; v < out.values.size(); ++v) {
      if (!std::isfinite(out.values[v]) || std::abs(out.values[v]) > kMaxCoordinate) {
        return makeError(ErrorCode::kInvalidData,
                         "expected finite values within ±1e15 in " + where + ", found " +
                             std::to_string(out.values[v]) + " in element " +
                             std::to_string(v / static_cast<size_t>(components)),
                         file, usedAs);
      }
    }
  }
  return out;
}

}  // namespace

int componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

Result<AccessorData<float>> readFloatAccessor(const tinygltf::Model& model, int index,
                                              std::initializer_list<int> allowedTypes,
                                              const std::string& file, const std::string& usedAs) {
  return readAccessor<float>(model, index, allowedTypes, file, usedAs);
}

Result<AccessorData<std::uint32_t>> readUintAccessor(const tinygltf::Model& model, int index,
                                                     std::initializer_list<int> allowedTypes,
                                                     const std::string& file, const std::string& usedAs) {
  return readAccessor<std::uint32_t>(model, index, allowedTypes, file, usedAs);
}

Result<std::vector<std::uint8_t>> readBufferViewBytes(const tinygltf::Model& model, int viewIndex,
                                                      const std::string& file,
                                                      const std::string& referencedFrom) {
  Result<ViewBytes> view = viewBytes(model, viewIndex, file, referencedFrom);
  if (!view) return view.error();
  return std::vector<std::uint8_t>(view->data, view->data + view->length);
}

std::string jsonIndex(const char* array, size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

std::string typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "an unknown type (" + std::to_string(type) + ")";
  }
}

std::string componentTypeName(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT:
      return "INT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT";
    default:
      return "an unknown component type (" + std::to_string(componentType) + ")";
  }
}

}  // namespace rigforge::gltf
