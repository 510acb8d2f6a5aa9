#include "cli/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "common/number_text.hpp"

namespace ocmb::cli {

Progress::Progress(std::string unit)
    : enabled_(isatty(2) != 0), unit_(std::move(unit)), start_(std::chrono::steady_clock::now()), drawn_() {}

namespace {
std::string Duration(double seconds) {
  const long s = std::lround(seconds);
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + std::to_string(s % 3600 / 60) + " min";
}
}  // namespace

std::string Progress::Line(std::uint64_t done, std::uint64_t total, double seconds, const std::string& unit) {
  const int width = 30, filled = total == 0 ? width : static_cast<int>(width * std::min(done, total) / total);
  std::string line = "[" + std::string(filled, '#') + std::string(width - filled, ' ') + "] " + std::to_string(done) +
                     "/" + std::to_string(total) + " " + unit;
  if (seconds < 0.5 || done == 0) return line;  // too early for a rate worth showing
  const double rate = static_cast<double>(done) / seconds;
  line += ", " + Significant(rate, 3) + "/s";
  line += done >= total ? ", " + Duration(seconds) : ", " + Duration(static_cast<double>(total - done) / rate) + " left";
  return line;
}

void Progress::operator()(std::uint64_t done, std::uint64_t total) {
  if (!enabled_ || total == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total && now - drawn_ < std::chrono::milliseconds(100)) return;
  drawn_ = now;
  // Clear to the end of the line: the new line may be shorter than the last.
  std::cerr << "\r" << Line(done, total, std::chrono::duration<double>(now - start_).count(), unit_) << "\033[K"
            << std::flush;
  if (done >= total) std::cerr << "\n";
}

}  // namespace ocmb::cli
