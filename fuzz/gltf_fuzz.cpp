// libFuzzer target for the glTF reader: arbitrary bytes (GLB or JSON) through parseGltf with no base
// folder, so no file is ever opened. Accepted inputs are also written back to memory, which must succeed.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rigforge/io/gltf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  rigforge::Result<rigforge::Character> character = rigforge::parseGltf(bytes, "fuzz.glb", "");
  if (character.ok()) {
    rigforge::Result<std::string> written = rigforge::gltfToText(*character);
    // The only accepted refusal: an image under a MIME type glTF forbids that stb_image cannot convert.
    if (!written.ok() && written.error().code != rigforge::ErrorCode::kUnsupported) __builtin_trap();
  }
  return 0;
}
