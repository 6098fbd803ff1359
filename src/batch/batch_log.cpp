#include "batch_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>

namespace rigforge::batch {

std::string utcTimestamp() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const long long millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[96];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03lldZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, millis);
  return text;
}

std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return {};
  return name;
}

Status BatchLogWriter::open(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder, ec);
  out_.open(path, std::ios::app);
  if (!out_)
    return makeError(ErrorCode::kIo, "expected a log file that can be appended to, found none", path);
  return {};
}

void BatchLogWriter::append(const nlohmann::json& line) {
  const std::string text = line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  const std::lock_guard lock(mutex_);
  out_ << text;
  out_.flush();
}

std::vector<nlohmann::json> readBatchLogs(const std::string& stateFolder) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  const std::filesystem::path state(stateFolder);
  if (std::filesystem::is_regular_file(state / "log.jsonl", ec)) files.push_back(state / "log.jsonl");
  for (const auto& entry : std::filesystem::directory_iterator(state / "logs", ec)) {
    if (entry.path().extension() == ".jsonl") files.push_back(entry.path());
  }
  std::vector<nlohmann::json> lines;
  for (const std::filesystem::path& file : files) {
    std::ifstream in(file);
    for (std::string text; std::getline(in, text);) {
      nlohmann::json line = nlohmann::json::parse(text, nullptr, false);
      if (line.is_object() && line.contains("finished") && line["finished"].is_string())
        lines.push_back(std::move(line));
    }
  }
  std::stable_sort(lines.begin(), lines.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a["finished"].get<std::string>() < b["finished"].get<std::string>();
  });
  return lines;
}

}  // namespace rigforge::batch
