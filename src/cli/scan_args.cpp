#include "cli/scan_args.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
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

// "x=-0.01:0.01,rz=-1:1" in file units (angles in the file's unit) into offsets (rad, length unit).
PoseBox ParseCertifyBox(const std::string& text, double to_radians) {
  PoseBox box;
  std::array<bool, 6> seen{};
  const std::string example = "e.g. --box x=-0.01:0.01,y=-0.01:0.01,rz=-0.5:0.5";
  const std::vector<std::string> items = SplitList(text);
  if (items.empty()) throw InputError("--box: name at least one axis, " + example, "command line");
  for (const std::string& item : items) {
    const size_t eq = item.find('='), colon = item.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || colon == std::string::npos)
      throw InputError("--box " + item + ": write AXIS=LO:HI, " + example, "command line");
    const std::string name = item.substr(0, eq);
    const int axis = TaskCoordinateIndex(name);
    if (axis < 0)
      throw InputError("--box " + item + ": unknown axis '" + name + "'; valid axes: rx, ry, rz, x, y, z",
                       "command line");
    if (seen[static_cast<size_t>(axis)])
      throw InputError("--box: axis '" + name + "' given twice; name each axis once", "command line");
    seen[static_cast<size_t>(axis)] = true;
    double lo = 0, hi = 0;
    try {
      size_t used_lo = 0, used_hi = 0;
      const std::string lo_text = item.substr(eq + 1, colon - eq - 1), hi_text = item.substr(colon + 1);
      lo = std::stod(lo_text, &used_lo);
      hi = std::stod(hi_text, &used_hi);
      if (used_lo != lo_text.size() || used_hi != hi_text.size()) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw InputError("--box " + item + ": LO and HI must be numbers, " + example, "command line");
    }
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
      throw InputError("--box " + item + ": give LO < HI, both finite (offsets from the file's pose)", "command line");
    const double f = axis < 3 ? to_radians : 1.0;
    box[static_cast<size_t>(axis)] = Interval(lo * f, hi * f);
  }
  return box;
}

std::array<std::string, 2> CertifySliceAxes(const PoseBox& box) {
  std::array<std::string, 2> axes;
  int found = 0;
  for (int k : {3, 4, 5, 0, 1, 2})
    if (found < 2 && box[static_cast<size_t>(k)].hi > box[static_cast<size_t>(k)].lo)
      axes[static_cast<size_t>(found++)] = kTaskCoordinateNames[static_cast<size_t>(k)];
  if (found < 2) throw InputError("--plot needs a box with two axes (it draws a 2-D slice)", "command line");
  return axes;
}

}  // namespace ocmb::cli
