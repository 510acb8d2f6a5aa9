// ocmb scan FILE [--max-faults K] [--kinds stuck,torque,lost] [--granularity joint|axis]
//           [--only GLOBS] [--poses FILE | --workspace N] [--threads N] [--shard I/N]
//           [--format text|csv|json|yaml] [--rows] [-o OUT] [--plot OUT.svg] [--method fast|dense]
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/scan_args.hpp"
#include "ocmb/error.hpp"
#include "ocmb/faults/scan.hpp"
#include "ocmb/io/pictures/scan_svg.hpp"
#include "ocmb/io/report/report.hpp"
#include "ocmb/io/report/scan_report.hpp"
#include "ocmb/workspace/workspace_map.hpp"

namespace ocmb::cli {

namespace {

struct ScanArgs {
  std::string file, poses, shard = "0/1";
  std::string format = "text", output, plot;
  int workspace = 0;
  bool rows = false;
  ScanSetArgs set;
};

ScanOptions ScanCommandOptions(const ScanArgs& a) {
  ScanOptions o = ToScanOptions(a.set);
  ParseShard(a.shard, o.shard_index, o.shard_count);
  RequireValid(o, "command line");
  return o;
}

}  // namespace

void RegisterScan(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ScanArgs>();
  CLI::App* cmd = app.add_subcommand("scan", "Every combination of up to K faults: fault-tolerance order, minimal "
                                             "failing sets, worst-case manipulability");
  cmd->add_option("FILE", a->file, "mechanism file; '-' reads standard input")->required();
  cmd->add_option("--poses", a->poses, "YAML/JSON list of poses {position, rpy} to scan at (hexapods)");
  cmd->add_option("--workspace", a->workspace, "scan at N poses sampled within the struts' stroke (hexapods)")
      ->check(CLI::Range(1, kMaxWorkspacePoses));
  cmd->add_option("--shard", a->shard, "I/N: this run takes every N-th set from the I-th; combine with 'ocmb merge'");
  cmd->add_option("--format", a->format, "report format; with --rows: csv (default) or json (JSON Lines)")
      ->check(CLI::IsMember({"text", "csv", "json", "yaml"}));
  cmd->add_flag("--rows", a->rows, "stream one row per fault set instead of the summary (CSV, or JSON Lines with --format json)");
  cmd->add_option("-o,--output", a->output, "write to this file instead of standard output");
  cmd->add_option("--plot", a->plot, "also draw the tolerated fraction and worst manipulability per k (SVG)");
  AddScanSetOptions(cmd, a->set);
  cmd->callback([a, &exit_code] {
    const io::LoadedMechanism loaded = io::LoadMechanismFile(a->file);
    PrintWarnings(loaded);
    InterruptGuard interrupt;
    ScanOptions options = ScanCommandOptions(*a);
    options.interrupt = interrupt.flag();
    if ((!a->poses.empty() || a->workspace > 0) && !loaded.hexapod_spec)
      throw InputError("--poses and --workspace need a hexapod file (the platform is rebuilt at each pose)", "command line");
    if (!a->poses.empty() && a->workspace > 0)
      throw InputError("give --poses or --workspace, not both", "command line");
    Output out(a->output);
    Progress progress("sets");
    std::vector<std::string> universe;
    for (const Fault& f : FaultUniverse(loaded.mechanism, options)) universe.push_back(FaultName(loaded.mechanism, f));
    RowSink rows;
    if (a->rows) {
      if (a->format != "csv" && a->format != "json" && a->format != "text")
        throw InputError("--rows writes CSV (--format csv, the default) or JSON Lines (--format json), not " + a->format,
                         "command line");
      const bool load = loaded.mechanism.load.has_value(), rates = loaded.mechanism.task_rates.size() > 0;
      if (a->format == "json") {  // JSON Lines: one object per set
        rows = [&, load, rates](const SetResult& r) { io::WriteRowJson(r, universe, load, rates, out.stream()); };
      } else {
        io::WriteRowHeader(out.stream());
        rows = [&, load, rates](const SetResult& r) { io::WriteRow(r, universe, load, rates, out.stream()); };
      }
    }
    std::vector<Pose> poses;
    if (!a->poses.empty()) poses = io::LoadPoses(a->poses, loaded.angle_unit);
    if (a->workspace > 0) poses = SampleWorkspace(*loaded.hexapod_spec, a->workspace);
    const PoseScans scans = ScanPoses(loaded.mechanism, loaded.hexapod_spec ? &*loaded.hexapod_spec : nullptr, poses,
                                      options, rows, std::ref(progress));
    if (scans.partial) {
      std::cerr << "ocmb scan: interrupted: writing the sets analysed so far, marked partial\n";
      poses.resize(scans.per_pose.size());
    }
    const io::ReportUnits units{loaded.mechanism.length_unit, loaded.angle_unit, loaded.mechanism.force_unit};
    nlohmann::ordered_json report = io::ScanReportTree(scans.at_pose, options, units, poses, scans.per_pose);
    if (scans.partial) report["partial"] = true;  // also when only poses were left out
    if (!a->rows) {
      if (a->format == "json") out.stream() << report.dump(2) << "\n";
      else if (a->format == "yaml") io::WriteYaml(report, out.stream());
      else if (a->format == "csv") io::WriteScanCsv(report, out.stream());
      else io::WriteScanText(report, out.stream());
    }
    out.Close();
    if (!a->plot.empty()) {
      Output svg(a->plot);
      io::WriteScanSvg(scans.at_pose, options, svg.stream());
      svg.Close();
    }
    exit_code = scans.partial ? kInterrupted : kOk;
  });
}

}  // namespace ocmb::cli
