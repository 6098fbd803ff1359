#include "rigforge/document/json_document.hpp"

#include <algorithm>

#include "rigforge/document/atomic_file.hpp"

namespace rigforge {

std::string JsonDocument::dump() const {
  nlohmann::json object = body.is_object() ? body : nlohmann::json::object();
  object["rigforge"] = kind;
  object["version"] = version;
  return object.dump(2) + "\n";
}

namespace {

// Line number (1-based) of byte `offset` in `text`.
size_t lineOf(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<size_t>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

}  // namespace

size_t jsonErrorOffset(const nlohmann::json::exception& error, std::string_view text) {
  if (const auto* syntax = dynamic_cast<const nlohmann::json::parse_error*>(&error)) {
    return syntax->byte == 0 ? 0 : syntax->byte - 1;
  }
  const std::string what = error.what();
  const size_t open = what.find("parsing '");
  const size_t close = open == std::string::npos ? std::string::npos : what.find('\'', open + 9);
  if (close == std::string::npos) return 0;
  const size_t at = text.find(what.substr(open + 9, close - open - 9));
  return at == std::string::npos ? 0 : at;
}

Result<JsonDocument> parseJsonDocument(std::string_view text, const std::string& nameForErrors,
                                       const std::string& expectedKind, int newestVersion) {
  nlohmann::json object;
  try {
    object = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    return makeError(ErrorCode::kParse, std::string("expected valid JSON: ") + e.what(), nameForErrors,
                     std::to_string(lineOf(text, jsonErrorOffset(e, text))));
  }
  if (!object.is_object()) {
    return makeError(ErrorCode::kParse, "expected a JSON object at the top level", nameForErrors, "/");
  }
  if (!object.contains("rigforge") || !object["rigforge"].is_string()) {
    return makeError(ErrorCode::kInvalidData, "expected \"rigforge\": \"" + expectedKind + "\"",
                     nameForErrors, "/rigforge");
  }
  const std::string kind = object["rigforge"].get<std::string>();
  if (kind != expectedKind) {
    return makeError(ErrorCode::kInvalidData,
                     "expected a RigForge " + expectedKind + " document, found a " + kind + " document",
                     nameForErrors, "/rigforge");
  }
  if (!object.contains("version") || !object["version"].is_number_integer()) {
    return makeError(ErrorCode::kInvalidData, "expected an integer schema version", nameForErrors,
                     "/version");
  }
  const int version = object["version"].get<int>();
  if (version < 1 || version > newestVersion) {
    return makeError(ErrorCode::kUnsupported,
                     "expected schema version 1 to " + std::to_string(newestVersion) + ", found " +
                         std::to_string(version) + " (written by a newer RigForge?)",
                     nameForErrors, "/version");
  }
  return JsonDocument{kind, version, std::move(object)};
}

Result<JsonDocument> loadJsonDocument(const std::string& path, const std::string& expectedKind,
                                      int newestVersion) {
  Result<std::string> text = readFileText(path);
  if (!text) return text.error();
  return parseJsonDocument(*text, path, expectedKind, newestVersion);
}

Status saveJsonDocument(const JsonDocument& document, const std::string& path) {
  return writeFileAtomically(path, document.dump());
}

JsonFieldReader::JsonFieldReader(const nlohmann::json& object, std::string path, std::string file)
    : object_(object), path_(std::move(path)), file_(std::move(file)) {
  if (!object_.is_object())
    status_ = makeError(ErrorCode::kInvalidData, "expected a JSON object", file_, path_);
}

std::vector<std::string> JsonFieldReader::unknownKeys() const {
  std::vector<std::string> unknown;
  if (!object_.is_object()) return unknown;
  for (const auto& item : object_.items()) {
    if (std::find(readKeys_.begin(), readKeys_.end(), item.key()) == readKeys_.end()) {
      unknown.push_back(pathOf(item.key()));
    }
  }
  return unknown;
}

void JsonFieldReader::fail(const std::string& key, const std::string& message) {
  if (status_.ok()) status_ = makeError(ErrorCode::kInvalidData, message, file_, pathOf(key));
}

}  // namespace rigforge
