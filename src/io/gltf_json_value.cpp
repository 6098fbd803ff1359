#include "gltf_json_value.hpp"

#include <tiny_gltf.h>

#include <limits>
#include <nlohmann/json.hpp>

namespace rigforge::gltf {

namespace {

nlohmann::json toJson(const tinygltf::Value& value) {
  if (value.IsBool()) return value.Get<bool>();
  if (value.IsInt()) return value.Get<int>();
  if (value.IsReal()) return value.Get<double>();
  if (value.IsString()) return value.Get<std::string>();
  if (value.IsArray()) {
    nlohmann::json array = nlohmann::json::array();
    for (const tinygltf::Value& item : value.Get<tinygltf::Value::Array>()) array.push_back(toJson(item));
    return array;
  }
  if (value.IsObject()) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [key, item] : value.Get<tinygltf::Value::Object>()) object[key] = toJson(item);
    return object;
  }
  return nullptr;
}

tinygltf::Value fromJson(const nlohmann::json& json) {
  switch (json.type()) {
    case nlohmann::json::value_t::boolean:
      return tinygltf::Value(json.get<bool>());
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned: {
      const double number = json.get<double>();
      if (number >= std::numeric_limits<int>::min() && number <= std::numeric_limits<int>::max()) {
        return tinygltf::Value(json.get<int>());
      }
      return tinygltf::Value(number);
    }
    case nlohmann::json::value_t::number_float:
      return tinygltf::Value(json.get<double>());
    case nlohmann::json::value_t::string:
      return tinygltf::Value(json.get<std::string>());
    case nlohmann::json::value_t::array: {
      tinygltf::Value::Array array;
      for (const nlohmann::json& item : json) array.push_back(fromJson(item));
      return tinygltf::Value(std::move(array));
    }
    case nlohmann::json::value_t::object: {
      tinygltf::Value::Object object;
      for (const auto& [key, item] : json.items()) object[key] = fromJson(item);
      return tinygltf::Value(std::move(object));
    }
    default:
      return tinygltf::Value();
  }
}

}  // namespace

std::string valueToJsonText(const tinygltf::Value& value) {
  if (value.Type() == tinygltf::NULL_TYPE) return {};
  return toJson(value).dump();
}

std::string extensionsToJsonText(const std::map<std::string, tinygltf::Value>& extensions) {
  if (extensions.empty()) return {};
  nlohmann::json object = nlohmann::json::object();
  for (const auto& [key, item] : extensions) object[key] = toJson(item);
  return object.dump();
}

bool jsonTextToValue(const std::string& text, tinygltf::Value& value) {
  if (text.empty()) {
    value = tinygltf::Value();
    return true;
  }
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  if (json.is_discarded()) return false;
  value = fromJson(json);
  return true;
}

bool jsonTextToExtensions(const std::string& text, std::map<std::string, tinygltf::Value>& extensions) {
  extensions.clear();
  if (text.empty()) return true;
  const nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
  if (json.is_discarded() || !json.is_object()) return false;
  for (const auto& [key, item] : json.items()) extensions[key] = fromJson(item);
  return true;
}

}  // namespace rigforge::gltf
