// The verdict in words: one sentence per reason code of the core, with the
// numbers behind it from the Analysis.
#include <cmath>
#include <cstdio>

#include "common/number_text.hpp"
#include "ocmb/io/report/report.hpp"

namespace ocmb::io {

namespace {


std::string CoordinateList(const std::vector<int>& coordinates) {
  std::string out;
  for (size_t i = 0; i < coordinates.size(); ++i)
    out += (i ? ", " : "") + std::string(kTaskCoordinateNames[coordinates[i]]);
  return out;
}

// "strut2-actuator at its max, strut5-actuator at its min" from "NAME (max)" entries.
std::string AtLimits(const std::vector<std::string>& limiting) {
  std::string out;
  for (const std::string& entry : limiting) {
    const size_t open = entry.rfind(" (");
    out += (out.empty() ? "" : ", ") + entry.substr(0, open) + " at its " +
           entry.substr(open + 2, entry.size() - open - 3);
  }
  return out;
}

std::string Sentence(const Analysis& a, Reason reason) {
  const TaskResult& t = a.task;
  switch (reason) {
    case Reason::kStable:
      return "stable: no task motion is possible with the actuators locked";
    case Reason::kUnstable:
      return "unstable: with every actuator locked the payload can still move, along " +
             std::to_string(a.dimensionless.unactuated_task_motion.cols()) + " direction(s) (see unactuated_task_motion)";
    case Reason::kTaskAvailable:
      return "required task coordinates " + CoordinateList(t.required) + " remain available (rank S·J̄ = " +
             std::to_string(t.rank.rank) + ")";
    case Reason::kTaskUnavailable:
      return "required task coordinates " + CoordinateList(t.required) + " are not all available: rank S·J̄ = " +
             std::to_string(t.rank.rank) + " < " + std::to_string(t.required.size());
    case Reason::kDofKept:
      return "no task given: the nominal " + std::to_string(a.nominal_dof) + " DOF are kept";
    case Reason::kDofDropped:
      return "no task given, so every nominal DOF is required: DOF dropped from " + std::to_string(a.nominal_dof) +
             " to " + std::to_string(a.dof());
    case Reason::kManipulabilityEnough:
    case Reason::kManipulabilityTooLow: {
      const bool enough = reason == Reason::kManipulabilityEnough;
      return std::string(enough ? "" : "too little manipulability: ") + "task manipulability ratio " +
             Significant(t.manipulability_ratio, 3) + (enough ? " ≥ " : " < ") + "the required " +
             Significant(t.min_manipulability_ratio, 3);
    }
    case Reason::kOutOfStroke: {
      std::string out;
      for (const StrokeViolation& v : a.hexapod->out_of_stroke)
        out += (out.empty() ? "out of stroke: " : "; ") + v.strut + " at " + Significant(v.displacement, 4) + " " +
               a.length_unit + " from home, outside [" + Significant(v.min, 4) + ", " + Significant(v.max, 4) + "]";
      return out;
    }
    case Reason::kLoadHeld:
      return "holds the load with " + PercentText(a.capacity->load_utilization) + " of the force limits" +
             (a.capacity->limiting.empty() ? "" : " (" + AtLimits(a.capacity->limiting) + ")") + "; nominal " +
             PercentText(a.capacity->nominal_load_utilization);
    case Reason::kLoadNotHeld:
      return "needs " + PercentText(a.capacity->load_utilization) + " of the force limits" +
             (a.capacity->limiting.empty() ? "" : " (" + AtLimits(a.capacity->limiting) + ")") +
             ": the load is not held (nominal " + PercentText(a.capacity->nominal_load_utilization) + ")";
    case Reason::kLoadAlongUnactuatedMotion:
      return "the load is not held: it pushes along the unactuated motion, which no actuator resists (eq. 13)";
    case Reason::kRatesReached:
      return "reaches the required rates with " + PercentText(a.capacity->rate_utilization) + " of the velocity limits" +
             (a.capacity->rate_limiting.empty() ? "" : " (" + AtLimits(a.capacity->rate_limiting) + ")") +
             "; nominal " + PercentText(a.capacity->nominal_rate_utilization);
    case Reason::kRatesNotReached:
      return "needs " + PercentText(a.capacity->rate_utilization) + " of the velocity limits" +
             (a.capacity->rate_limiting.empty() ? "" : " (" + AtLimits(a.capacity->rate_limiting) + ")") +
             ": the required rates are not reached (nominal " + PercentText(a.capacity->nominal_rate_utilization) + ")";
    case Reason::kRatesTaskUnavailable:
      return "the required rates are not reached: the task coordinates are not all available";
    case Reason::kRatesUnstable:
      return "the required rates are not reached: the set is unstable, so its task motion is not all actuated";
    case Reason::kCountingDisagrees:
      return std::string("note: the counting estimate (n ≥ m1 + m2) says ") +
             (a.counting.stable ? "stable" : "unstable") + "; the numerical test above decides";
    case Reason::kIllConditioned:
      return "ill-conditioned: a rank decision lies within " + PowerOfTen(kIllConditionedBand) +
             " × rank_tol of its threshold, so the kinematic "
             "verdict may be decided by rounding (see rank_margins); without a physical criterion that rejects "
             "the set it is indeterminate";
  }
  return "?";
}

}  // namespace

std::vector<std::string> VerdictReasons(const Analysis& a) {
  std::vector<std::string> out;
  for (Reason r : a.verdict.reasons) out.push_back(Sentence(a, r));
  return out;
}

std::string VerdictHeadline(VerdictStatus status) {
  switch (status) {
    case VerdictStatus::kTolerated: return "TOLERATED";
    case VerdictStatus::kNotTolerated: return "NOT TOLERATED";
    case VerdictStatus::kIndeterminate: return "INDETERMINATE";
  }
  return "?";
}

}  // namespace ocmb::io
