#include "assimp_precheck.hpp"

#include <cctype>
#include <fstream>

namespace rigforge::assimp_detail {

namespace {

constexpr size_t kHeaderLimit = 64 * 1024;  // bytes of a PLY header we look through for end_header

bool startsPly(const std::string& head) {
  return head.size() >= 4 && head.compare(0, 3, "ply") == 0 &&
         std::isspace(static_cast<unsigned char>(head[3]));
}

}  // namespace

Status precheckForAssimp(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
    return makeError(ErrorCode::kIo, "expected a readable file, found one that cannot be opened", path);
  std::string head(kHeaderLimit, '\0');
  stream.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(stream.gcount()));
  if (startsPly(head) && head.find("end_header") == std::string::npos) {
    return makeError(ErrorCode::kParse,
                     "expected a PLY header ending in 'end_header', found none (truncated?)", path, "1");
  }
  return {};
}

}  // namespace rigforge::assimp_detail
