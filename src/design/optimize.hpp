#pragma once
// The search of `ocmb optimize`: NLopt's global ISRES within the bounds, then
// the local BOBYQA from the best point found, the constraints as a penalty.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "design/design_problem.hpp"

namespace ocmb::design {

struct SearchOptions {
  unsigned seed = 1;          ///< NLopt's generator: the same seed, the same run (when no time limit binds)
  double time_limit = 60;     ///< seconds, both stages together
  double global_share = 0.25; ///< of the time limit and of the evaluations, for the global stage
  int max_evaluations = 0;    ///< both stages together; 0: no cap (the global stage takes 100 per variable)
};

/// Why a stage stopped: it converged, used its share of the time (the global
/// stage: global_share of the limit; the local one: the rest), or its evaluations.
enum class StopReason { kConverged, kTime, kEvaluations };

struct SearchResult {
  std::vector<double> x;      ///< the best feasible point (the start when none is better)
  Figures before, after;      ///< after: of DesignOf(x), the design as written
  std::uint64_t evaluations = 0;
  double seconds = 0;
  StopReason global_stop = StopReason::kConverged, local_stop = StopReason::kConverged;
  /// The time limit stopped the search: the local stage ran out of it.
  bool time_limit_reached() const { return local_stop == StopReason::kTime; }
};

/// Called now and then with (stage name, evaluations so far, best objective so far).
using SearchProgress = std::function<void(const std::string&, std::uint64_t, double)>;

/// Minimises the problem's objective over its box from its start. The start must be feasible.
SearchResult Search(const Problem& problem, const SearchOptions& options, const SearchProgress& progress = nullptr);

}  // namespace ocmb::design
