#pragma once

// The batch log: one JSON line per finished job, appended by the runs and read back by the status.

#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rigforge/core/result.hpp"

namespace rigforge::batch {

// Now, in UTC, as "2026-12-18T01:02:03.456Z" (sorts as text in time order).
std::string utcTimestamp();

// This machine's host name ("" when unknown).
std::string hostName();

// Appends JSON lines to one file, one whole line per call, flushed at once (a killed run keeps every line it
// wrote). Safe to share between threads.
class BatchLogWriter {
 public:
  // Opens `path` for appending, making its folder.
  Status open(const std::string& path);
  void append(const nlohmann::json& line);

 private:
  std::mutex mutex_;
  std::ofstream out_;
};

// Every line of every log of a batch ("<state>/log.jsonl", "<state>/logs/*.jsonl"), oldest first by their
// "finished" time; lines that do not parse (a line cut by a kill) are left out.
std::vector<nlohmann::json> readBatchLogs(const std::string& stateFolder);

}  // namespace rigforge::batch
