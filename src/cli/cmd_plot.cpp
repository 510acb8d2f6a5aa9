// ocmb plot FILE [--fail F]… [--scenario NAME]… [--coords rx,ry] [--kind velocity|force]
//           [--overlay | --capacity [wrench|rates|both]] [--rank-tol TOL] [--method fast|dense] -o OUT.svg
// The paper's Fig. 2: the task ellipse of the nominal and the faulted mechanism;
// --capacity: the slices of the available wrench set and the reachable task rates.
#include <iostream>

#include "cli/commands.hpp"
#include "cli/track_args.hpp"
#include "ocmb/analysis/analysis.hpp"
#include "ocmb/control/track.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/pictures/capacity_svg.hpp"
#include "ocmb/io/pictures/ellipse_svg.hpp"

namespace ocmb::cli {

namespace {

struct PlotArgs {
  std::string file, output, coords, kind = "velocity";
  std::vector<std::string> fails, scenarios;
  bool overlay = false;
  std::string capacity;  // "" (not asked), "auto" (what the file's limits give), wrench, rates, both
  AnalysisArgs analysis;
};

// The sets --capacity draws: those asked for, or (auto) those the file's limits
// and task give; with --coords outside the task, auto leaves the rates out and says so.
io::CapacityPlot CapacitySets(const io::LoadedMechanism& loaded, const std::string& asked,
                              const std::array<int, 2>& c) {
  io::CapacityPlot what;
  what.angle_unit = loaded.angle_unit;
  if (asked != "auto") {
    what.wrench = asked != "rates";
    what.rates = asked != "wrench";
    return what;
  }
  std::string left_out;
  what = io::CapacitySetsFor(loaded.mechanism, c, loaded.angle_unit, &left_out);
  if (!left_out.empty()) {
    if (what.wrench)
      std::cerr << "plot: note: --capacity draws the available wrench set only: " << left_out
                << "; choose two task rows with --coords for both, or say --capacity wrench\n";
    else
      what.rates = true;  // the rate set alone: it throws with what to do
  }
  if (!what.wrench && !what.rates)
    throw InputError("no set to draw: the available wrench set needs a force limit on every active joint and the "
                     "reachable task rates a velocity limit and a task; add 'limits: {force: …, velocity: …}' "
                     "(see the manual, docs/capacity.md)");
  return what;
}
}  // namespace

void RegisterPlot(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PlotArgs>();
  CLI::App* cmd = app.add_subcommand("plot", "SVG of the task ellipse, nominal vs faulted (the paper's Fig. 2)");
  cmd->add_option("FILE", args->file, "mechanism file (.yaml, .yml or .json); '-' reads standard input")
      ->required();
  AddFaultOptions(cmd, args->fails, args->scenarios);
  cmd->add_option("--coords", args->coords,
                  "the two task coordinates of the plane, e.g. rx,ry (default: the first two of the file's "
                  "task, else rx,ry)");
  cmd->add_option("--kind", args->kind, "velocity ellipse {S Jbar q : |q| = 1} or force ellipse "
                                        "{f : (S Jbar)^T f = tau, |tau| = 1}")
      ->check(CLI::IsMember({"velocity", "force"}));
  cmd->add_flag("--overlay", args->overlay, "one panel with both ellipses instead of side by side");
  cmd->add_option("--capacity", args->capacity,
                  "instead of the ellipse: the slices by the plane of --coords of the available wrench set (force "
                  "limits, load marked) and of the reachable task rates (velocity limits, task rows, required rates "
                  "marked); without a value, those the file's limits give")
      ->expected(0, 1)
      ->default_str("auto")
      ->check(CLI::IsMember({"auto", "wrench", "rates", "both"}));
  cmd->add_option("-o,--output", args->output, "write the SVG to this file (default: standard output)");
  AddAnalysisOptions(cmd, args->analysis);
  cmd->callback([args, &exit_code] {
    const io::LoadedMechanism loaded = io::LoadMechanismFile(args->file);
    PrintWarnings(loaded);
    const FaultSet faults = CommandLineFaults(loaded, args->scenarios, args->fails);
    std::array<int, 2> coordinates{0, 1};
    if (args->coords.empty()) {
      coordinates = PlotCoordinates(loaded, "plot");
    } else {
      try {
        coordinates = ParseCoordinatePair(args->coords);
      } catch (const InputError& e) {
        throw InputError("--coords " + args->coords + ": " + e.message(), "command line");
      }
    }
    EllipseKind kind = EllipseKind::kVelocity;
    StringToEllipseKind(args->kind, &kind);
    const Options options = args->analysis.ToOptions();
    const Analysis nominal = Analyze(loaded.mechanism, {}, options);
    const Analysis faulted = Analyze(loaded.mechanism, faults, options);
    if (const TaskRows rows = SelectTaskRows(nominal, {coordinates[0], coordinates[1]}); rows.rank < 2)
      std::cerr << "plot: warning: the rows " << kTaskCoordinateNames[coordinates[0]] << ", "
                << kTaskCoordinateNames[coordinates[1]] << " have rank " << rows.rank
                << " in the nominal mechanism, so every ellipse is " << (rows.rank == 1 ? "a segment" : "a point")
                << "; choose coordinates the mechanism moves in with --coords\n";
    Output out(args->output);
    if (!args->capacity.empty()) {
      try {
        const io::CapacityPlot what = CapacitySets(loaded, args->capacity, coordinates);
        io::WriteCapacitySvg(loaded.mechanism, faults, nominal, faulted, coordinates, what, out.stream());
      } catch (const InputError& e) {
        throw InputError("--capacity: " + e.message(), "command line");
      }
      out.Close();
      exit_code = kOk;
      return;
    }
    io::WriteEllipseSvg(nominal, faulted, coordinates, kind,
                        args->overlay ? io::EllipseLayout::kOverlay : io::EllipseLayout::kSideBySide, out.stream());
    out.Close();
    exit_code = kOk;
  });
}

}  // namespace ocmb::cli
