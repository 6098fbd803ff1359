#include <iostream>
#include <memory>

#include "character_summary.hpp"
#include "cli.hpp"
#include "import_flags.hpp"
#include "progress_line.hpp"
#include "rigforge/io/character_file.hpp"
#include "verbs.hpp"

namespace rigforge::cli {

VerbAction addInfoVerb(CLI::App& app) {
  struct Options {
    std::string file;
    bool json = false;
    ImportFlags import;
  };
  auto options = std::make_shared<Options>();
  app.add_option("FILE", options->file, "Character or motion file (glTF, GLB, BVH, FBX, DAE, OBJ, PLY, X, …)")
      ->required();
  app.add_flag("--json", options->json, "Print the description as JSON");
  options->import.addTo(app);
  return [options]() -> Status {
    Result<ImportOptions> importOptions = options->import.toOptions();
    if (!importOptions) return importOptions.error();
    Result<Character> character = [&] {
      ProgressLine progress("loading " + options->file);
      return loadCharacter(options->file, *importOptions);
    }();
    if (!character) return character.error();
    const nlohmann::json summary = summarizeCharacter(*character);
    if (options->json) {
      std::cout << summary.dump(2) << "\n";
    } else {
      std::cout << formatSummary(summary);
    }
    return {};
  };
}

}  // namespace rigforge::cli
