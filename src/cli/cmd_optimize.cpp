// ocmb optimize FILE --vary points[:D]|symmetric --objective NAME [--kinds …] [--max-faults K]
//               [--seed S] [--time-limit SEC] [--max-evaluations N] [--workspace N] [--report] -o OUT
// (docs/optimize.md): moves the strut points to minimise
// a fault-tolerance objective and writes the design as a mechanism file.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "common/number_text.hpp"
#include "design/design_problem.hpp"
#include "design/optimize.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/report/mechanism_edit.hpp"

namespace ocmb::cli {

namespace {

struct OptimizeArgs {
  std::string file, vary, objective, kinds = "lost", output;
  int max_faults = 1, workspace = 0, max_evaluations = 0;
  unsigned seed = 1;
  double time_limit = 60;
  bool report = false;
  AnalysisArgs analysis;
};

std::string Figure(double x) { return std::isfinite(x) ? Significant(x, 6) : "unbounded"; }

std::string Stop(design::StopReason reason, const std::string& time) {
  switch (reason) {
    case design::StopReason::kTime: return "stopped by " + time;
    case design::StopReason::kEvaluations: return "stopped by its evaluations";
    case design::StopReason::kConverged: break;
  }
  return "converged";
}

// The command that makes this design again, every option that changes it spelt out.
std::string Command(const OptimizeArgs& a, const std::string& objective) {
  std::string c = "ocmb optimize " + a.file + " --vary " + a.vary + " --objective " + objective + " --kinds " +
                  a.kinds + " --max-faults " + std::to_string(a.max_faults) + " --seed " + std::to_string(a.seed) +
                  " --time-limit " + Significant(a.time_limit, 6);
  if (a.max_evaluations > 0) c += " --max-evaluations " + std::to_string(a.max_evaluations);
  if (a.workspace > 0) c += " --workspace " + std::to_string(a.workspace);
  if (a.analysis.method != "fast") c += " --method " + a.analysis.method;
  if (a.analysis.rank_tol != kDefaultRankTol) c += " --rank-tol " + Significant(a.analysis.rank_tol, 6);
  return c;
}

// Per k: r² min / mean / max and spread, the least force and velocity ratios, the tolerated sets.
void Comparison(const design::Figures& before, const design::Figures& after, std::ostream& out) {
  out << "\n  k  design   r2 min / mean / max            spread   least force   least velocity   tolerated\n";
  for (size_t z = 0; z < before.scan.by_size.size(); ++z) {
    for (const auto* f : {&before, &after}) {
      const SizeResult& s = f->scan.by_size[z];
      char line[200];
      const std::string r2 = Figure(s.r2.min) + " / " + Figure(s.r2.Mean()) + " / " + Figure(s.r2.max);
      std::snprintf(line, sizeof line, "  %d  %-7s  %-30s %8s %13s %16s %6llu/%llu\n", s.k,
                    f == &before ? "before" : "after", r2.c_str(),
                    s.r2.min > 0 ? Figure(s.r2.max / s.r2.min).c_str() : "inf", Figure(s.force_ratio.min).c_str(),
                    Figure(s.velocity_ratio.min).c_str(), static_cast<unsigned long long>(s.tolerated),
                    static_cast<unsigned long long>(s.sets));
      out << line;
    }
  }
  out << "  fault-tolerance order: " << before.scan.fault_tolerance_order << " before, "
      << after.scan.fault_tolerance_order << " after\n";
}

}  // namespace

void RegisterOptimize(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<OptimizeArgs>();
  CLI::App* cmd = app.add_subcommand("optimize", "Move the strut points to make a hexapod fault tolerant: "
                                                 "equal r2 over every k-set, best worst ratio, order, …");
  cmd->add_option("FILE", a->file, "hexapod mechanism file (YAML or JSON)")->required();
  cmd->add_option("--vary", a->vary,
                  "the variables: points (every strut point within ±20 % of L), points:D, planar-points[:D] (the "
                  "same with base and top points kept in their planes), or symmetric (radii, pair angles, height)")
      ->required();
  cmd->add_option("--objective", a->objective,
                  "r2-spread, worst-force-ratio, worst-velocity-ratio, order, worst-load-utilization, "
                  "tolerant-workspace")
      ->required();
  cmd->add_option("--kinds", a->kinds, "fault kinds of the scans the objective is taken from (default lost)");
  cmd->add_option("--max-faults", a->max_faults, "largest fault set size K (default 1)");
  cmd->add_option("--seed", a->seed, "seed of the global search (and of --workspace's poses); default 1");
  cmd->add_option("--time-limit", a->time_limit, "seconds for the whole search (default 60)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-evaluations", a->max_evaluations,
                  "cap on the objective evaluations of both stages (default: none; the global stage takes 100 per "
                  "variable)")
      ->check(CLI::Range(2, 100000000));
  cmd->add_option("--workspace", a->workspace, "N poses within the struts' stroke that must stay reachable")
      ->check(CLI::Range(1, 10000));
  cmd->add_flag("--report", a->report, "print the figures per k before and after");
  cmd->add_option("-o,--output", a->output, "the design, a mechanism file: JSON when it ends in .json, else YAML")
      ->required();
  AddAnalysisOptions(cmd, a->analysis);
  cmd->callback([a, &exit_code] {
    const io::LoadedMechanism loaded = io::LoadMechanismFile(a->file);
    PrintWarnings(loaded);
    if (!loaded.hexapod_spec)
      throw InputError("optimize moves strut points: it needs a hexapod file (hexapod: struts: …)", a->file);
    design::Request request;
    request.vary = a->vary;
    if (!design::StringToObjective(a->objective, &request.objective))
      throw InputError("--objective '" + a->objective + "': unknown objective; valid objectives: " +
                           design::ObjectiveNames(),
                       "command line");
    request.scan.max_faults = a->max_faults;
    SelectKinds(request.scan, SplitList(a->kinds), "--kinds", "command line");
    request.scan.analysis = a->analysis.ToOptions();
    request.workspace = a->workspace;
    request.seed = a->seed;
    design::Problem problem = design::MakeProblem(loaded.mechanism, *loaded.hexapod_spec, loaded.pose, request, a->file);
    design::CheckStart(problem, a->file);
    design::SearchOptions options;
    options.seed = a->seed;
    options.time_limit = a->time_limit;
    options.max_evaluations = a->max_evaluations;
    const bool terminal = isatty(2) != 0;
    const design::SearchProgress progress = [terminal](const std::string& stage, std::uint64_t evaluations,
                                                       double best) {
      if (!terminal) return;
      std::cerr << "\r  " << stage << ": " << evaluations << " evaluations, best objective " << Figure(best)
                << "      " << (stage == "done" ? "\n" : "") << std::flush;
    };
    const design::SearchResult result = design::Search(problem, options, progress);
    const std::string objective = design::ToString(problem.objective);
    std::cout << "ocmb optimize: " << loaded.mechanism.name << ", " << result.x.size() << " variables ("
              << (problem.variables.kind == design::Variables::Kind::kSymmetric
                      ? "symmetric: radii, pair angles, height; from the symmetric platform fitted to the file"
                      : std::string(problem.variables.kind == design::Variables::Kind::kPlanarPoints
                                        ? "strut points in their planes"
                                        : "strut points") +
                            " within ±" + Figure(problem.variables.half_width) + " " + loaded.mechanism.length_unit)
              << "), kinds " << a->kinds << ", K = " << a->max_faults << "\n";
    const double before = design::Reported(problem.objective, result.before.objective),
                 after = design::Reported(problem.objective, result.after.objective);
    std::cout << "objective " << objective << (design::Maximised(problem.objective) ? " (maximised)" : "") << ": "
              << Figure(before) << " before, " << Figure(after) << " after (" << result.evaluations << " evaluations in "
              << Significant(result.seconds, 3) << " s; global stage "
              << Stop(result.global_stop, "its " + PercentText(options.global_share) + " share of the " +
                                              Significant(options.time_limit, 6) + " s time limit")
              << ", local stage " << Stop(result.local_stop, "the time limit") << ")\n";
    // A min-max objective can trade the other sets away: say what it did to them.
    std::cout << "tolerated sets per k, before → after:";
    for (size_t z = 0; z < result.before.scan.by_size.size(); ++z) {
      const SizeResult &b = result.before.scan.by_size[z], &c = result.after.scan.by_size[z];
      std::cout << "  k=" << b.k << " " << b.tolerated << "/" << b.sets - b.skipped << " → " << c.tolerated << "/"
                << c.sets - c.skipped;
    }
    std::cout << "\n";
    if (a->report) Comparison(result.before, result.after, std::cout);
    Output out(a->output);
    io::WriteWithStrutPoints(a->file, design::DesignOf(problem, result.x),
                             Command(*a, objective) + "\nobjective " + Figure(before) + " before, " + Figure(after) +
                                 " after",
                             io::IsJsonPath(a->output), out.stream());
    out.Close();
    std::cout << "wrote " << a->output << "\n";
    exit_code = kOk;
  });
}

}  // namespace ocmb::cli
