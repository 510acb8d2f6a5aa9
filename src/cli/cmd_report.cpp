// ocmb report FILE [--fail F]… [--scenario NAME]… [scan options] [--coords rx,ry]
//             [--map-axes x,y] [--map-grid N] -o report.html
// One self-contained HTML page: the verdict, the tables, the drawing, the
// ellipses, the capacity sets when the file gives limits, the scan, the
// reliability when it gives failure rates, and a map (docs/report.md).
#include <sstream>

#include "cli/commands.hpp"
#include "cli/scan_args.hpp"
#include "cli/track_args.hpp"
#include "ocmb/control/track.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/pictures/capacity_svg.hpp"
#include "ocmb/io/pictures/certify_svg.hpp"
#include "ocmb/io/pictures/ellipse_svg.hpp"
#include "ocmb/io/pictures/map_svg.hpp"
#include "ocmb/io/pictures/mechanism_svg.hpp"
#include "ocmb/io/pictures/reliability_svg.hpp"
#include "ocmb/io/pictures/scan_svg.hpp"
#include "ocmb/io/report/certify_report.hpp"
#include "ocmb/io/report/html_report.hpp"
#include "ocmb/io/report/map_report.hpp"
#include "ocmb/io/report/reliability_report.hpp"
#include "ocmb/io/report/report.hpp"
#include "ocmb/units.hpp"

namespace ocmb::cli {

namespace {

constexpr int kReportCurveSteps = 50;  // the R(t) picture's times

struct ReportArgs {
  std::string file, output, coords, map_axes = "x,y", certify_box;
  std::vector<std::string> fails, scenarios;
  int map_grid = 15;
  ScanSetArgs set;
};

template <typename Write>
std::string ToString(Write write) {
  std::ostringstream s;
  write(s);
  return s.str();
}

}  // namespace

void RegisterReport(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report", "One self-contained HTML page: verdict, tables, the mechanism, the "
                                               "ellipses, the fault scan and a workspace map");
  cmd->add_option("FILE", a->file, "mechanism file (.yaml, .yml or .json); '-' reads standard input")->required();
  AddFaultOptions(cmd, a->fails, a->scenarios);
  cmd->add_option("--coords", a->coords, "the ellipses' two task coordinates, e.g. rx,ry (default: as ocmb plot)");
  cmd->add_option("--map-axes", a->map_axes, "the map's slice, as ocmb map --axes (hexapods; default x,y)");
  cmd->add_option("--map-grid", a->map_grid, "the map's poses per axis (default 15)")->check(CLI::Range(2, 401));
  cmd->add_option("--certify-box", a->certify_box, "also certify this box of poses, as ocmb certify --box (hexapods), "
                                                   "and show its slice");
  cmd->add_option("-o,--output", a->output, "write the HTML to this file (default: standard output)");
  AddScanSetOptions(cmd, a->set);
  cmd->callback([a, &exit_code] {
    const io::LoadedMechanism loaded = io::LoadMechanismFile(a->file);
    PrintWarnings(loaded);
    const FaultSet faults = CommandLineFaults(loaded, a->scenarios, a->fails);
    std::array<int, 2> coordinates = PlotCoordinates(loaded, "report");
    if (!a->coords.empty()) {
      try {
        coordinates = ParseCoordinatePair(a->coords);
      } catch (const InputError& e) {
        throw InputError("--coords " + a->coords + ": " + e.message(), "command line");
      }
    }
    const ScanOptions scan_options = ToScanOptions(a->set);
    const Analysis nominal = Analyze(loaded.mechanism, {}, scan_options.analysis);
    const Analysis faulted = Analyze(loaded.mechanism, faults, scan_options.analysis);
    io::HtmlReport r;
    r.analysis = io::ReportTree(faulted);
    r.headline = io::VerdictHeadline(faulted.verdict.status);
    r.text_report = ToString([&](std::ostream& s) { io::WriteTextReport(faulted, s); });
    r.drawing_svg = ToString([&](std::ostream& s) { io::WriteMechanismSvg(loaded.mechanism, faults, s); });
    r.ellipse_svg = ToString([&](std::ostream& s) {
      io::WriteEllipseSvg(nominal, faulted, coordinates, EllipseKind::kVelocity, io::EllipseLayout::kSideBySide, s);
    });
    std::string left_out;
    const io::CapacityPlot sets = io::CapacitySetsFor(loaded.mechanism, coordinates, loaded.angle_unit, &left_out);
    if (sets.wrench || sets.rates) {
      r.capacity_svg = ToString([&](std::ostream& s) {
        io::WriteCapacitySvg(loaded.mechanism, faults, nominal, faulted, coordinates, sets, s);
      });
      if (!left_out.empty()) r.capacity_note = "No rate set: " + left_out + " (see --coords).";
    }
    const io::ReportUnits units{loaded.mechanism.length_unit, loaded.angle_unit, loaded.mechanism.force_unit};
    Progress progress("sets");
    const FaultScan scan = Scan(loaded.mechanism, scan_options, nullptr, std::ref(progress));
    r.scan = io::ScanReportTree(scan, scan_options, units, {}, {});
    r.scan_text = ToString([&](std::ostream& s) { io::WriteScanText(r.scan, s); });
    r.scan_svg = ToString([&](std::ostream& s) { io::WriteScanSvg(scan, scan_options, s); });
    if (loaded.reliability) {  // docs/reliability.md: K = 3 and the curve, the scan's kinds and globs
      ReliabilityOptions o;
      o.scan = scan_options;
      o.time_steps = kReportCurveSteps;
      const Reliability reliability = AnalyzeReliability(loaded.mechanism, *loaded.reliability, o);
      r.reliability = io::ReliabilityReportTree(reliability, o);
      r.reliability_text = ToString([&](std::ostream& s) { io::WriteReliabilityText(r.reliability, s); });
      r.reliability_svg = ToString([&](std::ostream& s) { io::WriteReliabilitySvg(reliability, s); });
    }
    if (!loaded.hexapod_spec) {
      r.map_note = "No map: the platform is rebuilt at each pose of a slice, which needs a hexapod file.";
    } else if (LargestStroke(*loaded.hexapod_spec) <= 0) {
      r.map_note = "No map: the struts have no stroke to bound the slice (add 'stroke' to the hexapod).";
    } else {
      MapOptions m;
      m.axes = ParseSliceAxes("--map-axes", a->map_axes);
      m.grid = a->map_grid;
      m.scan = scan_options;
      for (int k = 0; k < 2; ++k) m.span[k] = DefaultMapSpan(*loaded.hexapod_spec, loaded.pose, m.axes[k]);
      Progress poses("poses");
      try {
        const WorkspaceMap map = MapWorkspace(loaded.mechanism, *loaded.hexapod_spec, loaded.pose, m,
                                              [&](int done, int total) { poses(done, total); });
        r.map_svg = ToString([&](std::ostream& s) { io::WriteMapSvg(map, loaded.mechanism.name, units, "auto", s); });
      } catch (const InputError& e) {
        throw InputError(e.message(), "command line");
      }
    }
    if (!a->certify_box.empty()) {  // docs/certify.md, with the scan's options
      if (!loaded.hexapod_spec)
        throw InputError("--certify-box needs a hexapod file: the platform is rebuilt at each pose", "command line");
      CertifyOptions c;
      c.box = ParseCertifyBox(a->certify_box, RadiansPer(loaded.angle_unit));
      c.scan = scan_options;
      std::string error;
      if (!c.IsValid(&error)) throw InputError(error, "command line");
      try {
        const Certification certification = Certify(loaded.mechanism, *loaded.hexapod_spec, loaded.pose, c);
        const nlohmann::ordered_json tree = io::CertifyReportTree(certification, loaded.mechanism.name, units);
        r.certify_text = ToString([&](std::ostream& s) { io::WriteCertifyText(tree, s); });
        r.certify_svg = ToString([&](std::ostream& s) {
          io::WriteCertifySvg(certification, loaded.mechanism.name, units, CertifySliceAxes(c.box), s);
        });
      } catch (const InputError& e) {
        throw InputError(e.message(), "command line");
      }
    }
    Output out(a->output);
    io::WriteHtmlReport(r, out.stream());
    out.Close();
    exit_code = kOk;
  });
}

}  // namespace ocmb::cli
