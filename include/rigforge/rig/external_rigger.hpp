#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rigforge/core/result.hpp"
#include "rigforge/rig/auto_rigger.hpp"

namespace rigforge {

// How to call one external rigging tool, as a user writes it in the config file: the command as an argument
// vector with placeholders, the folder it runs in, a time limit and the format of the rig it writes.
// Placeholders in arguments: {mesh} (the OBJ RigForge writes), {output} (the rig file the tool must write),
// {workdir} (a fresh scratch folder, removed afterwards).
struct ExternalRiggerConfig {
  std::string name;                  // how the user selects it: `rigforge rig --rigger NAME`
  std::vector<std::string> command;  // e.g. ["conda", "run", "-n", "rignet", "python", "quick_start.py", …]
  std::string workingDirectory;      // empty: the scratch folder
  std::string scratchRoot;           // where the scratch folder is made; empty: the system temporary folder
  double timeoutSeconds = 600.0;     // > 0
  std::string format = "rignet";     // rig file format; only "rignet" is read today
};

// Reads the riggers of a RigForge config file (kind "config", version 1):
// {"rigforge": "config", "version": 1, "riggers": [{"name", "command", "workingDirectory", "timeoutSeconds",
// "format", "scratchRoot"}]}. Errors carry the JSON path ("/riggers/0/command: expected a non-empty array of
// strings").
Result<std::vector<ExternalRiggerConfig>> loadRiggerConfig(const std::string& path);
// The same from the document's text; errors name `nameForErrors`.
Result<std::vector<ExternalRiggerConfig>> parseRiggerConfig(std::string_view text,
                                                            const std::string& nameForErrors);

// Runs an external tool as an AutoRigger: writes the mesh as OBJ into a scratch folder, runs the command
// (subprocess.hpp, no shell), reads back and validates the rig file, and turns it into a Skeleton (each
// joint's +Y towards its child) with normalized influences for every mesh vertex. Vertices the tool left
// without weights take their nearest joint, and the report says how many. The scratch folder is removed in
// every case; the tool's stderr goes into the report (and into the error when it fails).
class ExternalRigger : public AutoRigger {
 public:
  explicit ExternalRigger(ExternalRiggerConfig config);
  std::string name() const override { return config_.name; }
  Result<RigResult> rig(const RigMesh& mesh, const AutoRigOptions& options) override;

 private:
  ExternalRiggerConfig config_;
};

}  // namespace rigforge
