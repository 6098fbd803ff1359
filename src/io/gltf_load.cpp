#include "gltf_load.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "rigforge/document/json_document.hpp"

namespace rigforge::gltf {

namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;       // "glTF"
constexpr std::uint32_t kJsonChunkType = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunkType = 0x004E4942;   // "BIN\0"

std::uint32_t readU32(std::string_view bytes, size_t offset) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + offset, sizeof(value));
  return value;
}

std::string printable(std::string_view bytes, size_t count) {
  std::string text;
  for (size_t i = 0; i < std::min(count, bytes.size()); ++i) {
    const unsigned char c = static_cast<unsigned char>(bytes[i]);
    if (c >= 32 && c < 127) {
      text += static_cast<char>(c);
    } else {
      static const char* hex = "0123456789abcdef";
      text += "\\x";
      text += hex[c >> 4];
      text += hex[c & 15];
    }
  }
  return text;
}

// Checks the GLB container and returns its JSON chunk text.
Result<std::string> glbJson(std::string_view bytes, const std::string& file) {
  if (bytes.size() < 12) {
    return makeError(ErrorCode::kParse,
                     "expected a 12-byte GLB header, found " + std::to_string(bytes.size()) + " bytes", file,
                     "header");
  }
  if (readU32(bytes, 4) != 2) {
    return makeError(ErrorCode::kUnsupported,
                     "expected GLB version 2, found " + std::to_string(readU32(bytes, 4)), file,
                     "header.version");
  }
  const std::uint32_t length = readU32(bytes, 8);
  if (length != bytes.size()) {
    return makeError(ErrorCode::kParse,
                     "expected " + std::to_string(length) + " bytes as the GLB header states, found " +
                         std::to_string(bytes.size()) + (length > bytes.size() ? " (truncated file)" : ""),
                     file, "header.length");
  }
  if (bytes.size() < 20) {
    return makeError(ErrorCode::kParse,
                     "expected a JSON chunk header after the GLB header, found end of file", file,
                     "chunks[0]");
  }
  const std::uint64_t jsonLength = readU32(bytes, 12);
  if (readU32(bytes, 16) != kJsonChunkType) {
    return makeError(
        ErrorCode::kParse,
        "expected the first GLB chunk to be JSON, found type '" + printable(bytes.substr(16, 4), 4) + "'",
        file, "chunks[0].chunkType");
  }
  if (20 + jsonLength > bytes.size()) {
    return makeError(ErrorCode::kParse,
                     "expected a JSON chunk of " + std::to_string(jsonLength) + " bytes, found " +
                         std::to_string(bytes.size() - 20) + " bytes left",
                     file, "chunks[0].chunkLength");
  }
  const std::uint64_t binStart = 20 + ((jsonLength + 3) & ~std::uint64_t{3});
  if (binStart + 8 <= bytes.size()) {
    const std::uint64_t binLength = readU32(bytes, binStart);
    if (readU32(bytes, binStart + 4) == kBinChunkType && binStart + 8 + binLength > bytes.size()) {
      return makeError(ErrorCode::kParse,
                       "expected a BIN chunk of " + std::to_string(binLength) + " bytes, found " +
                           std::to_string(bytes.size() - binStart - 8) + " bytes left",
                       file, "chunks[1].chunkLength");
    }
  }
  return std::string(bytes.substr(20, jsonLength));
}

const char* jsonTypeName(const nlohmann::json& json) { return json.type_name(); }

// The glTF extensions whose data RigForge reads or can safely ignore when a file requires them.
bool isSupportedRequiredExtension(const std::string& name) {
  return name == "KHR_mesh_quantization" || name == "KHR_texture_transform" ||
         name == "KHR_lights_punctual" || name == "KHR_materials_variants" ||
         name.rfind("KHR_materials_", 0) == 0;
}

bool isDataUri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

// A buffer whose base64 data URI holds fewer bytes than its byteLength says (tinygltf refuses it quoting the
// whole URI, without saying which buffer).
Status checkDataUriLength(const nlohmann::json& buffer, size_t index, const std::string& file) {
  const auto length = buffer.find("byteLength");
  if (length == buffer.end() || !length->is_number_unsigned()) return {};
  const std::string& uri = buffer["uri"].get_ref<const std::string&>();
  const size_t comma = uri.find(',');
  if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos) return {};
  std::string_view payload = std::string_view(uri).substr(comma + 1);
  while (payload.ends_with("=")) payload.remove_suffix(1);
  const std::uint64_t holds = payload.size() / 4 * 3 + (payload.size() % 4 == 0 ? 0 : payload.size() % 4 - 1);
  if (length->get<std::uint64_t>() <= holds) return {};
  return makeError(ErrorCode::kInvalidData,
                   "expected a byteLength of at most " + std::to_string(holds) +
                       " bytes, as many as the data URI holds, found " + length->dump(),
                   file, "buffers[" + std::to_string(index) + "].byteLength");
}

bool isUint(const nlohmann::json& value) {
  return value.is_number_unsigned() || (value.is_number_integer() && value.get<std::int64_t>() >= 0);
}

// Checks the JSON types of the glTF properties RigForge reads, anywhere in the document (extras and the
// contents of extensions are left alone): names are strings, indices and counts non-negative integers,
// factors numbers, nested objects and arrays of the right kind, every extension an object.
Status checkTypes(const nlohmann::json& json, const std::string& path, const std::string& file) {
  static const std::set<std::string> uints = {"index",
                                              "texCoord",
                                              "bufferView",
                                              "buffer",
                                              "byteOffset",
                                              "byteLength",
                                              "byteStride",
                                              "count",
                                              "componentType",
                                              "mesh",
                                              "skin",
                                              "camera",
                                              "material",
                                              "indices",
                                              "mode",
                                              "sampler",
                                              "source",
                                              "input",
                                              "output",
                                              "node",
                                              "scene",
                                              "skeleton",
                                              "inverseBindMatrices",
                                              "magFilter",
                                              "minFilter",
                                              "wrapS",
                                              "wrapT"};
  static const std::set<std::string> numbers = {"strength", "metallicFactor", "roughnessFactor",
                                                "alphaCutoff"};
  static const std::set<std::string> objects = {"pbrMetallicRoughness",
                                                "normalTexture",
                                                "occlusionTexture",
                                                "emissiveTexture",
                                                "baseColorTexture",
                                                "metallicRoughnessTexture",
                                                "attributes",
                                                "asset",
                                                "sparse"};
  static const std::set<std::string> arrays = {"primitives", "children", "nodes",  "joints",
                                               "channels",   "samplers", "matrix", "translation",
                                               "rotation",   "weights",  "targets"};
  if (json.is_array()) {
    for (size_t i = 0; i < json.size(); ++i) {
      if (Status s = checkTypes(json[i], path + "[" + std::to_string(i) + "]", file); !s) return s;
    }
    return {};
  }
  if (!json.is_object()) return {};
  for (const auto& item : json.items()) {
    const std::string& key = item.key();
    const nlohmann::json& value = item.value();
    const std::string where = path.empty() ? key : path + "." + key;
    const auto fail = [&](const char* expected) {
      return makeError(ErrorCode::kInvalidData,
                       std::string("expected ") + expected + ", found " + value.dump(), file, where);
    };
    if (key == "extras") continue;
    if (key == "extensions") {
      if (!value.is_object()) return fail("an object of extensions");
      for (const auto& [name, extension] : value.items()) {
        if (!extension.is_object()) {
          return makeError(ErrorCode::kInvalidData,
                           "expected an object for extension " + name + ", found " + extension.dump(), file,
                           where + "." + name);
        }
      }
      continue;
    }
    if (key == "name" && !value.is_string()) return fail("a string");
    if (uints.count(key) != 0 && !isUint(value)) return fail("a non-negative integer");
    if (numbers.count(key) != 0 && !value.is_number()) return fail("a number");
    if (key == "scale" && !value.is_number() && !value.is_array())
      return fail("a number or an array of numbers");
    if (objects.count(key) != 0 && !value.is_object()) return fail("an object");
    if (arrays.count(key) != 0 && !value.is_array()) return fail("an array");
    if (Status s = checkTypes(value, where, file); !s) return s;
  }
  return {};
}

// Checks what tinygltf would otherwise report without a JSON path: the top-level shape of the document,
// required extensions and external buffers.
Status checkDocument(const nlohmann::json& document, const std::string& file, const std::string& baseDir) {
  if (!document.is_object()) {
    return makeError(
        ErrorCode::kParse,
        std::string("expected a glTF JSON object at the top level, found ") + jsonTypeName(document), file,
        "(root)");
  }
  const auto asset = document.find("asset");
  if (asset == document.end() || !asset->is_object()) {
    return makeError(ErrorCode::kParse, "expected a glTF document with an \"asset\" object, found none", file,
                     "asset");
  }
  const auto version = asset->find("version");
  if (version == asset->end() || !version->is_string()) {
    return makeError(ErrorCode::kParse, "expected a string \"version\" in \"asset\", found none", file,
                     "asset.version");
  }
  if (version->get<std::string>().rfind("2.", 0) != 0) {
    return makeError(ErrorCode::kUnsupported,
                     "expected glTF version 2.x, found " + version->get<std::string>(), file,
                     "asset.version");
  }
  for (const char* key : {"accessors", "animations", "buffers", "bufferViews", "cameras", "images",
                          "materials", "meshes", "nodes", "samplers", "scenes", "skins", "textures"}) {
    const auto array = document.find(key);
    if (array == document.end()) continue;
    if (!array->is_array()) {
      return makeError(ErrorCode::kInvalidData,
                       std::string("expected an array, found ") + jsonTypeName(*array), file, key);
    }
    for (size_t i = 0; i < array->size(); ++i) {
      if (!(*array)[i].is_object()) {
        return makeError(ErrorCode::kInvalidData,
                         std::string("expected an object, found ") + jsonTypeName((*array)[i]), file,
                         std::string(key) + "[" + std::to_string(i) + "]");
      }
    }
  }
  for (const char* key : {"accessors", "animations", "buffers", "bufferViews", "images", "materials",
                          "meshes", "nodes", "samplers", "scenes", "skins", "textures"}) {
    if (const auto it = document.find(key); it != document.end()) {
      if (Status status = checkTypes(*it, key, file); !status) return status;
    }
  }
  if (const auto scene = document.find("scene"); scene != document.end() && !isUint(*scene)) {
    return makeError(ErrorCode::kInvalidData, "expected a non-negative integer, found " + scene->dump(), file,
                     "scene");
  }
  if (const auto required = document.find("extensionsRequired");
      required != document.end() && required->is_array()) {
    for (size_t i = 0; i < required->size(); ++i) {
      const nlohmann::json& name = (*required)[i];
      if (!name.is_string() || !isSupportedRequiredExtension(name.get<std::string>())) {
        return makeError(ErrorCode::kUnsupported,
                         "expected only required extensions RigForge supports, found " + name.dump(), file,
                         "extensionsRequired[" + std::to_string(i) + "]");
      }
    }
  }
  if (const auto buffers = document.find("buffers"); buffers != document.end()) {
    for (size_t i = 0; i < buffers->size(); ++i) {
      const auto uri = (*buffers)[i].find("uri");
      if (uri == (*buffers)[i].end() || !uri->is_string()) continue;
      if (isDataUri(uri->get<std::string>())) {
        if (Status status = checkDataUriLength((*buffers)[i], i, file); !status) return status;
        continue;
      }
      const std::string where = "buffers[" + std::to_string(i) + "].uri";
      if (baseDir.empty()) {
        return makeError(
            ErrorCode::kUnsupported,
            "expected embedded buffer data (no folder was given for external files), found uri '" +
                uri->get<std::string>() + "'",
            file, where);
      }
      const std::filesystem::path path = std::filesystem::path(baseDir) / uri->get<std::string>();
      std::error_code error;
      if (!std::filesystem::is_regular_file(path, error)) {
        return makeError(ErrorCode::kIo,
                         "expected the external buffer file '" + path.string() + "', found none", file,
                         where);
      }
    }
  }
  return {};
}

// tinygltf image callback: keeps the encoded bytes as they are. Images stored in a bufferView are copied
// later by the reader, after checking the view's bounds.
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (image->bufferView >= 0) return true;
  if (bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

bool refuseFileExists(const std::string&, void*) { return false; }
std::string keepPath(const std::string& path, void*) { return path; }
bool refuseRead(std::vector<unsigned char>*, std::string* error, const std::string& path, void*) {
  if (error != nullptr)
    *error += "external file '" + path + "' refused: no folder was given for external files\n";
  return false;
}
bool refuseWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// The first "name[index]" in a tinygltf message, as a JSON location.
std::string locationIn(const std::string& message) {
  static const std::regex pattern(R"(([A-Za-z]+)\s*\[\s*(\d+)\s*\])");
  std::smatch match;
  if (!std::regex_search(message, match, pattern)) return {};
  std::string array = match[1].str();
  static const std::array<std::pair<const char*, const char*>, 9> plurals{{{"accessor", "accessors"},
                                                                           {"buffer", "buffers"},
                                                                           {"bufferView", "bufferViews"},
                                                                           {"image", "images"},
                                                                           {"mesh", "meshes"},
                                                                           {"node", "nodes"},
                                                                           {"skin", "skins"},
                                                                           {"texture", "textures"},
                                                                           {"material", "materials"}}};
  for (const auto& [singular, plural] : plurals) {
    if (array == singular) array = plural;
  }
  return array + "[" + match[2].str() + "]";
}

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (char& c : text) {
    if (c == '\n') c = ';';
  }
  return text;
}

}  // namespace

Result<LoadedModel> loadGltfModel(std::string_view bytes, const std::string& file,
                                  const std::string& baseDir) {
  try {
    if (bytes.empty()) {
      return makeError(ErrorCode::kParse, "expected a glTF JSON document or a GLB file, found an empty file",
                       file, "byte 0");
    }
    if (bytes.size() > 0xFFFFFFF0u) {
      return makeError(ErrorCode::kUnsupported,
                       "expected a file below 4 GiB, found " + std::to_string(bytes.size()), file, "byte 0");
    }
    const bool binary = bytes.size() >= 4 && readU32(bytes, 0) == kGlbMagic;
    const std::string extension = std::filesystem::path(file).extension().string();
    if (!binary && (extension == ".glb" || extension == ".GLB")) {
      return makeError(ErrorCode::kParse,
                       "expected the GLB magic 'glTF', found '" + printable(bytes, 4) + "'", file, "byte 0");
    }
    std::string jsonText;
    if (binary) {
      Result<std::string> text = glbJson(bytes, file);
      if (!text) return text.error();
      jsonText = std::move(text.value());
    } else {
      jsonText = bytes;
    }
    nlohmann::json document;
    try {
      document = nlohmann::json::parse(jsonText);
    } catch (const nlohmann::json::exception& error) {
      return makeError(ErrorCode::kParse, std::string("expected valid JSON, found: ") + error.what(), file,
                       "byte " + std::to_string(jsonErrorOffset(error, jsonText) + 1 + (binary ? 20 : 0)));
    }
    if (Status status = checkDocument(document, file, baseDir); !status) return status.error();

    LoadedModel loaded;
    loaded.binary = binary;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keepEncodedImage, nullptr);
    if (baseDir.empty()) {
      loader.SetFsCallbacks(
          tinygltf::FsCallbacks{refuseFileExists, keepPath, refuseRead, refuseWrite, nullptr});
    }
    std::string error;
    std::string warning;
    const bool ok = binary ? loader.LoadBinaryFromMemory(&loaded.model, &error, &warning,
                                                         reinterpret_cast<const unsigned char*>(bytes.data()),
                                                         static_cast<unsigned int>(bytes.size()), baseDir)
                           : loader.LoadASCIIFromString(&loaded.model, &error, &warning, bytes.data(),
                                                        static_cast<unsigned int>(bytes.size()), baseDir);
    if (!ok) {
      const std::string message = trimmed(error.empty() ? warning : error);
      return makeError(ErrorCode::kParse, "expected a valid glTF 2.0 document, found: " + message, file,
                       locationIn(message));
    }
    std::string line;
    for (char c : warning) {
      if (c == '\n') {
        if (!line.empty()) loaded.warnings.push_back("tinygltf: " + line);
        line.clear();
      } else {
        line += c;
      }
    }
    if (!line.empty()) loaded.warnings.push_back("tinygltf: " + line);
    return loaded;
  } catch (const std::exception& exception) {
    return makeError(ErrorCode::kParse,
                     std::string("expected a valid glTF 2.0 document, found: ") + exception.what(), file);
  }
}

}  // namespace rigforge::gltf
