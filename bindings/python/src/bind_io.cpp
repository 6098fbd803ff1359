#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <variant>

#include "bindings.hpp"
#include "errors.hpp"
#include "progress.hpp"
#include "rigforge/core/length_unit.hpp"
#include "rigforge/io/character_file.hpp"

namespace py = pybind11;

namespace rigforge::python {
namespace {

// `unit` as metres per file unit: a name (m, cm, mm, dm, inch, ft, cmu) or a positive number.
std::optional<float> metresPerUnitOf(const std::optional<std::variant<float, std::string>>& unit) {
  if (!unit) return std::nullopt;
  if (const std::string* name = std::get_if<std::string>(&*unit)) {
    const std::optional<float> metres = parseMetresPerUnit(*name);
    if (!metres)
      throwUsage("unit: expected m, cm, mm, dm, inch, ft, cmu or a positive number of metres, found '" +
                 *name + "'");
    return metres;
  }
  const float value = std::get<float>(*unit);
  if (!std::isfinite(value) || value <= 0.0f)
    throwUsage("unit: expected a positive number of metres per unit, found " + std::to_string(value));
  return value;
}

const char* formatName(FileFormat format) {
  switch (format) {
    case FileFormat::kGltf:
      return "gltf";
    case FileFormat::kGlb:
      return "glb";
    case FileFormat::kBvh:
      return "bvh";
    case FileFormat::kAssimp:
      return "assimp";
  }
  return "assimp";
}

}  // namespace

void bindIo(py::module_& module) {
  module.def(
      "load",
      [](const std::string& path, const std::optional<std::variant<float, std::string>>& unit,
         const std::optional<std::string>& up, bool convert) {
        ImportOptions options;
        options.metresPerUnit = metresPerUnitOf(unit);
        if (up) {
          options.up = parseUpAxis(*up);
          if (!options.up) throwUsage("up: expected 'y', 'z', '-z' or 'x', found '" + *up + "'");
        }
        options.convertToMetresYUp = convert;
        Result<Character> loaded = withoutGil([&] { return loadCharacter(path, options); });
        Character character = unwrap(std::move(loaded));
        warnEach(character.source.warnings);
        return character;
      },
      py::arg("path"), py::kw_only(), py::arg("unit") = py::none(), py::arg("up") = py::none(),
      py::arg("convert") = true,
      "Loads any character or motion file RigForge reads (glTF, GLB, BVH, FBX, DAE, OBJ, blend, … by "
      "content).\n"
      "unit: the file's length unit, a name ('cm', 'inch', …) or metres per unit; detected when None.\n"
      "up: the file's up axis ('y', 'z', '-z', 'x'); detected when None.\n"
      "convert: False keeps the file's own units and axes.\n"
      "Repairs and dropped features are issued as rigforge.Warning; what was detected is in .source.");

  module.def(
      "save",
      [](const Character& character, const std::string& path, int skeleton, int clip,
         const std::string& rotationOrder, float fps, float unitsPerMetre) {
        SaveOptions options;
        options.bvh.skeleton = skeleton;
        options.bvh.clip = clip;
        options.bvh.rotationOrder = rotationOrder;
        options.bvh.fps = fps;
        options.bvh.unitsPerMetre = unitsPerMetre;
        check(withoutGil([&] { return saveCharacter(character, path, options); }));
      },
      py::arg("character"), py::arg("path"), py::kw_only(), py::arg("skeleton") = 0, py::arg("clip") = 0,
      py::arg("rotation_order") = "ZXY", py::arg("fps") = 0.0f, py::arg("units_per_metre") = 1.0f,
      "Saves a Character as .glb, .gltf or .bvh (by extension), atomically: a failure leaves no file and no "
      "half-written one. The keyword arguments apply to BVH: which skeleton and clip (-1: the rest pose), "
      "the "
      "Euler order, the frame rate (0: the clip's) and units per metre (100 writes centimetres).");

  module.def(
      "detect_format", [](const std::string& path) { return formatName(unwrap(detectFormat(path))); },
      py::arg("path"),
      "'gltf', 'glb', 'bvh' or 'assimp', by the file's content checked against its extension.");
}

}  // namespace rigforge::python
