// ocmb track FILE [--fail F]… [--scenario NAME]… [--coords rx,ry]
//            [--spiral turns=…,amplitude=…,samples=…] [--format text|csv|json] [-o OUT] [--svg OUT.svg]
//            [--rank-tol TOL] [--method fast|dense]
// The paper's Fig. 3: a spiral tracked nominal, faulted uncorrected and faulted corrected.
#include <cmath>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/track_args.hpp"
#include "ocmb/control/track.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/pictures/track_svg.hpp"
#include "ocmb/io/report/track_report.hpp"

namespace ocmb::cli {

namespace {

// A case whose struts leave their stroke: the simulation goes on (it is
// kinematic), the real platform would not.
void WarnAboutStroke(const Tracking& r) {
  double worst = 0;
  for (const TrackCase& c : r.cases) {
    if (!(c.stroke_use > 1)) continue;  // NaN: no strokes in the file
    worst = std::max(worst, c.stroke_use);
    std::cerr << "track: warning: the " << ToString(c.kind) << " case uses " << std::lround(100 * c.stroke_use)
              << " % of a strut's stroke, beyond its limit\n";
  }
  if (worst > 0) {
    std::ostringstream amplitude;
    amplitude.precision(2);
    amplitude << r.spiral.amplitude / worst;
    std::cerr << "  a smaller spiral stays within it, e.g. --spiral amplitude=" << amplitude.str()
              << " (this one: " << r.spiral.amplitude << "; the default keeps every strut within half its stroke)\n";
  }
}

struct TrackArgs {
  std::string file, output, svg, coords, spiral, format = "text";
  std::vector<std::string> fails, scenarios;
  AnalysisArgs analysis;
};
}  // namespace

void RegisterTrack(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TrackArgs>();
  CLI::App* cmd = app.add_subcommand(
      "track", "Simulate tracking a spiral: nominal, faulted uncorrected, faulted corrected (the paper's Fig. 3; "
               "hexapods)");
  cmd->add_option("FILE", args->file, "mechanism file (.yaml, .yml or .json) with a 'hexapod' section; '-' reads "
                                      "standard input")
      ->required();
  AddFaultOptions(cmd, args->fails, args->scenarios);
  cmd->add_option("--coords", args->coords,
                  "the two task coordinates of the spiral, e.g. rx,ry (default: the file's task when it "
                  "requires exactly two, else rx,ry)");
  cmd->add_option("--spiral", args->spiral,
                  "turns=N,amplitude=A,samples=S (defaults: 3 turns, 200 steps, amplitude 0 = the largest that "
                  "keeps every strut within half its stroke, to first order); amplitude in rad or the file's "
                  "length unit");
  cmd->add_option("--format", args->format, "report format")->check(CLI::IsMember({"text", "csv", "json"}));
  cmd->add_option("-o,--output", args->output, "write the report to this file instead of standard output");
  cmd->add_option("--svg", args->svg, "also write the three traced paths vs the desired spiral as SVG");
  AddAnalysisOptions(cmd, args->analysis);
  cmd->callback([args, &exit_code] {
    const io::LoadedMechanism loaded = io::LoadMechanismFile(args->file);
    PrintWarnings(loaded);
    const FaultSet faults = CommandLineFaults(loaded, args->scenarios, args->fails);
    TrackOptions options;
    options.coordinates = DefaultCoordinatePair(loaded.mechanism);
    options.analysis = args->analysis.ToOptions();
    try {
      if (!args->coords.empty()) options.coordinates = ParseCoordinatePair(args->coords);
    } catch (const InputError& e) {
      throw InputError("--coords " + args->coords + ": " + e.message(), "command line");
    }
    try {
      options.spiral = ParseSpiral(args->spiral, options.spiral);
    } catch (const InputError& e) {
      throw InputError("--spiral " + args->spiral + ": " + e.message(), "command line");
    }
    Tracking result;
    try {
      result = Track(loaded.mechanism, faults, options);
    } catch (const InputError& e) {
      throw InputError(e.message(), e.file().empty() ? args->file : e.file(), e.line(), e.column());
    }
    WarnAboutStroke(result);
    Output out(args->output);
    if (args->format == "json") io::WriteTrackJson(result, loaded.mechanism, out.stream());
    else if (args->format == "csv") io::WriteTrackCsv(result, out.stream());
    else io::WriteTrackText(result, loaded.mechanism, out.stream());
    out.Close();
    if (!args->svg.empty()) {
      Output svg(args->svg);
      io::WriteTrackSvg(result, loaded.mechanism, svg.stream());
      svg.Close();
    }
    exit_code = kOk;
  });
}

}  // namespace ocmb::cli
