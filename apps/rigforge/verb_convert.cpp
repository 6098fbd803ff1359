#include <iostream>
#include <memory>

#include "cli.hpp"
#include "import_flags.hpp"
#include "progress_line.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/character_conversion.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct ConvertOptions {
  std::string input;
  std::string output;
  ImportFlags import;
  float scale = 1.0f;
  std::string clip;
  float fps = 0.0f;
  std::string rotationOrder = "ZXY";
};

Status runConvert(const ConvertOptions& options) {
  Result<ImportOptions> importOptions = options.import.toOptions();
  if (!importOptions) return importOptions.error();
  Result<Character> loaded = [&] {
    ProgressLine progress("loading " + options.input);
    return loadCharacter(options.input, *importOptions);
  }();
  if (!loaded) return loaded.error();
  Character& character = *loaded;

  const CharacterConversion conversion{options.clip, options.scale, options.fps};
  if (Status status = convertCharacter(character, conversion, options.input); !status) return status;
  SaveOptions save;
  save.bvh.rotationOrder = options.rotationOrder;
  save.bvh.fps = options.fps;
  {
    ProgressLine progress("writing " + options.output);
    if (Status status = saveCharacter(character, options.output, save); !status) return status;
  }
  for (const std::string& warning : character.source.warnings)
    std::cerr << "rigforge: warning: " << warning << "\n";
  std::cout << "wrote " << options.output << "\n";
  return {};
}

}  // namespace

VerbAction addConvertVerb(CLI::App& app) {
  auto options = std::make_shared<ConvertOptions>();
  app.add_option("IN", options->input, "Input file (glTF, GLB, BVH, FBX, DAE, OBJ, PLY, X, …)")->required();
  app.add_option("OUT", options->output, "Output file: .glb, .gltf or .bvh")->required();
  options->import.addTo(app);
  app.add_option("--scale", options->scale, "Uniform scale applied after unit conversion")
      ->type_name("FACTOR");
  app.add_option("--clip", options->clip, "Keep only the clip with this name")->type_name("NAME");
  app.add_option("--fps", options->fps, "Resample every clip at this frame rate")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  app.add_option("--rotation-order", options->rotationOrder, "Euler channel order for BVH output")
      ->check(CLI::IsMember({"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}))
      ->type_name("ORDER");
  return [options] { return runConvert(*options); };
}

}  // namespace rigforge::cli
