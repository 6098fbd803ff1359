#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rigforge/core/result.hpp"

namespace rigforge {

// glTF 2.0 allows only PNG and JPEG images. Formats other readers hand us (TGA, BMP, GIF, PSD, PNM from
// Assimp's materials) are decoded with stb_image and re-encoded as PNG, pixel for pixel (8 bits per channel).
// "image/png" or "image/jpeg" when the bytes start with that format's signature, empty otherwise. Files often
// declare the wrong type (a PNG under "image/jpg" or "image/x-png"); the signature is what counts.
std::string gltfMimeTypeFromSignature(const std::vector<std::uint8_t>& encoded);
Result<std::vector<std::uint8_t>> reencodeAsPng(const std::vector<std::uint8_t>& encoded,
                                                const std::string& where);

}  // namespace rigforge
