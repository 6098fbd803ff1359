#include <chrono>
#include <filesystem>

#include "rigforge/document/atomic_file.hpp"
#include "rigforge/eval/retarget_output_metrics.hpp"
#include "rigforge/io/character_file.hpp"
#include "rigforge/rig/subprocess.hpp"
#include "study_cell.hpp"
#include "study_columns.hpp"

namespace rigforge::study {
namespace {

constexpr size_t kStderrShown = 2000;  // bytes of a failing tool's stderr put into the cell's error

std::string stderrTail(const std::string& path) {
  Result<std::string> text = readFileText(path);
  return text ? stderrNote(*text, kStderrShown) : std::string();
}

}  // namespace

StudyCellResult runExternalRetargetCell(const CellInputs& inputs) {
  const auto started = std::chrono::steady_clock::now();
  StudyCellResult cell = startCell(inputs);
  const StudyDefinition& study = *inputs.study;
  const StudyMethod& method = study.methods[static_cast<size_t>(inputs.plan->method)];
  const StudyMotion& motion = study.motions[static_cast<size_t>(inputs.plan->motion)];
  const StudyCharacter& character = study.characters[static_cast<size_t>(inputs.plan->character)];
  const std::filesystem::path folder(inputs.folder);
  const std::string outputName = "output." + method.command->outputExtension;
  const std::string output = (folder / outputName).string();
  const std::filesystem::path work = folder / "work";
  std::error_code ec;
  std::filesystem::remove(output, ec);
  std::filesystem::create_directories(work, ec);
  SubprocessSpec spec;
  spec.arguments =
      commandArguments(*method.command, study,
                       {{"{source}", motion.path},
                        {"{clip}", inputs.source->clips[static_cast<size_t>(inputs.sourceClip)].name},
                        {"{target}", character.path},
                        {"{output}", output},
                        {"{workdir}", work.string()}});
  spec.timeoutSeconds = method.command->timeoutSeconds;
  spec.stdoutPath = (folder / "tool-stdout.txt").string();
  spec.stderrPath = (folder / "tool-stderr.txt").string();
  Result<SubprocessOutcome> outcome = runSubprocess(spec);
  std::filesystem::remove_all(work, ec);
  const std::string tool = "'" + method.name + "' (" + spec.arguments.front() + ")";
  if (!outcome) {
    cell.error = outcome.error().toString();
    return cell;
  }
  if (outcome->timedOut) {
    cell.error = tool + " ran longer than its " + std::to_string(static_cast<int>(spec.timeoutSeconds)) +
                 " s limit and was stopped" + stderrTail(spec.stderrPath);
    return cell;
  }
  if (outcome->exitCode != 0) {
    cell.error =
        tool + " failed with exit code " + std::to_string(outcome->exitCode) + stderrTail(spec.stderrPath);
    return cell;
  }
  Result<Character> loaded = loadCharacter(output);
  if (!loaded) {
    cell.error = tool + " exited 0 but its output could not be read: " + loaded.error().toString();
    return cell;
  }
  if (loaded->clips.empty()) {
    cell.error = tool + " exited 0 but its output has no clip: " + output;
    return cell;
  }
  cell.output = inputs.relativeFolder + "/" + outputName;
  Result<RetargetOutputMetrics> measured =
      measureRetargetOutput(*inputs.source, inputs.sourceClip, *loaded, 0);
  if (!measured) {
    cell.error = measured.error().toString();
    return cell;
  }
  addOutputMetrics(*measured, cell);
  if (measured->frames > 0) cell.metrics["msPerFrame"] = 1000.0 * outcome->seconds / measured->frames;
  cell.ok = true;
  cell.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return cell;
}

}  // namespace rigforge::study
