#include "rigforge/document/strict_json_reader.hpp"

namespace rigforge {

StrictJsonReader::StrictJsonReader(std::string file, std::string kind)
    : file_(std::move(file)), kind_(std::move(kind)) {}

void StrictJsonReader::fail(const std::string& path, const std::string& message) {
  if (status_) status_ = makeError(ErrorCode::kInvalidData, message, file_, path.empty() ? "/" : path);
}

void StrictJsonReader::keep(const Status& status) {
  if (status_ && !status) status_ = status;
}

void StrictJsonReader::object(const nlohmann::json& value, const std::string& path,
                              const std::function<void(JsonFieldReader&)>& read) {
  if (!ok()) return;
  if (!value.is_object()) return fail(path, "expected an object, found " + value.dump());
  JsonFieldReader reader(value, path, file_);
  read(reader);
  keep(reader.status());
  if (!ok()) return;
  if (const std::vector<std::string> unknown = reader.unknownKeys(); !unknown.empty())
    fail(unknown.front(), "expected a key of a " + kind_ + ", found an unknown one");
}

void StrictJsonReader::child(JsonFieldReader& reader, const std::string& key, bool required,
                             const std::function<void(JsonFieldReader&)>& read) {
  const nlohmann::json value =
      required ? reader.require<nlohmann::json>(key) : reader.get<nlohmann::json>(key, nlohmann::json());
  keep(reader.status());
  if (value.is_null() || !ok()) return;
  object(value, reader.pathOf(key), read);
}

nlohmann::json StrictJsonReader::array(JsonFieldReader& reader, const std::string& key) {
  const nlohmann::json value = reader.get<nlohmann::json>(key, nlohmann::json::array());
  keep(reader.status());
  if (!value.is_array()) {
    fail(reader.pathOf(key), "expected an array, found " + value.dump());
    return nlohmann::json::array();
  }
  return value;
}

}  // namespace rigforge
