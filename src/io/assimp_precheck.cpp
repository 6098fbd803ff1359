#include "assimp_precheck.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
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

// An element of a PLY header ("element vertex 8") with the fewest bytes one of its records can take in the
// body: per property its binary size, or 2 bytes ("0 ") in ASCII; a list at least its count.
struct PlyElement {
  std::uint64_t count = 0;
  std::uint64_t minBytes = 0;
  int line = 0;
};

std::uint64_t plyTypeBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "double" || type == "float64") return 8;
  return 4;  // int, uint, float and their sized names
}

// The elements a PLY header declares, up to end_header, with the header's size in bytes.
std::vector<PlyElement> readPlyElements(const std::string& head, size_t* headerBytes) {
  std::vector<PlyElement> elements;
  bool ascii = false;
  std::istringstream lines(head);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") break;
    if (keyword == "format") {
      std::string format;
      words >> format;
      ascii = format == "ascii";
    } else if (keyword == "element") {
      std::string name;
      PlyElement element;
      words >> name >> element.count;
      element.line = number;
      elements.push_back(element);
    } else if (keyword == "property" && !elements.empty()) {
      std::string type;
      words >> type;
      if (type == "list") words >> type;  // a list takes at least its count
      elements.back().minBytes += ascii ? 2 : plyTypeBytes(type);
    }
  }
  const std::streamoff at = lines.tellg();
  *headerBytes = at < 0 ? head.size() : static_cast<size_t>(at);
  return elements;
}

// A PLY header whose element counts need more bytes than the file has after it: Assimp reserves and reads
// that many records (zeros past the end) instead of failing.
Status checkPlyCounts(const std::string& head, std::uint64_t fileBytes, const std::string& path) {
  size_t headerBytes = 0;
  std::uint64_t needed = 0;
  for (const PlyElement& element : readPlyElements(head, &headerBytes)) {
    const std::uint64_t body = fileBytes > headerBytes ? fileBytes - headerBytes : 0;
    if (element.minBytes > 0 && element.count > (body - std::min(body, needed)) / element.minBytes) {
      return makeError(ErrorCode::kParse,
                       "expected element counts the file's " + std::to_string(body) +
                           " bytes after the header can hold, found " + std::to_string(element.count) +
                           " records of at least " + std::to_string(element.minBytes) + " bytes",
                       path, std::to_string(element.line));
    }
    needed += element.count * element.minBytes;
  }
  return {};
}

// A binary STL (80-byte header, a facet count, 50 bytes per facet) whose count needs more bytes than the
// file has. ASCII STL starts with "solid", as some binary headers do: those are binary only when the
// count matches the size exactly, which then passes.
Status checkStlCount(const std::string& head, std::uint64_t fileBytes, const std::string& path) {
  if (head.size() < 84 || head.compare(0, 5, "solid") == 0) return {};
  std::uint32_t facets = 0;
  for (int b = 3; b >= 0; --b)
    facets = facets << 8 | static_cast<unsigned char>(head[80 + static_cast<size_t>(b)]);
  if (84 + 50 * std::uint64_t{facets} <= fileBytes) return {};
  return makeError(ErrorCode::kParse,
                   "expected a facet count a binary STL of " + std::to_string(fileBytes) +
                       " bytes can hold (at most " + std::to_string((fileBytes - 84) / 50) + "), found " +
                       std::to_string(facets),
                   path, "byte 80");
}

// OFF face lines ("3 0 1 7") whose vertex indices are not below the vertex count: Assimp's OFF reader keeps
// such a face with a vertex it makes up. Vertices and faces follow the counts line in order.
Status checkOffFaces(const std::string& path, const OffCounts& counts) {
  std::ifstream stream(path, std::ios::binary);
  std::string line;
  int number = 0;
  while (number < counts.line && std::getline(stream, line)) ++number;
  std::uint64_t vertices = 0;
  while (std::getline(stream, line)) {
    ++number;
    std::istringstream words(line);
    std::string first;
    if (!(words >> first) || first.front() == '#') continue;
    if (vertices < counts.vertices) {
      ++vertices;
      continue;
    }
    std::uint64_t corners = 0;
    std::from_chars(first.data(), first.data() + first.size(), corners);
    for (std::uint64_t c = 0; c < corners; ++c) {
      std::uint64_t index = 0;
      if (!(words >> index) || index >= counts.vertices) {
        return makeError(ErrorCode::kParse,
                         "expected " + std::to_string(corners) + " vertex indices below " +
                             std::to_string(counts.vertices) + " in a face, found one that is not",
                         path, std::to_string(number));
      }
    }
  }
  return {};
}

// An XML document cut short (Assimp says only "malformed XML"): its closing tag must come last.
Status checkXmlEnd(const std::string& path, const std::string& closingTag) {
  std::ifstream stream(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  if (text.find('\0') != std::string::npos) return {};  // UTF-16: left to Assimp
  const size_t end = text.find_last_not_of(" \t\r\n");
  if (end != std::string::npos && end + 1 >= closingTag.size() &&
      text.compare(end + 1 - closingTag.size(), closingTag.size(), closingTag) == 0) {
    return {};
  }
  return makeError(ErrorCode::kParse,
                   "expected the document to end with " + closingTag + ", found none (truncated?)", path,
                   std::to_string(1 + std::count(text.begin(), text.end(), '\n')));
}

std::string lowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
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
  std::error_code sizeError;
  const std::uint64_t fileBytes = std::filesystem::file_size(path, sizeError);
  if (startsPly(head) && !sizeError) {
    if (Status status = checkPlyCounts(head, fileBytes, path); !status) return status;
  }
  const std::string extension = lowerExtension(path);
  if (extension == ".stl" && !sizeError) {
    if (Status status = checkStlCount(head, fileBytes, path); !status) return status;
  }
  if (extension == ".dae") {
    if (Status status = checkXmlEnd(path, "</COLLADA>"); !status) return status;
  }
  if (extension == ".obj") {
    std::ifstream whole(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(whole)), std::istreambuf_iterator<char>());
    if (Status status = precheckObj(text, path); !status) return status;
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
    if (Status status = checkOffFaces(path, *off); !status) return status;
  }
  return {};
}

}  // namespace rigforge::assimp_detail
