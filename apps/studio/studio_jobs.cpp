#include "studio_jobs.hpp"

#include "rigforge/armature/name_profile.hpp"
#include "rigforge/editor/character_commands.hpp"
#include "rigforge/editor/document_commands.hpp"
#include "rigforge/editor/file_actions.hpp"
#include "rigforge/rig/character_rigging.hpp"
#include "rigforge/rig/external_rigger.hpp"
#include "rigforge/rig/native_rigger.hpp"
#include "rigforge/rig/weights_character.hpp"

namespace rigforge::studio {

Status startJob(StudioSession& session, std::string label, JobWork work) {
  if (jobRunning(session)) {
    Error error = makeError(ErrorCode::kUsage, "expected no job running, found \"" + session.job->label() +
                                                   "\" (wait for it or cancel it)");
    session.log.error(error.toString());
    return error;
  }
  session.log.info(label + "...");
  session.jobFailed = false;
  session.job = std::make_unique<editor::BackgroundJob<std::unique_ptr<editor::Command>>>(std::move(label),
                                                                                          std::move(work));
  return {};
}

bool jobRunning(const StudioSession& session) { return session.job != nullptr; }

void pollJob(StudioSession& session) {
  if (!session.job || !session.job->finished()) return;
  std::optional<Result<std::unique_ptr<editor::Command>>> result = session.job->takeResult();
  const std::string label = session.job->label();
  session.job.reset();
  if (!result) return;
  if (!*result) {
    if (result->error().code == ErrorCode::kCancelled) {
      session.log.warning(label + ": cancelled");  // what the user asked for: no failure
      return;
    }
    session.log.error(result->error().toString());
    session.jobFailed = true;
    return;
  }
  if (Status status = session.history.execute(session.document, std::move(result->value())); !status) {
    session.log.error(status.error().toString());
    session.jobFailed = true;
    return;
  }
  session.log.info(label + ": done");
}

Status startRig(StudioSession& session, editor::CharacterId id, const std::string& rigger,
                const std::string& profile, WeightsMethod weights) {
  const editor::DocumentCharacter* character = session.document.find(id);
  if (character == nullptr) return makeError(ErrorCode::kUsage, "expected a character to rig, found none");
  const NameProfile* named = findNameProfile(profile);
  const NameProfile* mixamo = findNameProfile("mixamo");
  if (named == nullptr || mixamo == nullptr) {
    return makeError(ErrorCode::kUsage, "expected a joint-name profile, found \"" + profile + "\"");
  }
  CharacterRigOptions options;
  options.rig.weights.method = weights;
  if (named != mixamo) options.jointNames = profileRenaming(*mixamo, *named);
  std::optional<ExternalRiggerConfig> external;
  if (rigger != "native") {
    Result<std::vector<ExternalRiggerConfig>> riggers = loadRiggerConfig(session.preferences.riggersConfig);
    if (!riggers) return riggers.error();
    for (const ExternalRiggerConfig& config : *riggers) {
      if (config.name == rigger) external = config;
    }
    if (!external)
      return makeError(ErrorCode::kUsage, "expected a rigger called \"" + rigger + "\" in the config",
                       session.preferences.riggersConfig);
  }
  const Character input = character->character;
  const Vec3 placement = editor::placementBeside(session.document, input);
  const std::string name = input.name.empty() ? "character" : input.name;
  return startJob(
      session, "Rigging " + name,
      [input, options, external, placement,
       name](const ProgressCallback& progress) -> Result<std::unique_ptr<editor::Command>> {
        CharacterRigOptions withProgress = options;
        withProgress.progress = progress;
        NativeHumanoidRigger native;
        std::unique_ptr<ExternalRigger> tool =
            external ? std::make_unique<ExternalRigger>(*external) : nullptr;
        AutoRigger& chosen = tool ? static_cast<AutoRigger&>(*tool) : static_cast<AutoRigger&>(native);
        Result<CharacterRig> rigged = rigCharacter(input, chosen, withProgress);
        if (!rigged) return rigged.error();
        editor::DocumentCharacter added;
        added.character = std::move(rigged->character);
        added.character.name = name + " (rigged)";
        added.placement = placement;
        return std::unique_ptr<editor::Command>(std::make_unique<editor::AddCharacter>(std::move(added)));
      });
}

Status startWeights(StudioSession& session, editor::CharacterId id, WeightsMethod method) {
  const editor::DocumentCharacter* character = session.document.find(id);
  if (character == nullptr) return makeError(ErrorCode::kUsage, "expected a character to weight, found none");
  const Character input = character->character;
  return startJob(
      session, std::string("Computing ") + toString(method) + " weights of " + input.name,
      [input, id, method](const ProgressCallback& progress) -> Result<std::unique_ptr<editor::Command>> {
        Character weighted = input;
        CharacterWeightsOptions options;
        options.weights.method = method;
        options.weights.progress = progress;
        Result<CharacterWeightsReport> report = recomputeCharacterWeights(weighted, options);
        if (!report) return report.error();
        return std::unique_ptr<editor::Command>(std::make_unique<editor::ReplaceCharacterContent>(
            id, std::move(weighted), std::string(toString(method)) + " weights"));
      });
}

}  // namespace rigforge::studio
