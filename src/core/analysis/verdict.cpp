#include "ocmb/analysis/verdict.hpp"

namespace ocmb {

namespace {
const char* const kStatusNames[] = {"tolerated", "not_tolerated", "indeterminate"};
}  // namespace

std::string ToString(VerdictStatus status) { return kStatusNames[static_cast<int>(status)]; }

std::string ToString(Reason reason) {
  static const char* const kNames[] = {
      "stable", "unstable", "task_available", "task_unavailable", "dof_kept", "dof_dropped",
      "manipulability_enough", "manipulability_too_low", "out_of_stroke", "load_held", "load_not_held",
      "load_along_unactuated_motion", "rates_reached", "rates_not_reached", "rates_task_unavailable",
      "rates_unstable", "counting_disagrees", "ill_conditioned"};
  static_assert(sizeof(kNames) / sizeof(kNames[0]) == static_cast<int>(Reason::kIllConditioned) + 1);
  return kNames[static_cast<int>(reason)];
}

bool StringToVerdictStatus(const std::string& text, VerdictStatus* status) {
  for (int i = 0; i < 3; ++i) {
    if (text == kStatusNames[i]) {
      *status = static_cast<VerdictStatus>(i);
      return true;
    }
  }
  return false;
}

VerdictStatus DecideVerdict(const VerdictCriteria& c) {
  auto fails = [](const std::optional<bool>& criterion) { return criterion && !*criterion; };
  // The physical criteria vary continuously across a near-singular rank
  // decision (a fragile direction needs huge forces or rates), so a failure
  // is a failure whichever way the decision fell.
  if (fails(c.within_stroke) || fails(c.enough_manipulability) || fails(c.load_holds) ||
      fails(c.rates_reached))
    return VerdictStatus::kNotTolerated;
  if (c.ill_conditioned) return VerdictStatus::kIndeterminate;
  return c.stable && c.task_available ? VerdictStatus::kTolerated : VerdictStatus::kNotTolerated;
}

}  // namespace ocmb
