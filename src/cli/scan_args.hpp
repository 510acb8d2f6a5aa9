#pragma once
// The scan options that `ocmb scan`, `ocmb map` and `ocmb report` share, and
// the progress bar of long runs (on stderr, only when it is a terminal).
#include <CLI/CLI.hpp>

#include <array>
#include <cstdint>
#include <string>

#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "ocmb/faults/scan.hpp"
#include "ocmb/workspace/certify.hpp"

namespace ocmb::cli {

struct ScanSetArgs {
  std::string kinds = "stuck,torque,lost", granularity = "joint", only;
  int max_faults = ScanOptions{}.max_faults, threads = 0;
  AnalysisArgs analysis;
};
/// --max-faults, --kinds, --granularity, --only, --threads, --rank-tol, --method.
void AddScanSetOptions(CLI::App* cmd, ScanSetArgs& args);
/// Throws InputError for an unknown kind. threads 0: every core.
ScanOptions ToScanOptions(const ScanSetArgs& args);

/// The two slice axes of a map, from "x,y" (names of kTaskCoordinateNames).
/// Throws InputError "OPTION TEXT: unknown axis …" at the command line.
std::array<int, 2> ParseSliceAxes(const std::string& option, const std::string& text);

/// `--box x=-0.01:0.01,rz=-1:1` (certify, report --certify-box): offsets in file
/// units (angles in the file's unit) into the core's (rad, length unit).
/// Throws InputError at the command line for a bad item.
PoseBox ParseCertifyBox(const std::string& text, double to_radians);
/// The slice of a certify picture: the box's first two named axes, x y z before rx ry rz.
std::array<std::string, 2> CertifySliceAxes(const PoseBox& box);

/// "\r[#####     ] 12/40 UNIT" on a terminal; nothing otherwise.

}  // namespace ocmb::cli
