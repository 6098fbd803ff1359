#pragma once

// What the report says about the machine a study ran on.

#include <map>
#include <string>

namespace rigforge::study {

// "cpu" (model name), "cores" (hardware threads), "memory" (GiB), "os" (PRETTY_NAME), "compiler".
std::map<std::string, std::string> describeMachine();

// The process's peak resident memory so far, MiB.
double peakMemoryMiB();

// Now in UTC as ISO 8601 ("2026-12-17T21:40:07Z").
std::string utcNow();

}  // namespace rigforge::study
