#pragma once

// Content hashes of texts and files: the keys the study cache and the batch runner's resume decisions use.

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

#include "rigforge/core/result.hpp"

namespace rigforge {

// FNV-1a 64 of `bytes`, as 16 lowercase hex digits.
std::string fnv1aHex(std::string_view bytes);

// The content hashes of files, each file read once however many keys use it (the cache is keyed by path, size
// and modification time, so a file rewritten while the process runs is read again). Safe to share between
// threads.
class FileHashes {
 public:
  // fnv1aHex of the file's bytes; an error naming the file when it cannot be read.
  Result<std::string> of(const std::string& path);

 private:
  struct Entry {
    std::uintmax_t size = 0;
    long long modified = 0;  // the file's modification time, in the file clock's ticks
    std::string hash;
  };
  std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace rigforge
