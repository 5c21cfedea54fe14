// Numbers as text, the one way debrisbox writes them into messages, file names and tables: printf formats
// (locale-independent in the C locale debrisbox runs in), so that outputs are the same everywhere.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace debrisbox {

// `value` through a printf format for one double, e.g. "%.6g" (messages, file names) or "%.9g" (CSVs).
inline std::string format_double(double value, const char* printf_format = "%.6g") {
  char text[64];
  std::snprintf(text, sizeof text, printf_format, value);
  return text;
}

// For messages about input: %.6g, with NaN and the infinities spelled out.
inline std::string format_number(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "infinity" : "-infinity";
  return format_double(value, "%.6g");
}

}  // namespace debrisbox
