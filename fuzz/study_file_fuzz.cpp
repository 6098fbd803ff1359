// libFuzzer target for the study file reader (`rigforge study`), with the retarget options it embeds: any
// bytes give a study or an Error, never a crash or a sanitizer report. Globs are expanded against Debian's
// test models (read-only listing); no cell is run.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rigforge/study/study_definition.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rigforge::StudyPaths paths;
  paths.study = paths.models;
  const auto study = rigforge::parseStudy(text, "fuzz.json", paths);
  if (!study.ok()) return 0;
  if (study->methods.empty() || study->name.empty()) __builtin_trap();
  if (study->kind == rigforge::StudyKind::kRetarget && (study->motions.empty() || study->characters.empty()))
    __builtin_trap();
  return 0;
}
