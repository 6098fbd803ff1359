// libFuzzer harness for the BVH reader: any bytes must give a Character or an Error, never a crash, a hang
// or a sanitizer report. Whatever parses must also survive a write and read back with the same joint count.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rigforge/io/bvh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  rigforge::Result<rigforge::Character> loaded = rigforge::parseBvh(text, "fuzz.bvh");
  if (!loaded.ok()) return 0;
  rigforge::BvhWriteOptions options;
  options.rotationOrder = size % 2 == 0 ? "ZXY" : "XYZ";
  const rigforge::Result<std::string> written = rigforge::bvhToText(*loaded, options);
  if (!written.ok()) std::abort();
  rigforge::ImportOptions exact;
  exact.metresPerUnit = 1.0f;
  exact.up = rigforge::UpAxis::kY;
  const rigforge::Result<rigforge::Character> back = rigforge::parseBvh(*written, "fuzz-back.bvh", exact);
  if (!back.ok() || back->skeletons[0].jointCount() != loaded->skeletons[0].jointCount()) std::abort();
  return 0;
}
