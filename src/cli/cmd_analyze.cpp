// ocmb analyze FILE [--fail F]… [--scenario NAME] [--format text|json|yaml] [-o OUT]
//              [--require-tolerated] [--rank-tol TOL]
#include <iostream>

#include "cli/commands.hpp"
#include "ocmb/analysis/analysis.hpp"
#include "ocmb/io/report/report.hpp"
#include "ocmb/io/report/track_report.hpp"

namespace ocmb::cli {

namespace {
struct AnalyzeArgs {
  std::string file, format = "text", output;
  std::vector<std::string> fails, scenarios;
  bool require_tolerated = false;
  AnalysisArgs analysis;
  std::string export_controller;
};
}  // namespace

void RegisterAnalyze(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* cmd = app.add_subcommand("analyze", "Analyse a mechanism, nominal or with faults: DOF, T, Jbar, "
                                                "ellipsoids, internal force, verdict");
  cmd->add_option("FILE", args->file, "mechanism file (.yaml, .yml or .json); '-' reads standard input")
      ->required();
  AddFaultOptions(cmd, args->fails, args->scenarios);
  cmd->add_option("--format", args->format, "report format")->check(CLI::IsMember({"text", "json", "yaml"}));
  cmd->add_option("-o,--output", args->output, "write the report to this file instead of standard output");
  cmd->add_flag("--require-tolerated", args->require_tolerated,
                "exit 1 when the fault set is not tolerated (for scripts and CI)");
  AddAnalysisOptions(cmd, args->analysis);
  cmd->add_option("--export-controller", args->export_controller,
                  "also write what a controller needs (T, Jbar, S, T (S Jbar)^+, T N(S Jbar)) as JSON to this file");
  cmd->callback([args, &exit_code] {
    const io::LoadedMechanism loaded = io::LoadMechanismFile(args->file);
    PrintWarnings(loaded);
    const FaultSet faults = CommandLineFaults(loaded, args->scenarios, args->fails);
    const Analysis analysis = Analyze(loaded.mechanism, faults, args->analysis.ToOptions());
    Output out(args->output);
    if (args->format == "json") io::WriteJsonReport(analysis, out.stream());
    else if (args->format == "yaml") io::WriteYamlReport(analysis, out.stream());
    else io::WriteTextReport(analysis, out.stream());
    out.Close();
    if (!args->export_controller.empty()) {
      if (!analysis.stable())
        std::cerr << "analyze: warning: the fault set is unstable (the payload moves with every actuator "
                     "locked): the exported maps command the actuated motion only and cannot hold or steer "
                     "the unactuated one (see unactuated_task_motion in the report)\n";
      Output controller(args->export_controller);
      io::WriteControllerJson(analysis, controller.stream());
      controller.Close();
    }
    exit_code = args->require_tolerated && !analysis.verdict.tolerated() ? kCheckFailed : kOk;
  });
}

}  // namespace ocmb::cli
