#include <CLI/CLI.hpp>

#include "studio_app.hpp"

// rigforge-studio [FILES…] [--script actions.json] [--screenshot out.png] [--state state.json]
int main(int argc, char** argv) {
  rigforge::studio::StudioOptions options;
  CLI::App app{"RigForge Studio: load, rig, pose with IK, retarget, compare and export characters"};
  app.add_option("files", options.files,
                 "Character or motion files to open (anything `rigforge info` reads)");
  app.add_option("--script", options.scriptPath,
                 "Run the actions of this studio-script JSON, then quit (see docs/STUDIO.md)");
  app.add_option(
      "--screenshot", options.screenshotPath,
      "Write a PNG of the window when the script ends (without a script: after the first frames, then quit)");
  app.add_option("--state", options.statePath, "Write the session's state as JSON when the studio quits");
  app.add_option("--preferences", options.preferencesPath,
                 "Preferences file (default: $XDG_CONFIG_HOME/rigforge/studio.json; \"none\" keeps none)");
  std::string size;
  app.add_option("--size", size, "Window size WIDTHxHEIGHT in pixels (default: as last time)");
  CLI11_PARSE(app, argc, argv);
  if (!size.empty()) {
    const size_t x = size.find('x');
    try {
      if (x == std::string::npos) throw std::invalid_argument(size);
      options.width = std::stoi(size.substr(0, x));
      options.height = std::stoi(size.substr(x + 1));
    } catch (const std::exception&) {
      std::fprintf(stderr, "rigforge-studio: --size: expected WIDTHxHEIGHT such as 1600x900, found \"%s\"\n",
                   size.c_str());
      return 1;
    }
    if (options.width < 320 || options.height < 240 || options.width > 16384 || options.height > 16384) {
      std::fprintf(stderr,
                   "rigforge-studio: --size: expected at least 320x240 and at most 16384x16384, found %s\n",
                   size.c_str());
      return 1;
    }
  }
  return rigforge::studio::runStudio(options);
}
