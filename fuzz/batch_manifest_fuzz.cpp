// libFuzzer target for the batch manifest reader and planner (`rigforge batch`), with the retarget options it
// embeds: any bytes give a plan or an Error, never a crash or a sanitizer report. Globs are expanded against
// Debian's test models (read-only listing); no job is run.
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

#include "rigforge/batch/batch_plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rigforge::BatchPaths paths;
  paths.manifest = "/nonexistent-rigforge-fuzz";
  const auto manifest = rigforge::parseBatchManifest(text, "fuzz.json", paths);
  if (!manifest.ok()) return 0;
  if (manifest->groups.empty()) __builtin_trap();
  const auto plan = rigforge::planBatch(*manifest);
  if (!plan.ok()) return 0;
  std::set<std::string> outputs;
  for (const rigforge::BatchJob& job : plan->jobs) {
    if (!outputs.insert(job.output).second) __builtin_trap();  // two jobs writing one file
    for (const int dependency : job.dependsOn) {
      if (dependency < 0 || dependency >= job.index || plan->jobs[dependency].stage >= job.stage)
        __builtin_trap();
    }
  }
  return 0;
}
