#include "rigforge/document/content_hash.hpp"

#include <cstdint>
#include <filesystem>

#include "rigforge/document/atomic_file.hpp"

namespace rigforge {

std::string fnv1aHex(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text(16, '0');
  for (int i = 15; i >= 0; --i, hash >>= 4) text[static_cast<size_t>(i)] = kDigits[hash & 0xF];
  return text;
}

Result<std::string> FileHashes::of(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return makeError(ErrorCode::kIo, "expected a readable input file, found none", path);
  const long long modified =
      static_cast<long long>(std::filesystem::last_write_time(path, ec).time_since_epoch().count());
  {
    const std::lock_guard lock(mutex_);
    if (const auto found = entries_.find(path);
        found != entries_.end() && found->second.size == size && found->second.modified == modified)
      return found->second.hash;
  }
  Result<std::string> bytes = readFileText(path);
  if (!bytes) return bytes.error();
  std::string hash = fnv1aHex(*bytes);
  const std::lock_guard lock(mutex_);
  entries_[path] = Entry{size, modified, hash};
  return hash;
}

}  // namespace rigforge
