// libFuzzer target for the name-profile JSON reader: any bytes give a NameProfile or an Error, never a crash
// or a sanitizer report. Every name of a profile that parses must be found again as its own joint.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rigforge/armature/name_profile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const rigforge::Result<rigforge::NameProfileFile> file = rigforge::parseNameProfile(text, "fuzz.json");
  if (!file.ok()) return 0;
  const rigforge::NameProfile* profile = &file->profile;
  for (size_t joint = 0; joint < profile->jointNames.size(); ++joint) {
    for (const std::string& name : profile->jointNames[joint]) {
      const auto found = profile->find(name);
      if (!found || static_cast<size_t>(*found) != joint) __builtin_trap();
    }
  }
  return 0;
}
