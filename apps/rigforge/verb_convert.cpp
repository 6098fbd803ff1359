#include <cmath>
#include <iostream>
#include <memory>

#include "cli.hpp"
#include "import_flags.hpp"
#include "progress_line.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/character_transform.hpp"
#include "rigforge/kinematics/clip_resample.hpp"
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

Status keepOnlyClip(Character& character, const std::string& clipName, const std::string& file) {
  const int clip = character.findClip(clipName);
  if (clip < 0) {
    std::string available;
    for (const AnimationClip& each : character.clips)
      available += (available.empty() ? "" : ", ") + each.name;
    return makeError(ErrorCode::kUsage,
                     "--clip: expected one of [" + available + "], found '" + clipName + "'", file);
  }
  AnimationClip kept = std::move(character.clips[clip]);
  character.clips.clear();
  character.clips.push_back(std::move(kept));
  return {};
}

Status runConvert(const ConvertOptions& options) {
  Result<ImportOptions> importOptions = options.import.toOptions();
  if (!importOptions) return importOptions.error();
  if (!std::isfinite(options.scale) || options.scale <= 0.0f) {
    return makeError(ErrorCode::kUsage,
                     "--scale: expected a positive factor, found " + std::to_string(options.scale));
  }
  Result<Character> loaded = [&] {
    ProgressLine progress("loading " + options.input);
    return loadCharacter(options.input, *importOptions);
  }();
  if (!loaded) return loaded.error();
  Character& character = *loaded;

  if (!options.clip.empty()) {
    if (Status status = keepOnlyClip(character, options.clip, options.input); !status) return status;
  }
  if (options.scale != 1.0f) {
    CharacterTransform change;
    change.scale = Vec3::Constant(options.scale);
    if (Status status = applyCharacterTransform(character, change); !status) return status;
  }
  if (options.fps > 0.0f) {
    for (AnimationClip& clip : character.clips) {
      Result<AnimationClip> resampled = resampleClip(character.skeletons[clip.skeleton], clip, options.fps);
      if (!resampled) return resampled.error();
      clip = std::move(*resampled);
    }
  }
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
