#include "image_png.hpp"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <memory>

namespace rigforge {

std::string gltfMimeTypeFromSignature(const std::vector<std::uint8_t>& encoded) {
  static constexpr std::uint8_t kPng[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static constexpr std::uint8_t kJpeg[] = {0xff, 0xd8, 0xff};
  if (encoded.size() >= sizeof(kPng) && std::equal(std::begin(kPng), std::end(kPng), encoded.begin())) {
    return "image/png";
  }
  if (encoded.size() >= sizeof(kJpeg) && std::equal(std::begin(kJpeg), std::end(kJpeg), encoded.begin())) {
    return "image/jpeg";
  }
  return {};
}

Result<std::vector<std::uint8_t>> reencodeAsPng(const std::vector<std::uint8_t>& encoded,
                                                const std::string& where) {
  if (encoded.size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
    return makeError(ErrorCode::kUnsupported, "expected an image under 2 GiB", {}, where);
  }
  int width = 0;
  int height = 0;
  int channels = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(encoded.data(), static_cast<int>(encoded.size()), &width, &height, &channels, 0),
      stbi_image_free);
  if (!pixels) {
    return makeError(
        ErrorCode::kUnsupported,
        std::string("expected an image stb_image can decode to re-encode as PNG: ") + stbi_failure_reason(),
        {}, where);
  }
  std::vector<std::uint8_t> png;
  const auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
  };
  if (stbi_write_png_to_func(append, &png, width, height, channels, pixels.get(), width * channels) == 0) {
    return makeError(ErrorCode::kInvalidData, "could not encode the image as PNG", {}, where);
  }
  return png;
}

}  // namespace rigforge
