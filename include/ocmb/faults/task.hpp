#pragma once
/// The task reference and the verdict's inputs (README "Faults"): what a fault
/// set is measured against, the task figures of one fault state, and the
/// criteria that DecideVerdict (verdict.hpp) judges, built the same way by
/// Analyze, FastAnalyzer::Evaluate and the scans.
#include <string>
#include <vector>

#include "ocmb/capacity/capacity.hpp"
#include "ocmb/faults/fault.hpp"
#include "ocmb/kinematics/kinematics.hpp"
#include "ocmb/kinematics/mechanism.hpp"
#include "ocmb/faults/verdict.hpp"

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
};
TaskReference MakeTaskReference(const Mechanism& mechanism, const Kinematics& nominal, double rank_tol);

/// Rank and singular values of S J̄ for the reference's rows, and availability.
struct TaskFigures {
  RankDecision rank;
  VectorXd semi_axes;           ///< |rows| values, padded with zeros
  MatrixXd axes;
  bool available = false;       ///< rank = |rows| (task given) or DOF kept (no task)
  double manipulability = 0;    ///< product of the first nominal_rank semi-axes
  double manipulability_ratio = 0;
};
TaskFigures EvaluateTask(const Kinematics& k, const TaskReference& reference, double rank_tol);

/// The file-unit unit of S J̄ ("rad/mm", "mm/mm", …) when the task rows are all
/// rotations or all translations and the actuators all prismatic or all
/// revolute; "" when they mix (then only the dimensionless values mean anything).
std::string TaskRateUnit(const std::vector<int>& rows, const std::vector<bool>& active_is_prismatic,
                         const std::string& length_unit);

/// The task reference's availability: rank S J̄ = |required| when a task is
/// given, else the nominal DOF kept.
bool TaskAvailable(const TaskReference& reference, int task_rank, int dof);

/// The verdict's criteria of one fault state (the stroke at the pose is the
/// caller's: `within_stroke` is left unset), for DecideVerdict. Every path
/// (Analyze, FastAnalyzer::Evaluate, the scans) builds them here.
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
