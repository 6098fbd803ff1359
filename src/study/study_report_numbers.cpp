// How the study report writes figures: rounded for people in the page, exact in results.csv.
#include <charconv>
#include <cmath>
#include <cstdio>

#include "study_report_parts.hpp"

namespace rigforge {

std::string studyReportNumber(double value) {
  if (!std::isfinite(value)) return "–";
  if (value == 0.0) return "0";
  const double magnitude = std::fabs(value);
  char text[64];
  if (magnitude < 1e-3) {
    std::snprintf(text, sizeof(text), "%.2e", value);
  } else {
    // Decimals for 3 significant digits, none once the integer part has them (12346 stays 12346).
    const int digitsBeforePoint = static_cast<int>(std::floor(std::log10(magnitude))) + 1;
    const int decimals = digitsBeforePoint >= 3 ? 0 : 3 - digitsBeforePoint;
    std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  }
  return text;
}

std::string studyExactNumber(double value) {
  if (!std::isfinite(value)) return "";
  char text[64];
  const std::to_chars_result written = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, written.ptr);
}

}  // namespace rigforge
