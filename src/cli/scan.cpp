// ocmb scan FILE [--max-faults K] [--kinds stuck,torque,lost] [--granularity joint|axis]
//           [--only GLOBS] [--poses FILE | --workspace N] [--threads N] [--shard I/N]
//           [--format text|csv|json|yaml] [--rows] [-o OUT] [--plot OUT.svg] [--method fast|dense]
#include <unistd.h>

#include <iostream>
#include <thread>

#include "common.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/report.hpp"
#include "ocmb/io/scan_report.hpp"
#include "ocmb/scan.hpp"

namespace ocmb::cli {

namespace {

struct ScanArgs {
  std::string file, kinds = "stuck,torque,lost", granularity = "joint", only, poses, shard = "0/1";
  std::string format = "text", output, plot;
  int max_faults = 2, threads = 0, workspace = 0;
  bool rows = false;
  AnalysisArgs analysis;
};

ScanOptions Options(const ScanArgs& a) {
  ScanOptions o;
  o.max_faults = a.max_faults;
  SelectKinds(o, SplitList(a.kinds), "--kinds", "command line");
  o.granularity = a.granularity == "axis" ? Granularity::kAxis : Granularity::kJoint;
  o.only = SplitList(a.only);
  o.threads = a.threads > 0 ? a.threads : std::max(1u, std::thread::hardware_concurrency());
  int index = -1, count = -1;
  char extra = 0;
  if (std::sscanf(a.shard.c_str(), "%d/%d%c", &index, &count, &extra) != 2 || count < 1 || index < 0 || index >= count)
    throw InputError("--shard '" + a.shard + "': write I/N with 0 ≤ I < N, e.g. --shard 0/4", "command line");
  o.shard_index = index;
  o.shard_count = count;
  o.analysis = a.analysis.ToOptions();
  return o;
}

class Progress {
 public:
  Progress() : enabled_(isatty(2) != 0) {}
  void operator()(std::uint64_t done, std::uint64_t total) {
    if (!enabled_ || total == 0) return;
    const int width = 30, filled = static_cast<int>(width * done / total);
    std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << done << "/"
              << total << " sets" << std::flush;
    if (done >= total) std::cerr << "\n";
  }

 private:
  bool enabled_;
};

}  // namespace

void RegisterScan(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ScanArgs>();
  CLI::App* cmd = app.add_subcommand("scan", "Every combination of up to K faults: fault-tolerance order, minimal "
                                             "failing sets, worst-case manipulability");
  cmd->add_option("FILE", a->file, "mechanism file; '-' reads standard input")->required();
  cmd->add_option("--max-faults", a->max_faults, "largest fault set size K (default 2)")->check(CLI::Range(1, 8));
  cmd->add_option("--kinds", a->kinds, "fault kinds in the universe, comma-separated (default stuck,torque,lost)");
  cmd->add_option("--granularity", a->granularity, "joint: a stuck joint locks all its axes; axis: each axis alone")
      ->check(CLI::IsMember({"joint", "axis"}));
  cmd->add_option("--only", a->only, "comma-separated globs on fault names, e.g. '*-actuator'");
  cmd->add_option("--poses", a->poses, "YAML/JSON list of poses {position, rpy} to scan at (hexapods)");
  cmd->add_option("--workspace", a->workspace, "scan at N poses sampled within the struts' stroke (hexapods)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--threads", a->threads, "worker threads (default: all cores); output does not depend on it")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--shard", a->shard, "I/N: this run takes every N-th set from the I-th; combine with 'ocmb merge'");
  cmd->add_option("--format", a->format, "report format; with --rows: csv (default) or json (JSON Lines)")
      ->check(CLI::IsMember({"text", "csv", "json", "yaml"}));
  cmd->add_flag("--rows", a->rows, "stream one row per fault set instead of the summary (CSV, or JSON Lines with --format json)");
  cmd->add_option("-o,--output", a->output, "write to this file instead of standard output");
  cmd->add_option("--plot", a->plot, "also draw the tolerated fraction and worst manipulability per k (SVG)");
  AddAnalysisOptions(cmd, a->analysis);
  cmd->callback([a, &exit_code] {
    const io::LoadedMechanism loaded = io::LoadMechanismFile(a->file);
    PrintWarnings(loaded);
    const ScanOptions options = Options(*a);
    if ((!a->poses.empty() || a->workspace > 0) && !loaded.hexapod_spec)
      throw InputError("--poses and --workspace need a hexapod file (the platform is rebuilt at each pose)", "command line");
    if (!a->poses.empty() && a->workspace > 0)
      throw InputError("give --poses or --workspace, not both", "command line");
    Output out(a->output);
    Progress progress;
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
    const ScanSummary at_pose = Scan(loaded.mechanism, options, rows, std::ref(progress));
    std::vector<Pose> poses;
    if (!a->poses.empty()) poses = io::LoadPoses(a->poses, loaded.angle_unit);
    if (a->workspace > 0) poses = SampleWorkspace(*loaded.hexapod_spec, a->workspace);
    std::vector<ScanSummary> per_pose;
    for (const Pose& p : poses)
      per_pose.push_back(Scan(RebuildHexapod(loaded.mechanism, *loaded.hexapod_spec, p), options, nullptr,
                              std::ref(progress)));
    const io::ReportUnits units{loaded.mechanism.length_unit, loaded.angle_unit, loaded.mechanism.force_unit};
    const nlohmann::ordered_json report = io::ScanReportTree(at_pose, options, units, poses, per_pose);
    if (!a->rows) {
      if (a->format == "json") out.stream() << report.dump(2) << "\n";
      else if (a->format == "yaml") io::WriteYaml(report, out.stream());
      else if (a->format == "csv") io::WriteScanCsv(report, out.stream());
      else io::WriteScanText(report, out.stream());
    }
    out.Close();
    if (!a->plot.empty()) {
      Output svg(a->plot);
      io::WriteScanSvg(report, svg.stream());
      svg.Close();
    }
    exit_code = kOk;
  });
}

}  // namespace ocmb::cli
