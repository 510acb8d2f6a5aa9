#pragma once
// How numbers read in every report and message, and the rounding that reports
// (and so the scan's worst cases and the shard merge) rely on: one rule each.
// Internal, shared by the core, io and the command line (like names.hpp).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace ocmb {

/// The significant digits a report carries (JSON, CSV rows).
inline constexpr int kReportedDigits = 12;
/// |x| below this is written 0: rounding noise of a unit-scale (dimensionless) figure.
inline constexpr double kZeroSnap = 1e-13;

/// `x` with `digits` significant digits (printf's %g).
inline std::string Significant(double x, int digits) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

/// `x` with `decimals` digits after the point (printf's %f), "+" in front of a
/// positive value when `sign`.
inline std::string Fixed(double x, int decimals, bool sign = false) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, sign ? "%+.*f" : "%.*f", decimals, x);
  return buffer;
}

/// `x` in exponent form with `decimals` digits after the point (printf's %e).
inline std::string Scientific(double x, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*e", decimals, x);
  return buffer;
}

/// A power of ten as people write it in a formula: 1000 → "1e3", 1e-9 → "1e-9".
inline std::string PowerOfTen(double x) { return "1e" + std::to_string(static_cast<int>(std::lround(std::log10(x)))); }

/// 0 for |x| < kZeroSnap, else x.
inline double SnapToZero(double x) { return std::abs(x) < kZeroSnap ? 0.0 : x; }

/// `x` with the reported digits; non-finite values unchanged.
inline double RoundedToReported(double x) {
  return std::isfinite(x) ? std::strtod(Significant(x, kReportedDigits).c_str(), nullptr) : x;
}

/// A utilization t* as a percentage of the limits, three significant digits;
/// "unbounded" when no finite t holds the load or reaches the rates.
inline std::string PercentText(double utilization) {
  return std::isfinite(utilization) ? Significant(100 * utilization, 3) + " %" : "unbounded";
}

}  // namespace ocmb
