#pragma once
// How numbers read in the text reports and messages. Internal to ocmb_io.
#include <cmath>
#include <cstdio>
#include <string>

namespace ocmb::io {

/// `x` with `digits` significant digits (printf's %g).
inline std::string Significant(double x, int digits) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

/// A power of ten as people write it in a formula: 1000 → "1e3".
inline std::string PowerOfTen(double x) { return "1e" + std::to_string(static_cast<int>(std::lround(std::log10(x)))); }

/// A utilization t* as a percentage of the limits, three significant digits;
/// "unbounded" when no finite t holds the load or reaches the rates.
inline std::string PercentText(double utilization) {
  return std::isfinite(utilization) ? Significant(100 * utilization, 3) + " %" : "unbounded";
}

}  // namespace ocmb::io
