#include "assimp_precheck.hpp"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

namespace rigforge::assimp_detail {

namespace {

constexpr size_t kHeaderLimit = 64 * 1024;  // bytes of a PLY header we look through for end_header

bool startsPly(const std::string& head) {
  return head.size() >= 4 && head.compare(0, 3, "ply") == 0 &&
         std::isspace(static_cast<unsigned char>(head[3]));
}

// The smallest text a vertex ("0 0 0\n") and a face ("3 0 1 2\n") of an OFF file can take, in bytes.
constexpr std::uint64_t kOffVertexBytes = 6;
constexpr std::uint64_t kOffFaceBytes = 8;

// The vertex and face counts an OFF file declares after its keyword ("OFF", "COFF", "NOFF", …), and the line
// they are on; nullopt when `head` is not an OFF header. A count too large for 64 bits reads as the maximum.
struct OffCounts {
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;
  int line = 1;
};
std::optional<OffCounts> readOffCounts(const std::string& head) {
  std::istringstream lines(head);
  std::string line;
  int number = 0;
  bool keyword = false;
  std::vector<std::uint64_t> counts;
  while (counts.size() < 2 && std::getline(lines, line)) {
    ++number;
    std::istringstream words(line);
    std::string word;
    while (counts.size() < 2 && words >> word) {
      if (word.front() == '#') break;
      if (!keyword) {
        if (word.size() < 3 || word.compare(word.size() - 3, 3, "OFF") != 0) return std::nullopt;
        keyword = true;
        continue;
      }
      std::uint64_t value = 0;
      const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
      if (error == std::errc::result_out_of_range)
        value = std::numeric_limits<std::uint64_t>::max();
      else if (error != std::errc() || end != word.data() + word.size())
        return std::nullopt;
      counts.push_back(value);
    }
  }
  if (counts.size() < 2) return std::nullopt;
  return OffCounts{counts[0], counts[1], number};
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
  // Assimp allocates whatever an OFF header declares before reading a vertex (minutes and gigabytes for
  // invalid/OutOfMemory.off): counts the file's size cannot hold are refused first.
  if (const std::optional<OffCounts> off = readOffCounts(head)) {
    std::error_code ec;
    const std::uint64_t bytes = std::filesystem::file_size(path, ec);
    const std::uint64_t vertexLimit = bytes / kOffVertexBytes;
    const std::uint64_t faceLimit = bytes / kOffFaceBytes;
    if (!ec && (off->vertices > vertexLimit || off->faces > faceLimit)) {
      return makeError(ErrorCode::kParse,
                       "expected vertex and face counts a file of " + std::to_string(bytes) +
                           " bytes can hold (at most " + std::to_string(vertexLimit) + " vertices, " +
                           std::to_string(faceLimit) + " faces), found " + std::to_string(off->vertices) +
                           " vertices and " + std::to_string(off->faces) + " faces",
                       path, std::to_string(off->line));
    }
  }
  return {};
}

}  // namespace rigforge::assimp_detail
