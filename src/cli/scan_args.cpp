#include "scan_args.hpp"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <thread>

#include "ocmb/error.hpp"

namespace ocmb::cli {

void AddScanSetOptions(CLI::App* cmd, ScanSetArgs& a) {
  cmd->add_option("--max-faults", a.max_faults, "largest fault set size K, 0..8 (default 2; 0: the nominal mechanism alone)");
  cmd->add_option("--kinds", a.kinds, "fault kinds in the universe, comma-separated (default stuck,torque,lost)");
  cmd->add_option("--granularity", a.granularity, "joint: a stuck joint locks all its axes; axis: each axis alone")
      ->check(CLI::IsMember({"joint", "axis"}));
  cmd->add_option("--only", a.only, "comma-separated globs on fault names, e.g. '*-actuator'");
  cmd->add_option("--threads", a.threads, "worker threads (default: all cores); output does not depend on it");
  AddAnalysisOptions(cmd, a.analysis);
}

ScanOptions ToScanOptions(const ScanSetArgs& a) {
  ScanOptions o;
  o.max_faults = a.max_faults;
  SelectKinds(o, SplitList(a.kinds), "--kinds", "command line");
  StringToGranularity(a.granularity, &o.granularity);
  o.only = SplitList(a.only);
  o.threads = a.threads;
  o.analysis = a.analysis.ToOptions();
  RequireValid(o, "command line");
  return o;
}

std::array<int, 2> ParseSliceAxes(const std::string& option, const std::string& text) {
  const std::vector<std::string> names = SplitList(text);
  std::string valid;
  for (const char* n : kTaskCoordinateNames) valid += std::string(valid.empty() ? "" : ", ") + n;
  if (names.size() != 2)
    throw InputError(option + " " + text + ": give two pose coordinates, e.g. x,y (valid: " + valid + ")", "command line");
  std::array<int, 2> axes{};
  for (int k = 0; k < 2; ++k) {
    axes[k] = TaskCoordinateIndex(names[k]);
    if (axes[k] < 0)
      throw InputError(option + " " + text + ": unknown axis '" + names[k] + "'; valid axes: " + valid, "command line");
  }
  return axes;
}

Progress::Progress(std::string unit) : enabled_(isatty(2) != 0), unit_(std::move(unit)) {}

void Progress::operator()(std::uint64_t done, std::uint64_t total) {
  if (!enabled_ || total == 0) return;
  const int width = 30, filled = static_cast<int>(width * done / total);
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/" << total
            << " " << unit_ << std::flush;
  if (done >= total) std::cerr << "\n";
}

}  // namespace ocmb::cli
