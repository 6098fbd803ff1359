#include "import_flags.hpp"

#include "rigforge/core/length_unit.hpp"

namespace rigforge::cli {

void ImportFlags::addTo(CLI::App& command) {
  command
      .add_option("--unit", unit, "File length unit: m, cm, mm, inch, ft, cmu (0.0564 m) or metres per unit")
      ->type_name("UNIT");
  command.add_option("--up", up, "File up axis: y, z, -z or x (default: detect)")->type_name("AXIS");
  command.add_flag("--keep-units", keepUnits,
                   "Keep the file's own units and axes (no conversion to metres, +Y up)");
}

Result<ImportOptions> ImportFlags::toOptions() const {
  ImportOptions options;
  options.convertToMetresYUp = !keepUnits;
  if (!unit.empty()) {
    options.metresPerUnit = parseMetresPerUnit(unit);
    if (!options.metresPerUnit) {
      return makeError(
          ErrorCode::kUsage,
          "--unit: expected m, cm, mm, dm, inch, ft, cmu or a positive number of metres, found '" + unit +
              "'");
    }
  }
  if (!up.empty()) {
    options.up = parseUpAxis(up);
    if (!options.up) return makeError(ErrorCode::kUsage, "--up: expected y, z, -z or x, found '" + up + "'");
  }
  return options;
}

}  // namespace rigforge::cli
