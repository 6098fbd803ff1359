#include "rigforge/document/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

namespace rigforge {

namespace {

Error ioError(const std::string& path, const std::string& what) {
  return makeError(ErrorCode::kIo, what + ": " + std::strerror(errno), path);
}

// The prefix of every temporary sibling of `path`: ".<file name>.tmp-", followed by "<pid>-<random>".
std::string temporaryPrefix(const std::filesystem::path& target) {
  return "." + target.filename().string() + ".tmp-";
}

std::string temporarySibling(const std::string& path) {
  std::random_device device;
  const std::filesystem::path target(path);
  const std::string suffix = std::to_string(::getpid()) + "-" + std::to_string(device());
  return (target.parent_path() / (temporaryPrefix(target) + suffix)).string();
}

}  // namespace

int removeAbandonedTemporaries(const std::string& path) {
  const std::filesystem::path target(path);
  const std::string prefix = temporaryPrefix(target);
  const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    const bool running = pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
    if (!running && std::filesystem::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

Status writeFileAtomically(const std::string& path, std::string_view bytes) {
  const std::filesystem::path target(path);
  if (target.filename().empty())
    return makeError(ErrorCode::kUsage, "expected a file name, found a folder", path);
  std::error_code ec;
  if (std::filesystem::is_directory(target, ec)) {
    return makeError(ErrorCode::kUsage, "expected a file name, found a folder", path);
  }
  const std::string temporary = temporarySibling(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return ioError(path, "cannot create a temporary file beside the output");
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const Error error = ioError(path, "cannot write");
      ::close(fd);
      ::unlink(temporary.c_str());
      return error;
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const Error error = ioError(path, "cannot flush");
    ::unlink(temporary.c_str());
    return error;
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const Error error = ioError(path, "cannot rename the temporary file over the output");
    ::unlink(temporary.c_str());
    return error;
  }
  return {};
}

namespace {

// Reads a whole file into a byte container (std::string or std::vector<std::uint8_t>) with one read call.
template <typename Container>
Result<Container> readWholeFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return makeError(ErrorCode::kIo, "expected a file, found a folder", path);
  std::ifstream stream(path, std::ios::binary | std::ios::ate);
  if (!stream) return ioError(path, "cannot open");
  const std::streamoff size = stream.tellg();
  if (size < 0) return ioError(path, "cannot read");
  Container bytes(static_cast<size_t>(size), 0);
  stream.seekg(0);
  if (!stream.read(reinterpret_cast<char*>(bytes.data()), size)) return ioError(path, "cannot read");
  return bytes;
}

}  // namespace

Result<std::vector<std::uint8_t>> readFileBytes(const std::string& path) {
  return readWholeFile<std::vector<std::uint8_t>>(path);
}

Result<std::string> readFileText(const std::string& path) { return readWholeFile<std::string>(path); }

}  // namespace rigforge
