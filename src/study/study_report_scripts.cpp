// Finding and reading the Vega scripts that index.html inlines.
#include <cstdlib>
#include <filesystem>

#include "rigforge/document/atomic_file.hpp"
#include "study_report_parts.hpp"

#ifndef RIGFORGE_REPORT_SCRIPTS_DIR
#error \
    "RIGFORGE_REPORT_SCRIPTS_DIR (the default folder of the report's npm packages) is set by src/CMakeLists.txt"
#endif

namespace rigforge {

namespace {

// A package the report needs: its folder under the scripts folder, its browser build and the major version
// whose build that is.
struct ScriptPackage {
  const char* name;
  const char* build;  // path of the browser build inside the package
  int major;
};

constexpr ScriptPackage kPackages[] = {
    {"vega", "build/vega.min.js", 5},
    {"vega-lite", "build/vega-lite.min.js", 5},
    {"vega-embed", "build/vega-embed.min.js", 6},
};

Error reportScriptsError(ErrorCode code, const std::string& folder, const std::string& what) {
  const std::string expected =
      "expected the study report's scripts (npm packages vega 5, vega-lite 5 and vega-embed 6) in this "
      "folder";
  const std::string remedy =
      "run scripts/setup.sh to install them (or set RIGFORGE_REPORT_SCRIPTS to a node_modules folder with "
      "them)";
  return makeError(code, expected + ", but " + what + "; " + remedy, folder);
}

std::string withoutSourceMap(std::string text) {
  const size_t comment = text.rfind("//# sourceMappingURL=");
  if (comment != std::string::npos && text.find('\n', comment) == std::string::npos) text.erase(comment);
  return text;
}

Result<StudyReportScript> readReportScriptPackage(const std::string& folder, const ScriptPackage& package) {
  const std::filesystem::path root = std::filesystem::path(folder) / package.name;
  const std::string manifestPath = (root / "package.json").string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(manifestPath, ec)) {
    return reportScriptsError(ErrorCode::kIo, folder, std::string(package.name) + "/package.json is missing");
  }
  Result<std::string> manifestText = readFileText(manifestPath);
  if (!manifestText) return reportScriptsError(ErrorCode::kIo, folder, manifestText.error().toString());
  const nlohmann::json manifest = nlohmann::json::parse(*manifestText, nullptr, false);
  const std::string version =
      manifest.is_object() && manifest.contains("version") && manifest["version"].is_string()
          ? manifest["version"].get<std::string>()
          : "";
  if (version.empty()) {
    return reportScriptsError(ErrorCode::kIo, folder,
                              std::string(package.name) + "/package.json has no version");
  }
  if (std::atoi(version.c_str()) != package.major) {
    return reportScriptsError(ErrorCode::kUnsupported, folder,
                              std::string(package.name) + " is version " + version + ", expected " +
                                  std::to_string(package.major) + ".x");
  }
  const std::string buildPath = (root / package.build).string();
  if (!std::filesystem::is_regular_file(buildPath, ec)) {
    return reportScriptsError(ErrorCode::kIo, folder,
                              std::string(package.name) + "/" + package.build + " is missing");
  }
  Result<std::string> text = readFileText(buildPath);
  if (!text) return reportScriptsError(ErrorCode::kIo, folder, text.error().toString());
  return StudyReportScript{package.name, version, withoutSourceMap(std::move(*text))};
}

}  // namespace

std::string studyReportScriptsDir(const StudyReportOptions& options) {
  if (!options.scriptsDir.empty()) return options.scriptsDir;
  const char* fromEnvironment = std::getenv("RIGFORGE_REPORT_SCRIPTS");
  if (fromEnvironment != nullptr && *fromEnvironment != '\0') return fromEnvironment;
  return RIGFORGE_REPORT_SCRIPTS_DIR;
}

Result<std::vector<StudyReportScript>> readStudyReportScripts(const StudyReportOptions& options) {
  const std::string folder = studyReportScriptsDir(options);
  std::vector<StudyReportScript> scripts;
  for (const ScriptPackage& package : kPackages) {
    Result<StudyReportScript> script = readReportScriptPackage(folder, package);
    if (!script) return script.error();
    scripts.push_back(std::move(*script));
  }
  return scripts;
}

Status checkStudyReportScripts(const StudyReportOptions& options) {
  Result<std::vector<StudyReportScript>> scripts = readStudyReportScripts(options);
  if (!scripts) return scripts.error();
  return {};
}

}  // namespace rigforge
