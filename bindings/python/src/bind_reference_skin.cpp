#include <pybind11/stl.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "errors.hpp"
#include "json_values.hpp"
#include "progress.hpp"
#include "rigforge/eval/reference_skin.hpp"
#include "rigforge/eval/reference_skin_report.hpp"

namespace rigforge::python {

namespace py = pybind11;

namespace {

// `methods` as the library takes them: None (heat, voxel, nearest), a list of method names, or a dict of
// report names to WeightsOptions.
std::vector<ReferenceSkinMethod> referenceSkinMethodsOf(const py::object& methods) {
  std::vector<ReferenceSkinMethod> out;
  if (methods.is_none()) return out;
  if (py::isinstance<py::dict>(methods)) {
    for (const auto& [name, options] : methods.cast<py::dict>())
      out.push_back({name.cast<std::string>(), options.cast<WeightsOptions>()});
    return out;
  }
  for (const py::handle& item : methods.cast<py::list>()) {
    const std::string name = item.cast<std::string>();
    const std::optional<WeightsMethod> method = parseWeightsMethod(name);
    if (!method) throwUsage("methods: expected heat, voxel or nearest, found '" + name + "'");
    ReferenceSkinMethod entry;
    entry.name = name;
    entry.weights.method = *method;
    out.push_back(std::move(entry));
  }
  return out;
}

}  // namespace

void bindReferenceSkin(py::module_& module) {
  module.def(
      "evaluate_against_reference_skin",
      [](const Character& character, const py::object& methods, int framesPerClip) {
        ReferenceSkinOptions options;
        options.methods = referenceSkinMethodsOf(methods);
        options.framesPerClip = framesPerClip;
        Result<ReferenceSkinEvaluation> evaluation =
            withoutGil([&] { return evaluateAgainstReferenceSkin(character, options); });
        return pythonOf(toJson(unwrap(std::move(evaluation))));
      },
      py::arg("character"), py::kw_only(), py::arg("methods") = py::none(), py::arg("frames_per_clip") = 24,
      "A skinned character's own skin as the reference (`rigforge eval-rig --skin-reference`): its mesh "
      "re-weighted on its own skeleton at the bind pose by each method, both skins playing frames_per_clip "
      "poses of every clip of that skeleton. methods: None (heat, voxel, nearest), a list of method names, "
      "or "
      "a dict of names to WeightsOptions. Returns a dict: the character, its clips, the vertices of each "
      "body "
      "region and per method the whole mesh's and each region's figures (% of the height, metres, counts) "
      "and its target lines.");
  module.def(
      "evaluate_synthetic_reference_skin",
      [](std::uint32_t seed, const py::object& methods, int framesPerClip, float voxelSize,
         const std::string& motion, const std::string& modelsDir) {
        ReferenceSkinOptions options;
        options.methods = referenceSkinMethodsOf(methods);
        options.framesPerClip = framesPerClip;
        Result<ReferenceSkinEvaluation> evaluation = withoutGil(
            [&] { return evaluateSyntheticReferenceSkin(seed, voxelSize, motion, modelsDir, options); });
        return pythonOf(toJson(unwrap(std::move(evaluation))));
      },
      py::arg("seed"), py::kw_only(), py::arg("methods") = py::none(), py::arg("frames_per_clip") = 24,
      py::arg("voxel_size") = 0.01f, py::arg("motion") = "",
      py::arg("models_dir") = "/usr/share/assimp/models",
      "The same with synthetic humanoid `seed` (`rigforge eval-rig --skin-synthetic`): the skin its "
      "generator "
      "designs is the reference, playing motion (a clip file; '' = CMU 01_01 in models_dir) retargeted onto "
      "it. Returns the same dict.");
}

}  // namespace rigforge::python
