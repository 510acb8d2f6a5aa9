#pragma once
/// The fault-tolerance verdict (docs/faults.md and docs/capacity.md):
/// one rule, applied by Analyze, SetEvaluator::Evaluate and the scans alike.
/// The core returns a status and reason codes; the report writers make words.
#include <optional>
#include <string>
#include <vector>

namespace ocmb {

/// tolerated: every criterion holds on clear rank decisions; not_tolerated: a
/// criterion fails; indeterminate: the kinematic criteria rest on a rank
/// decision within 1e3 × rank_tol of its threshold and no physical criterion
/// (stroke, manipulability threshold, load, rates) rejects the set.
enum class VerdictStatus { kTolerated, kNotTolerated, kIndeterminate };
/// "tolerated", "not_tolerated", "indeterminate".
std::string ToString(VerdictStatus status);
bool StringToVerdictStatus(const std::string& text, VerdictStatus* status);

/// What the rule looks at. Optional criteria are checked only when the
/// mechanism has the data (a threshold, a stroke, a load and limits, rates).
struct VerdictCriteria {
  bool stable = false;
  bool task_available = false;              ///< rank S J̄ = |required|, or the nominal DOF kept
  std::optional<bool> enough_manipulability;///< task ratio ≥ the file's minimum
  std::optional<bool> within_stroke;        ///< every strut within its stroke at the pose
  std::optional<bool> load_holds;           ///< at every vertex of the load box
  std::optional<bool> rates_reached;        ///< at every vertex of the rate box
  bool ill_conditioned = false;             ///< a rank decision behind the verdict is fragile
};

/// The rule: a physical criterion that fails rejects the set; otherwise a
/// fragile rank decision makes it indeterminate; otherwise it is tolerated iff
/// it is stable and its task is available.
VerdictStatus DecideVerdict(const VerdictCriteria& criteria);

/// Why: one code per criterion checked, in the order the report lists them.
/// The numbers behind each are in the Analysis (task, capacity, hexapod).
enum class Reason {
  kStable,
  kUnstable,
  kTaskAvailable,
  kTaskUnavailable,
  kDofKept,
  kDofDropped,
  kManipulabilityEnough,
  kManipulabilityTooLow,
  kOutOfStroke,
  kLoadHeld,
  kLoadNotHeld,
  kLoadAlongUnactuatedMotion,
  kRatesReached,
  kRatesNotReached,
  kRatesTaskUnavailable,
  kRatesUnstable,
  kCountingDisagrees,
  kIllConditioned,
};

/// The reason's code in reports: "stable", "load_not_held", … (snake case of the name).
std::string ToString(Reason reason);

struct Verdict {
  VerdictStatus status = VerdictStatus::kNotTolerated;
  bool tolerated() const { return status == VerdictStatus::kTolerated; }
  std::vector<Reason> reasons;
};

}  // namespace ocmb
