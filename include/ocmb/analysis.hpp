#pragma once
/// Analyze(): everything SPEC §2 and §4 ask of one mechanism and fault set:
/// DOF, T, J̄, ellipsoids, internal force, task availability, the Stewart
/// relation M J̄ = T, rank margins and the fault-tolerance verdict.
#include <optional>
#include <string>
#include <vector>

#include "ocmb/fault.hpp"
#include "ocmb/kinematics.hpp"
#include "ocmb/mechanism.hpp"

namespace ocmb {

/// Semi-axes (descending) and principal directions (columns, 6-vectors
/// [ω; v/L]) of an ellipsoid of the dimensionless problem.
struct Ellipsoid {
  VectorXd semi_axes;
  MatrixXd axes;
  MatrixXd unbounded_axes;  ///< force ellipsoid: directions outside range(J̄), resisted for free
};

struct TaskResult {
  std::vector<int> required;   ///< task coordinate indices (all six when no task is given)
  bool given = false;          ///< the file named a task
  RankDecision rank;           ///< rank of S J̄
  bool available = false;
  VectorXd semi_axes;          ///< singular values of S J̄ (dimensionless), |required| of them
  VectorXd nominal_semi_axes;  ///< the same without faults
  MatrixXd axes;               ///< their directions in task coordinates
  VectorXd semi_axes_physical; ///< the same in file units when rows and actuators are homogeneous
  VectorXd nominal_semi_axes_physical;
  std::string physical_unit;   ///< e.g. "rad/mm"; empty when not homogeneous
  double manipulability = 0;   ///< product of the first `nominal rank` semi-axes
  double manipulability_ratio = 0;  ///< over the nominal mechanism's
};

struct HexapodResult {
  MatrixXd M;                  ///< eq. (29), rows of the still-actuated struts, file units
  double residual_M_Jbar_minus_T = 0;  ///< ‖M J̄ − T‖₂ (eq. 32), file units
  VectorXd strut_lengths;      ///< file length unit, every present strut
  std::vector<std::string> strut_names;
  bool has_stroke = false;
  bool within_stroke = true;
  std::vector<std::string> out_of_stroke;  ///< "strut3: +0.700 outside [-0.635, 0.635]"
};

/// The paper's §3.3 counting estimate (errata: stable when n ≥ m1 + m2).
struct CountingEstimate {
  int n = 0;   ///< redundant constraints with only the position failures applied
  int m1 = 0;  ///< active joints lost to torque failures and lost chains
  int m2 = 0;  ///< independent constraints the lost chains imposed (6 − rank J_i)
  bool stable = true;
};

struct Verdict {
  bool tolerated = false;
  std::vector<std::string> reasons;
};

struct Analysis {
  std::string mechanism;
  std::string length_unit;
  std::vector<std::string> faults;  ///< canonical names
  double characteristic_length = 1;
  double rank_tol = 1e-9;
  std::string method;                     ///< "fast" or "dense"
  int joints = 0, active = 0, passive = 0, constraints = 0;
  bool stable = true;
  int dof = 0, nominal_dof = 0, redundant_constraints = 0, case_number = 1;
  std::vector<std::string> active_names;  ///< rows of T
  MatrixXd T, T_projector, Jbar;          ///< file units (angles in rad)
  Ellipsoid velocity, force;              ///< dimensionless
  int internal_redundant_dimension = 0;
  int internal_dependent_dimension = 0;
  MatrixXd actuator_null_directions;      ///< n_a × redundant: τ_η directions, file units
  bool internal_force_resolvable = true;
  TaskResult task;
  std::optional<HexapodResult> hexapod;
  std::vector<RankDecision> rank_margins;
  bool ill_conditioned = false;
  CountingEstimate counting;
  Verdict verdict;
  Kinematics kinematics;                  ///< the dimensionless internals
};

/// What a fault set is measured against: the nominal mechanism's task figures.
struct TaskReference {
  std::vector<int> rows;        ///< required task coordinates (all six when none is given)
  bool given = false;
  int nominal_dof = 0;
  int nominal_rank = 0;         ///< rank of S J̄ without faults
  double nominal_manipulability = 0;
  double min_ratio = 0;         ///< the file's min_manipulability_ratio (0: none)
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

/// The verdict's rule (SPEC §4) without the pose's stroke check: stable, task
/// available, and the manipulability threshold when there is one. Shared by
/// Analyze and the scan so that they cannot disagree.
bool Tolerated(const Kinematics& k, const TaskFigures& task, const TaskReference& reference);
/// Any rank decision behind the verdict within 1e3 × rank_tol of its threshold.
bool VerdictIllConditioned(const Kinematics& k, const TaskFigures& task);

/// The kinematics by the method in `options` (fast per-chain path or dense paper form).
Kinematics Solve(const Mechanism& mechanism, const FaultedState& state, const Options& options);

/// Analyses `mechanism` with `faults` (and, for comparison, without).
/// Throws InputError when the fault set contradicts itself.
Analysis Analyze(const Mechanism& mechanism, const FaultSet& faults, const Options& options = {});

}  // namespace ocmb
