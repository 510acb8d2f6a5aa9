// ocmb reliability FILE [--mission-time H] [--max-faults K|all] [--kinds …] [--only …]
//                  [--time-steps N] [--threads N] [--shard I/N] [--method fast|dense] [--rank-tol X]
//                  [--format text|json|yaml|csv|open-psa] [-o OUT] [--plot OUT.svg]   (docs/reliability.md)
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "ocmb/error.hpp"
#include "ocmb/faults/reliability.hpp"
#include "ocmb/io/pictures/reliability_svg.hpp"
#include "ocmb/io/report/reliability_report.hpp"
#include "ocmb/io/report/report.hpp"

namespace ocmb::cli {

namespace {

constexpr int kPlotSteps = 50;  // the curve --plot draws when --time-steps is not given

struct ReliabilityArgs {
  std::string file, max_faults = "3", kinds = "stuck,torque,lost", only, format = "text", output, plot, shard = "0/1";
  double mission_time = 0;
  int time_steps = 0, threads = 0;
  AnalysisArgs analysis;
};

ReliabilityOptions ToOptions(const ReliabilityArgs& a) {
  ReliabilityOptions o;
  SelectKinds(o.scan, SplitList(a.kinds), "--kinds", "command line");
  o.scan.only = SplitList(a.only);
  o.scan.threads = a.threads;
  o.scan.analysis = a.analysis.ToOptions();
  if (a.max_faults == "all") {
    o.max_faults = kAllFaults;
  } else {
    try {
      size_t used = 0;
      o.max_faults = std::stoi(a.max_faults, &used);
      if (used != a.max_faults.size()) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw InputError("--max-faults '" + a.max_faults + "': give a number of failed components K ≥ 0, or 'all'",
                       "command line");
    }
  }
  ParseShard(a.shard, o.shard_index, o.shard_count);
  o.mission_time = a.mission_time;
  o.time_steps = a.time_steps;
  RequireValid(o, "command line");
  return o;
}

}  // namespace

void RegisterReliability(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ReliabilityArgs>();
  CLI::App* cmd = app.add_subcommand("reliability", "The probability that the mission is lost, its bounds, minimal "
                                                    "failing sets, importance, FMEA, a fault tree (Open-PSA)");
  cmd->add_option("FILE", a->file, "mechanism file with 'reliability'; '-' reads standard input")->required();
  cmd->add_option("--mission-time", a->mission_time, "hours (default: the file's reliability.mission_time)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-faults", a->max_faults, "states with at most K failed components, or 'all' (default 3)");
  cmd->add_option("--kinds", a->kinds, "fault kinds that can occur, comma-separated (default stuck,torque,lost)");
  cmd->add_option("--only", a->only, "comma-separated globs on fault names: only these can occur");
  cmd->add_option("--time-steps", a->time_steps, "also the curve p(t) at N times up to the mission time")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--threads", a->threads, "worker threads (default: all cores); output does not depend on it");
  cmd->add_option("--shard", a->shard, "I/N: this run takes every N-th state from the I-th (JSON); combine with 'ocmb merge'");
  AddAnalysisOptions(cmd, a->analysis);
  cmd->add_option("--format", a->format, "text, json, yaml, csv (the FMEA table) or open-psa (a fault tree for SCRAM)")
      ->check(CLI::IsMember({"text", "json", "yaml", "csv", "open-psa"}));
  cmd->add_option("-o,--output", a->output, "write to this file instead of standard output");
  cmd->add_option("--plot", a->plot, "also draw R(t) with both bounds (SVG; the curve at --time-steps, default 50)");
  cmd->callback([a, &exit_code] {
    const io::LoadedMechanism loaded = io::LoadMechanismFile(a->file);
    PrintWarnings(loaded);
    ReliabilityOptions options = ToOptions(*a);
    if (options.shard_count > 1 && a->format != "json")
      throw InputError("--shard writes the JSON that 'ocmb merge' adds up: give --format json", "command line");
    if (!a->plot.empty() && options.time_steps == 0) options.time_steps = kPlotSteps;
    if (!loaded.reliability)
      throw InputError("the file has no 'reliability' key: add reliability: {mission_time: HOURS, rates: {…}} "
                       "(see the manual, docs/reliability.md)", a->file == "-" ? "<stdin>" : a->file);
    const Mechanism& m = loaded.mechanism;
    const Reliability r = AnalyzeReliability(m, *loaded.reliability, options);
    Output out(a->output);
    if (a->format == "csv") io::WriteReliabilityCsv(r, m, options.scan.analysis, out.stream());
    else if (a->format == "open-psa") io::WriteOpenPsa(r, out.stream());
    else {
      const nlohmann::ordered_json report = io::ReliabilityReportTree(r, options);
      if (a->format == "json") out.stream() << report.dump(2) << "\n";
      else if (a->format == "yaml") io::WriteYaml(report, out.stream());
      else io::WriteReliabilityText(report, out.stream());
    }
    out.Close();
    if (!a->plot.empty()) {
      Output svg(a->plot);
      io::WriteReliabilitySvg(r, svg.stream());
      svg.Close();
    }
    exit_code = kOk;
  });
}

}  // namespace ocmb::cli
