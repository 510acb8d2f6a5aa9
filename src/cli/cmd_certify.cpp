// ocmb certify FILE --box x=lo:hi,… [scan options] [--resolution R] [--time-limit S]
// [--format text|json] [-o OUT] [--plot OUT.svg --axes x,y] [--require-certified]
// A proof over a box of poses that every set of up to K faults is tolerated
// (docs/certify.md).
#include <cmath>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/scan_args.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/pictures/certify_svg.hpp"
#include "ocmb/io/report/certify_report.hpp"
#include "ocmb/units.hpp"

namespace ocmb::cli {

namespace {

struct CertifyArgs {
  std::string file, box, output, format = "text", plot, axes;
  double resolution = CertifyOptions{}.resolution, time_limit = 0;
  bool require_certified = false;
  ScanSetArgs set;
};

}  // namespace

void RegisterCertify(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<CertifyArgs>();
  CLI::App* cmd = app.add_subcommand("certify", "Prove over a box of hexapod poses that every set of up to K faults "
                                                "is tolerated: boxes certified, failing (with a witness) or undecided");
  cmd->add_option("FILE", a->file, "hexapod mechanism file; '-' reads standard input")->required();
  cmd->add_option("--box", a->box, "offsets from the file's pose, AXIS=LO:HI comma-separated (x y z in the file's "
                                   "length unit, rx ry rz in its angle unit); unnamed axes stay at the file's pose")
      ->required();
  cmd->add_option("--resolution", a->resolution, "leave a box undecided when none of its sides is wider than this "
                                                 "share of the box's (default 1/16)");
  cmd->add_option("--time-limit", a->time_limit, "stop after this many seconds with what is decided (the rest "
                                                 "undecided: 'time limit'); 0: no limit (default)");
  cmd->add_option("--format", a->format, "text (default) or json (every box, its bounds and status; the witnesses)")
      ->check(CLI::IsMember({"text", "json"}));
  cmd->add_option("-o,--output", a->output, "write to this file instead of standard output");
  cmd->add_option("--plot", a->plot, "also draw a 2-D slice of the boxes by status to this SVG file");
  cmd->add_option("--axes", a->axes, "the slice's two axes for --plot, two of the box's (default: its first two)");
  cmd->add_flag("--require-certified", a->require_certified, "exit 1 unless the whole box is certified");
  AddScanSetOptions(cmd, a->set);
  cmd->callback([a, &exit_code] {
    const io::LoadedMechanism loaded = io::LoadMechanismFile(a->file);
    PrintWarnings(loaded);
    if (!loaded.hexapod_spec)
      throw InputError("certify needs a hexapod file: the platform is rebuilt at each pose of the box",
                       "command line");
    CertifyOptions options;
    options.box = ParseCertifyBox(a->box, RadiansPer(loaded.angle_unit));
    options.scan = ToScanOptions(a->set);
    options.resolution = a->resolution;
    options.time_limit = a->time_limit;
    std::string error;
    if (!options.IsValid(&error)) throw InputError(error, "command line");
    std::array<std::string, 2> axes;
    if (!a->plot.empty()) {
      if (a->axes.empty()) {
        axes = CertifySliceAxes(options.box);
      } else {
        const std::array<int, 2> ids = ParseSliceAxes("--axes", a->axes);
        if (ids[0] == ids[1]) throw InputError("--axes: the two axes must differ", "command line");
        for (int k = 0; k < 2; ++k) axes[static_cast<size_t>(k)] = kTaskCoordinateNames[static_cast<size_t>(ids[k])];
      }
    }
    Progress progress("‰ of the box decided");
    Certification c;
    try {
      c = Certify(loaded.mechanism, *loaded.hexapod_spec, loaded.pose, options,
                  [&](std::uint64_t done, std::uint64_t total) { progress(done / 1000, total / 1000); });
    } catch (const InputError& e) {
      throw InputError(e.message(), "command line");
    }
    const io::ReportUnits units{loaded.mechanism.length_unit, loaded.angle_unit, loaded.mechanism.force_unit};
    const nlohmann::ordered_json report = io::CertifyReportTree(c, loaded.mechanism.name, units);
    if (!a->plot.empty()) {
      Output picture(a->plot);
      try {
        io::WriteCertifySvg(c, loaded.mechanism.name, units, axes, picture.stream());
      } catch (const InputError& e) {
        throw InputError(e.message(), "command line");
      }
      picture.Close();
    }
    Output out(a->output);
    if (a->format == "json") out.stream() << report.dump(2) << "\n";
    else io::WriteCertifyText(report, out.stream());
    out.Close();
    exit_code = a->require_certified && c.certified < 1 - 1e-12 ? kCheckFailed : kOk;
  });
}

}  // namespace ocmb::cli
