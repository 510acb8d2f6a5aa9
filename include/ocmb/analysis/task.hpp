#pragma once
/// The task reference and the verdict's inputs (docs/faults.md): what a fault
/// set is measured against, the task figures of one fault state, and the
/// criteria that DecideVerdict (verdict.hpp) judges, built the same way by
/// Analyze, SetEvaluator::Evaluate and the scans.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ocmb/analysis/verdict.hpp"
#include "ocmb/capacity/capacity.hpp"
#include "ocmb/kinematics/kinematics.hpp"
#include "ocmb/model/fault.hpp"
#include "ocmb/model/mechanism.hpp"

namespace ocmb {

/// What a fault set is measured against: the nominal mechanism's task figures.
struct TaskReference {
  std::vector<int> rows;        ///< required task coordinates (all six when none is given)
  bool given = false;
  int nominal_dof = 0;
  int nominal_rank = 0;         ///< rank of S J̄ without faults
  double nominal_manipulability = 0;
  double min_ratio = 0;         ///< the file's min_manipulability_ratio (0: none)
  CapacityProblem capacity;     ///< the load and rates to check (MakeCapacityProblem)
  std::optional<bool> within_stroke;  ///< every strut within its stroke at the pose (hexapods with a stroke)
};

/// The nominal mechanism's figures a reference is completed with.
struct NominalTaskFigures {
  int dof = 0;
  int task_rank = 0;            ///< rank of S J̄
  double manipulability = 0;    ///< product of the reference's first nominal_rank semi-axes of S J̄
};
/// The one rule that builds a task reference: the rows (`rows`, task coordinate
/// indices ascending; empty: the file's task, or all six when it gives none),
/// the file's threshold and, when `physical`, its load and rates
/// (MakeCapacityProblem) and the stroke at the pose (WithinStrokes); then the nominal figures from `evaluate`, called with
/// a provisional reference (nominal rank |rows|, nominal manipulability 1) and,
/// when the nominal task rank is lower, again with that rank, so the
/// manipulability is the product of the kept semi-axes only.
TaskReference MakeTaskReference(const Mechanism& mechanism,
                                const std::function<NominalTaskFigures(const TaskReference&)>& evaluate,
                                const std::vector<int>& rows = {}, bool physical = true);
/// The same from the dense path's nominal Kinematics.
TaskReference MakeTaskReference(const Mechanism& mechanism, const Kinematics& nominal, double rank_tol);

/// Rank and singular values of S J̄ for the reference's rows, and availability.
struct TaskFigures {
  RankDecision rank;
  VectorXd semi_axes;           ///< |rows| values, padded with zeros
  MatrixXd axes;
  bool available = false;       ///< rank = |rows| (task given) or DOF kept (no task)
  double manipulability = 0;    ///< product of the first nominal_rank semi-axes; 0 when unstable
  double manipulability_ratio = 0;
};
TaskFigures EvaluateTask(const Kinematics& k, const TaskReference& reference, double rank_tol);
/// The task manipulability over the nominal's, as the verdict and every report
/// count it: 0 for an unstable set, whose payload moves with the actuators
/// locked (unactuated motion is not manipulability), and when the nominal has none.
double ManipulabilityRatio(bool stable, double manipulability, const TaskReference& reference);

/// The file-unit unit of S J̄ ("rad/mm", "mm/mm", …) when the task rows are all
/// rotations or all translations and the actuators all prismatic or all
/// revolute; "" when they mix (then only the dimensionless values mean anything).
std::string TaskRateUnit(const std::vector<int>& rows, const std::vector<bool>& active_is_prismatic,
                         const std::string& length_unit);

/// The task reference's availability: rank S J̄ = |required| when a task is
/// given, else the nominal DOF kept.
bool TaskAvailable(const TaskReference& reference, int task_rank, int dof);

/// The verdict's criteria of one fault state, the reference's stroke at the
/// pose included, for DecideVerdict. Every path
/// (Analyze, SetEvaluator::Evaluate, the scans) builds them here.
VerdictCriteria Criteria(const TaskReference& reference, bool stable, bool task_available,
                         double manipulability_ratio, const CapacityFigures* capacity, bool ill_conditioned);
/// The same from the dense or fast Kinematics and its task figures.
VerdictCriteria Criteria(const Kinematics& k, const TaskFigures& task, const TaskReference& reference,
                         const CapacityFigures* capacity);
/// The capacity figures of one fault state (its T, J̄ and unactuated motion).
CapacityFigures EvaluateCapacity(const Mechanism& mechanism, const FaultedState& state, const Kinematics& k,
                                 const TaskFigures& task, const TaskReference& reference);
/// Any rank decision behind the verdict within 1e3 × rank_tol of its threshold.
bool VerdictIllConditioned(const Kinematics& k, const TaskFigures& task);

}  // namespace ocmb
