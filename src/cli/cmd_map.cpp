// ocmb map FILE --axes x,y [--span D] [--grid N] [scan options] [--format svg|json] -o OUT
// A 2-D slice through the file's pose as a heat map of the per-pose fault
// tolerance (docs/map.md).
#include <cmath>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/scan_args.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/pictures/map_svg.hpp"
#include "ocmb/io/report/map_report.hpp"
#include "ocmb/units.hpp"

namespace ocmb::cli {

namespace {

struct MapArgs {
  std::string file, output, axes = "x,y", format = "svg", figure = "auto";
  std::vector<double> span;
  int grid = 21;
  ScanSetArgs set;
};

}  // namespace

void RegisterMap(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<MapArgs>();
  CLI::App* cmd = app.add_subcommand("map", "Heat map of the fault-tolerance order (or, with limits and a load, the "
                                            "worst utilization) over a 2-D slice of a hexapod's workspace");
  cmd->add_option("FILE", a->file, "hexapod mechanism file; '-' reads standard input")->required();
  cmd->add_option("--axes", a->axes, "the slice's two pose coordinates: x, y, z (position) or rx, ry, rz (roll, "
                                     "pitch, yaw), e.g. x,y (default) or rx,ry");
  cmd->add_option("--span", a->span, "± half-width around the file's pose, in the file's length (angle) unit; one "
                                     "value or one per axis (default: 1.25 × the offset along the axis alone "
                                     "that takes a strut out of its stroke)")
      ->expected(1, 2)
      ->delimiter(',');
  cmd->add_option("--grid", a->grid, "poses per axis (default 21: the file's pose at the centre)");
  cmd->add_option("--format", a->format, "svg (the heat map, default) or json (every cell's pose and figures)")
      ->check(CLI::IsMember({"svg", "json"}));
  cmd->add_option("--figure", a->figure,
                  "what the heat map shows: order, load or rate (the worst utilization), or auto (default: the "
                  "order when a cell loses its task, else the load's, else the rates' when the file gives them); a "
                  "cell not tolerated is drawn failing whatever the figure")
      ->check(CLI::IsMember({"auto", "order", "load", "rate"}));
  cmd->add_option("-o,--output", a->output, "write to this file instead of standard output");
  AddScanSetOptions(cmd, a->set);
  cmd->callback([a, &exit_code] {
    const std::array<int, 2> axes = ParseSliceAxes("--axes", a->axes);
    const io::LoadedMechanism loaded = io::LoadMechanismFile(a->file);
    PrintWarnings(loaded);
    if (!loaded.hexapod_spec)
      throw InputError("map needs a hexapod file: the platform is rebuilt at each pose of the slice", "command line");
    MapOptions options;
    options.axes = axes;
    options.grid = a->grid;
    options.scan = ToScanOptions(a->set);
    const double to_radians = RadiansPer(loaded.angle_unit);
    for (int k = 0; k < 2; ++k) {
      const double per_unit = axes[k] < 3 ? to_radians : 1.0;
      if (a->span.empty()) {
        try {
          options.span[k] = DefaultMapSpan(*loaded.hexapod_spec, loaded.pose, axes[k]);
        } catch (const InputError& e) {
          throw InputError(e.message(), "command line");
        }
      } else {
        options.span[k] = a->span[a->span.size() == 2 ? k : 0] * per_unit;
      }
    }
    if (FaultUniverse(loaded.mechanism, options.scan).empty())
      throw InputError("the fault universe is empty: no fault matches --kinds and --only", "command line");
    Progress progress("poses");
    WorkspaceMap map;
    try {
      map = MapWorkspace(loaded.mechanism, *loaded.hexapod_spec, loaded.pose, options,
                         [&](int done, int total) { progress(done, total); });
    } catch (const InputError& e) {
      throw InputError(e.message(), "command line");
    }
    const io::ReportUnits units{loaded.mechanism.length_unit, loaded.angle_unit, loaded.mechanism.force_unit};
    try {
      io::MapFigure(map, a->figure);  // a figure the file cannot give: before any output
    } catch (const InputError& e) {
      throw InputError(e.message(), "command line");
    }
    Output out(a->output);
    if (a->format == "json") out.stream() << io::MapReportTree(map, loaded.mechanism.name, units, a->figure).dump(2) << "\n";
    else io::WriteMapSvg(map, loaded.mechanism.name, units, a->figure, out.stream());
    out.Close();
    exit_code = kOk;
  });
}

}  // namespace ocmb::cli
