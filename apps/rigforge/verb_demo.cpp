#include <filesystem>
#include <iostream>
#include <memory>

#include "character_summary.hpp"
#include "cli.hpp"
#include "progress_line.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/kinematics/stick_figure.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

namespace {

struct DemoOptions {
  std::string motion = "/usr/share/assimp/models/BVH/01_01.bvh";
  std::string outputDir = "rigforge-demo";
};

Status runDemo(const DemoOptions& options) {
  Result<Character> loaded = [&] {
    ProgressLine progress("loading " + options.motion);
    return loadCharacter(options.motion);
  }();
  if (!loaded) return loaded.error();
  Character& character = *loaded;
  if (Status status = addStickFigure(character, 0); !status) return status;

  std::error_code ec;
  std::filesystem::create_directories(options.outputDir, ec);
  if (ec)
    return makeError(ErrorCode::kIo, "cannot create the output folder: " + ec.message(), options.outputDir);
  const std::string stem = std::filesystem::path(options.motion).stem().string();
  const std::string output = (std::filesystem::path(options.outputDir) / (stem + ".glb")).string();
  {
    ProgressLine progress("writing " + output);
    if (Status status = saveCharacter(character, output); !status) return status;
  }
  Result<Character> written = loadCharacter(output);
  if (!written) return written.error();
  std::cout << "demo: " << options.motion << " → " << output << " (skinned stick figure, "
            << character.clips.size() << " clip)\n\n"
            << formatSummary(summarizeCharacter(*written));
  return {};
}

}  // namespace

VerbAction addDemoVerb(CLI::App& app) {
  auto options = std::make_shared<DemoOptions>();
  app.add_option("--motion", options->motion, "Motion file to animate (default: CMU 01_01.bvh)")
      ->type_name("FILE");
  app.add_option("-o,--output", options->outputDir, "Output folder")->type_name("DIR");
  return [options] { return runDemo(*options); };
}

}  // namespace rigforge::cli
