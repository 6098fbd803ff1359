// libFuzzer target for OBJ through Assimp and the rig layer's mesh preparation, the path a scan takes into
// `rigforge rig`: the bytes are written to one temporary .obj file (loadWithAssimp reads files), loaded,
// gathered in model space and prepared. Any input gives a Character or an Error, and every loaded mesh a
// PreparedMesh or an Error, never a crash, a hang or a sanitizer report; a prepared mesh has only finite
// positions and indices in range.
#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "rigforge/io/assimp_import.hpp"
#include "rigforge/rig/mesh_gather.hpp"
#include "rigforge/rig/mesh_prepare.hpp"

namespace {

// A temporary file for this process's inputs, removed at exit.
const std::string& scratchPath() {
  static const std::string path = [] {
    std::string pattern = "/tmp/rigforge-fuzz-XXXXXX.obj";
    const int fd = mkstemps(pattern.data(), 4);
    if (fd < 0) __builtin_trap();
    close(fd);
    std::atexit([] { std::remove(scratchPath().c_str()); });
    return pattern;
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = scratchPath();
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) __builtin_trap();
  if (std::fwrite(data, 1, size, file) != size) __builtin_trap();
  std::fclose(file);
  const rigforge::Result<rigforge::Character> character = rigforge::loadWithAssimp(path);
  if (!character.ok()) return 0;
  const rigforge::GatheredMesh mesh = rigforge::gatherCharacterMesh(*character);
  const rigforge::Result<rigforge::PreparedMesh> prepared =
      rigforge::prepareMesh(mesh.positions, mesh.indices);
  if (!prepared.ok()) return 0;
  for (const rigforge::Vec3& p : prepared->positions) {
    if (!p.allFinite()) __builtin_trap();
  }
  for (const std::uint32_t index : prepared->indices) {
    if (index >= prepared->positions.size()) __builtin_trap();
  }
  return 0;
}
