#pragma once

#include <map>
#include <string>

namespace tinygltf {
class Value;
}

namespace rigforge::gltf {

// Conversions between tinygltf's parsed JSON values (extensions, extras) and JSON text, so a Character can
// keep what RigForge does not model as plain text and write it back unchanged. Integers stay integers and
// reals stay reals, so text → Value → text is stable.

// JSON text of a value ("" for a null value).
std::string valueToJsonText(const tinygltf::Value& value);
// JSON text of an extensions map as one object ("" for an empty map).
std::string extensionsToJsonText(const std::map<std::string, tinygltf::Value>& extensions);

// Parses JSON text into a value; false when the text is not JSON. Empty text gives a null value.
bool jsonTextToValue(const std::string& text, tinygltf::Value& value);
// Parses a JSON object into an extensions map; false when the text is not a JSON object. Empty text gives an
// empty map.
bool jsonTextToExtensions(const std::string& text, std::map<std::string, tinygltf::Value>& extensions);

}  // namespace rigforge::gltf
