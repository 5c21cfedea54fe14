// Numbers as text, the one way debrisbox writes them into messages, file names, scripts and tables: printf formats
// (locale-independent in the C locale debrisbox runs in), so that outputs are the same everywhere. The CSV tables
// add their own rule for a NaN on top of format_double (io/table_writer.h).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

namespace debrisbox {

// `value` through a printf format for one double, e.g. "%.6g" (messages, file names) or "%.9g" (CSVs). Never cut
// short, however long the text ("%.6f" of 1e300).
inline std::string format_double(double value, const char* printf_format = "%.6g") {
  char text[64];
  const int length = std::snprintf(text, sizeof text, printf_format, value);
  if (length < static_cast<int>(sizeof text)) return text;
  std::string long_text(static_cast<std::size_t>(length) + 1, '\0');
  std::snprintf(long_text.data(), long_text.size(), printf_format, value);
  long_text.pop_back();
  return long_text;
}

// %.17g: as many digits as read back as the same double, bit for bit (export csv's states, the LAMMPS deck and
// data file, the analytic cases' scenes).
inline constexpr const char* kExactFormat = "%.17g";
inline std::string format_exact(double value) { return format_double(value, kExactFormat); }

// `value` through `printf_format` when it is finite, else `otherwise` (a gnuplot script's "NaN", a report's "-").
inline std::string format_finite_or(double value, const char* printf_format, std::string_view otherwise) {
  return std::isfinite(value) ? format_double(value, printf_format) : std::string(otherwise);
}

// For messages about input: %.6g, with NaN and the infinities spelled out.
inline std::string format_number(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "infinity" : "-infinity";
  return format_double(value, "%.6g");
}

}  // namespace debrisbox
