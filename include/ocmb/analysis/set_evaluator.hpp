#pragma once
/// One fault set judged against the nominal mechanism's task reference, as a
/// scan, a map, a certificate or a controller cycle needs it: the rank
/// decisions of the reciprocal-wrench route (kinematics/reciprocal_wrench.hpp),
/// then the task, the capacity when the reference asks for it, and the verdict
/// (task.hpp, verdict.hpp): the same decisions as Analyze, without names or bases.
#include <Eigen/Dense>
#include <vector>

#include "ocmb/analysis/task.hpp"
#include "ocmb/capacity/capacity.hpp"
#include "ocmb/kinematics/reciprocal_wrench.hpp"

namespace ocmb {

/// The figures of one fault set (dimensionless).
struct SetFigures {
  bool stable = false;
  int dof = 0, redundant_constraints = 0, task_rank = 0;
  double manipulability_ratio = 0;
  /// When the reference asks for them (docs/capacity.md); +inf: unbounded.
  double load_utilization = 0, rate_utilization = 0;
  VerdictStatus status = VerdictStatus::kNotTolerated;  ///< DecideVerdict of the reference's criteria
  bool tolerated() const { return status == VerdictStatus::kTolerated; }
  bool ill_conditioned = false;
  /// Π of J̄'s `dof` largest singular values (dimensionless; 1 when dof = 0):
  /// VelocityVolume (manipulability.hpp), the whole ellipsoids' ratios.
  double velocity_volume = 1;
};

/// The maps behind a set's figures, on the dimensionless problem and the stack:
/// T (n_a × n̄, orthonormal), J̄ (6 × n̄) and the unactuated motion (6 × u).
struct SetMaps {
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 48, 48>;
  Matrix T, Jbar, unactuated;
};

class SetEvaluator {
 public:
  using Route = ReciprocalWrenchSolver::Route;
  /// Keeps a reference to `mechanism`, which must outlive the evaluator.
  SetEvaluator(const Mechanism& mechanism, const Options& options);

  /// The set's figures and verdict. `maps`, when given, receives T, J̄ and the
  /// unactuated motion of the set.
  SetFigures Evaluate(const FaultedState& state, const TaskReference& reference, Route route = Route::kAuto,
                      SetMaps* maps = nullptr);

  /// MakeTaskReference (task.hpp) of the nominal mechanism, from Evaluate's
  /// figures (the nominal DOF, task rank and manipulability) instead of a full
  /// Solve: rows `rows` (empty: the file's task, or all six), with the file's
  /// load, rates and the stroke at the pose when `physical`.
  TaskReference Reference(const std::vector<int>& rows = {}, bool physical = true);

  /// The kinematics route behind it (Solve, the route counts, Refresh after a move).
  ReciprocalWrenchSolver& solver() { return solver_; }
  const ReciprocalWrenchSolver& solver() const { return solver_; }
  const Mechanism& mechanism() const { return solver_.mechanism(); }
  /// After the mechanism moved in place: ReciprocalWrenchSolver::Refresh.
  void Refresh() { solver_.Refresh(); }

 private:
  SetFigures Judge(const ReciprocalWrenchSolver::Decision& decision, const TaskReference& reference, SetMaps* maps);

  ReciprocalWrenchSolver solver_;
  std::vector<std::vector<ActuatorSlot>> chain_slots_;  ///< per chain, per axis: limits (dimensionless)
  std::vector<ActuatorSlot> slots_;                     ///< the set's actuators, T's rows
};

/// A set's figures from a full solution `k` (SolveDense, or ReciprocalWrenchSolver::Solve
/// for large mechanisms): EvaluateTask, the capacity when the reference asks for
/// it, DecideVerdict. The one place the general path turns kinematics into figures.
SetFigures FiguresOf(const Mechanism& m, const FaultedState& state, const Kinematics& k,
                     const TaskReference& reference, double rank_tol);

}  // namespace ocmb
