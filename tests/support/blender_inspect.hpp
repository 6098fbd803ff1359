#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace rigforge::testing {

// True when Blender is installed (/usr/bin/blender), so tests that need a real client can skip otherwise.
bool blenderAvailable();

// Imports a glTF/GLB file into an empty Blender scene, headless (scripts/blender-inspect.py), and returns
// Blender's view of it: {"result", "armatures": [{name, bones}], "meshes": [{vertices, vertexGroups,
// weightedVertices, modifiers}], "empties": [names], "actions": [{name, frameRange, bones, fcurves}]}. On
// failure the object has an "error" key with Blender's output.
nlohmann::json inspectWithBlender(const std::string& path);

}  // namespace rigforge::testing
