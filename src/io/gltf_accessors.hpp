#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "rigforge/core/result.hpp"

namespace tinygltf {
class Model;
}

namespace rigforge::gltf {

// The elements of one glTF accessor decoded into a flat array: `count` elements of `components` values each
// (16 for MAT4, column-major), with normalized integers mapped to [0, 1] or [-1, 1] and sparse substitutions
// applied. Reading never trusts the file: every index, offset, stride and count is checked against the buffer
// it points into before a byte is read.
template <typename Value>
struct AccessorData {
  size_t count = 0;           // number of elements
  int components = 0;         // values per element
  std::vector<Value> values;  // count × components values

  const Value* element(size_t index) const { return values.data() + index * static_cast<size_t>(components); }
};

// Reads accessor `index` as floats. `allowedTypes` lists the accepted TINYGLTF_TYPE_* values; integer
// component types are accepted and decoded (normalized or not). Non-finite values are an error. `usedAs` is
// the JSON path of the reference (e.g. "meshes[0].primitives[1].attributes.POSITION") used in messages.
Result<AccessorData<float>> readFloatAccessor(const tinygltf::Model& model, int index,
                                              std::initializer_list<int> allowedTypes,
                                              const std::string& file, const std::string& usedAs);

// Reads accessor `index` as unsigned integers (indices, joint indices): the component type must be
// UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT.
Result<AccessorData<std::uint32_t>> readUintAccessor(const tinygltf::Model& model, int index,
                                                     std::initializer_list<int> allowedTypes,
                                                     const std::string& file, const std::string& usedAs);

// "accessors[3]"-style JSON path of an element of a top-level array.
std::string jsonIndex(const char* array, size_t index);

// The glTF name of a TINYGLTF_TYPE_* value ("VEC3") and of a component type ("UNSIGNED_SHORT").
std::string typeName(int type);
// Number of components of an accessor type (3 for VEC3, 16 for MAT4), 0 for an unknown type.
int componentCount(int type);
std::string componentTypeName(int componentType);

}  // namespace rigforge::gltf

namespace rigforge::gltf {

// Copies the bytes of bufferView `viewIndex` (an embedded image), checking it lies inside its buffer.
// `referencedFrom` is the JSON path of the reference, e.g. "images[2].bufferView".
Result<std::vector<std::uint8_t>> readBufferViewBytes(const tinygltf::Model& model, int viewIndex,
                                                      const std::string& file,
                                                      const std::string& referencedFrom);

}  // namespace rigforge::gltf
