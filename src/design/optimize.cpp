#include "design/optimize.hpp"

#include <nlopt.hpp>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ocmb/error.hpp"

namespace ocmb::design {

namespace {

// What NLopt minimises: the objective when feasible, else a penalty above any
// objective (1e3 plus the violation, so the search is led back inside).
struct Penalised {
  Penalised(const Problem& p, const SearchProgress& report, std::vector<double> x, double value)
      : problem(p), progress(report), best_x(std::move(x)), best(value) {}
  const Problem& problem;
  const SearchProgress& progress;
  std::string stage = "global";
  std::uint64_t evaluations = 0;
  std::vector<double> best_x;
  double best;
  std::chrono::steady_clock::time_point last_report = std::chrono::steady_clock::now();

  double operator()(const std::vector<double>& x) {
    ++evaluations;
    const Figures f = Evaluate(problem, problem.variables.ToSpec(x));
    const double value = f.violation > 0 ? 1e3 + f.violation : f.objective;
    if (f.violation == 0 && value < best) {
      best = value;
      best_x = x;
    }
    const auto now = std::chrono::steady_clock::now();
    if (progress && now - last_report > std::chrono::milliseconds(200)) {
      last_report = now;
      progress(stage, evaluations, best);
    }
    return value;
  }
};

double Call(const std::vector<double>& x, std::vector<double>& gradient, void* data) {
  OCMB_DEMAND(gradient.empty());  // derivative-free methods only
  return (*static_cast<Penalised*>(data))(x);
}

// One NLopt run from `x` (updated in place when it finishes); why it stopped.
StopReason Run(nlopt::opt& opt, Penalised& f, std::vector<double>& x) {
  opt.set_min_objective(Call, &f);
  double value = 0;
  try {
    switch (opt.optimize(x, value)) {
      case nlopt::MAXTIME_REACHED: return StopReason::kTime;
      case nlopt::MAXEVAL_REACHED: return StopReason::kEvaluations;
      default: return StopReason::kConverged;
    }
  } catch (const nlopt::roundoff_limited&) {
    return StopReason::kConverged;  // as far as rounding allows: the best point is kept
  }
}

}  // namespace

SearchResult Search(const Problem& problem, const SearchOptions& options, const SearchProgress& progress) {
  const auto started = std::chrono::steady_clock::now();
  SearchResult result;
  const std::vector<double> x0 = problem.variables.Start();
  const unsigned n = static_cast<unsigned>(x0.size());
  const std::vector<double> lower = problem.variables.Lower(), upper = problem.variables.Upper();
  result.before = Evaluate(problem, problem.variables.ToSpec(x0));
  OCMB_DEMAND(result.before.violation == 0);  // the command checks the start first

  Penalised f(problem, progress, x0, result.before.objective);
  nlopt::srand(options.seed);
  nlopt::opt global(nlopt::GN_ISRES, n);
  global.set_lower_bounds(lower);
  global.set_upper_bounds(upper);
  const int global_evaluations = 100 * static_cast<int>(n);
  global.set_maxeval(options.max_evaluations > 0 ? std::min(global_evaluations, options.max_evaluations / 2)
                                                 : global_evaluations);
  global.set_maxtime(options.time_limit * options.global_share);
  std::vector<double> x = x0;
  result.global_stop = Run(global, f, x);

  f.stage = "local";
  nlopt::opt local(nlopt::LN_BOBYQA, n);
  local.set_lower_bounds(lower);
  local.set_upper_bounds(upper);
  std::vector<double> step(n);
  for (unsigned i = 0; i < n; ++i) step[i] = (upper[i] - lower[i]) / 8;
  local.set_initial_step(step);
  local.set_ftol_abs(1e-15);
  local.set_xtol_rel(1e-10);
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  local.set_maxtime(std::max(1.0, options.time_limit - spent));
  if (options.max_evaluations > 0)
    local.set_maxeval(std::max(1, options.max_evaluations - static_cast<int>(f.evaluations)));
  x = f.best_x;
  result.local_stop = Run(local, f, x);

  result.x = f.best_x;
  result.after = Evaluate(problem, DesignOf(problem, result.x));  // the design as the file gets it
  result.evaluations = f.evaluations;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (progress) progress("done", f.evaluations, f.best);
  return result;
}

}  // namespace ocmb::design
