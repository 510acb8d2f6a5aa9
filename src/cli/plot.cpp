// ocmb plot FILE [--fail F]… [--scenario NAME]… [--coords rx,ry] [--kind velocity|force]
//           [--overlay | --capacity] [--rank-tol TOL] [--method fast|dense] -o OUT.svg
// The paper's Fig. 2: the task ellipse of the nominal and the faulted mechanism.
#include <iostream>

#include "common.hpp"
#include "track_args.hpp"
#include "ocmb/analysis.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/svg.hpp"
#include "ocmb/track.hpp"

namespace ocmb::cli {

namespace {

struct PlotArgs {
  std::string file, output, coords, kind = "velocity";
  std::vector<std::string> fails, scenarios;
  bool overlay = false, capacity = false;
  AnalysisArgs analysis;
};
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
  cmd->add_flag("--capacity", args->capacity, "instead of the ellipse: the slice of the available wrench set by the "
                                              "plane of --coords, within the file's force limits, load marked");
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
    if (args->capacity) {
      try {
        io::WriteCapacitySvg(loaded.mechanism, faults, nominal, faulted, coordinates, out.stream());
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
