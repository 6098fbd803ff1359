#include "rigforge/render/image.hpp"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "rigforge/document/atomic_file.hpp"

namespace rigforge {

RgbaImage RgbaImage::filled(int width, int height, std::uint32_t rgba) {
  RgbaImage image;
  image.width = std::max(width, 0);
  image.height = std::max(height, 0);
  image.pixels.resize(static_cast<size_t>(image.width) * image.height * 4);
  const std::uint8_t bytes[4] = {static_cast<std::uint8_t>(rgba >> 24), static_cast<std::uint8_t>(rgba >> 16),
                                 static_cast<std::uint8_t>(rgba >> 8), static_cast<std::uint8_t>(rgba)};
  for (size_t i = 0; i < image.pixels.size(); i += 4) std::memcpy(image.pixels.data() + i, bytes, 4);
  return image;
}

void RgbaImage::paste(const RgbaImage& source, int x, int y) {
  const int x0 = std::max(x, 0);
  const int x1 = std::min(x + source.width, width);
  if (x0 >= x1) return;
  for (int row = std::max(y, 0); row < std::min(y + source.height, height); ++row) {
    std::memcpy(at(x0, row), source.at(x0 - x, row - y), static_cast<size_t>(x1 - x0) * 4);
  }
}

Status savePng(const RgbaImage& image, const std::string& path) {
  if (image.empty())
    return makeError(ErrorCode::kUsage, "expected a picture to write, found an empty one", path);
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
  };
  if (stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.pixels.data(),
                             image.width * 4) == 0) {
    return makeError(ErrorCode::kInvalidData,
                     "expected stb_image_write to encode the picture, found a failure", path);
  }
  return writeFileAtomically(path, png);
}

Result<RgbaImage> loadPng(const std::string& path) {
  Result<std::vector<std::uint8_t>> bytes = readFileBytes(path);
  if (!bytes) return bytes.error();
  return decodeImage(*bytes, path);
}

Result<RgbaImage> decodeImage(std::span<const std::uint8_t> bytes, const std::string& nameForErrors) {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width, &height, &channels, 4),
      stbi_image_free);
  if (!pixels) {
    return makeError(ErrorCode::kParse,
                     std::string("expected a PNG or JPEG picture, found: ") + stbi_failure_reason(),
                     nameForErrors);
  }
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.assign(pixels.get(), pixels.get() + static_cast<size_t>(width) * height * 4);
  return image;
}

}  // namespace rigforge
