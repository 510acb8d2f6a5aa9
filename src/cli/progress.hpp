#pragma once
// The progress line of the long commands (scan, map, report, certify).
#include <chrono>
#include <cstdint>
#include <string>

namespace ocmb::cli {

/// A progress line on stderr when it is a terminal (docs/command-line.md): the bar,
/// done/total, the rate and the time left, redrawn at most ten times a second.
class Progress {
 public:
  explicit Progress(std::string unit);
  void operator()(std::uint64_t done, std::uint64_t total);
  /// The line for `done` of `total` after `seconds`.
  static std::string Line(std::uint64_t done, std::uint64_t total, double seconds, const std::string& unit);

 private:
  bool enabled_;
  std::string unit_;
  std::chrono::steady_clock::time_point start_, drawn_;
};

}  // namespace ocmb::cli
