#include "study_machine.hpp"

#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <thread>

namespace rigforge::study {
namespace {

// The value after "key" and a separator on the first line of `path` that starts with `key`, or "".
std::string lineValue(const std::string& path, const std::string& key, char separator) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) != 0) continue;
    const size_t at = line.find(separator);
    if (at == std::string::npos) continue;
    std::string value = line.substr(at + 1);
    value.erase(0, value.find_first_not_of(" \t\""));
    while (!value.empty() && (value.back() == '"' || value.back() == ' ')) value.pop_back();
    return value;
  }
  return {};
}

}  // namespace

std::map<std::string, std::string> describeMachine() {
  std::map<std::string, std::string> machine;
  machine["cpu"] = lineValue("/proc/cpuinfo", "model name", ':');
  machine["cores"] = std::to_string(std::thread::hardware_concurrency());
  std::istringstream memory(lineValue("/proc/meminfo", "MemTotal", ':'));
  double kib = 0.0;
  if (memory >> kib) {
    std::ostringstream gib;
    gib << std::fixed << std::setprecision(1) << kib / (1024.0 * 1024.0) << " GiB";
    machine["memory"] = gib.str();
  }
  machine["os"] = lineValue("/etc/os-release", "PRETTY_NAME", '=');
  machine["compiler"] = __VERSION__;
  return machine;
}

double peakMemoryMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::ostringstream text;
  text << std::put_time(&utc, "%Y-%m-%dT%H:%M:%SZ");
  return text.str();
}

}  // namespace rigforge::study
