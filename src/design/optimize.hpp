#pragma once
// The search of `ocmb optimize`: NLopt's global ISRES within the bounds, then
// the local BOBYQA from the best point found, the constraints as a penalty.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "design_problem.hpp"

namespace ocmb::design {

struct SearchOptions {
  unsigned seed = 1;          ///< NLopt's generator: the same seed, the same run (when no time limit binds)
  double time_limit = 60;     ///< seconds, both stages together
  double global_share = 0.25; ///< of the time limit and of the evaluations, for the global stage
  int max_evaluations = 0;    ///< both stages together; 0: no cap (the global stage takes 100 per variable)
};

struct SearchResult {
  std::vector<double> x;      ///< the best feasible point (the start when none is better)
  Figures before, after;
  std::uint64_t evaluations = 0;
  double seconds = 0;
  bool time_limit_reached = false;
};

/// Called now and then with (stage name, evaluations so far, best objective so far).
using SearchProgress = std::function<void(const std::string&, std::uint64_t, double)>;

/// Minimises the problem's objective over its box from its start. The start must be feasible.
SearchResult Search(const Problem& problem, const SearchOptions& options, const SearchProgress& progress = nullptr);

}  // namespace ocmb::design
