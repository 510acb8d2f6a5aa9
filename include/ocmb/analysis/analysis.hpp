#pragma once
/// Analyze(): everything the paper (eqs. 1-21) and docs/faults.md ask of one mechanism and fault set:
/// DOF, T, J̄, ellipsoids, internal force, task availability, the Stewart
/// relation M J̄ = T, rank margins and the fault-tolerance verdict.
#include <optional>
#include <string>
#include <vector>

#include "ocmb/analysis/task.hpp"
#include "ocmb/analysis/verdict.hpp"
#include "ocmb/capacity/capacity.hpp"
#include "ocmb/kinematics/kinematics.hpp"
#include "ocmb/kinematics/manipulability.hpp"
#include "ocmb/model/fault.hpp"
#include "ocmb/model/mechanism.hpp"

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
  double min_manipulability_ratio = 0;  ///< the file's threshold (0: none)
};

/// A strut outside its stroke at the pose: displacement from home and the range.
struct StrokeViolation {
  std::string strut;
  double displacement = 0, min = 0, max = 0;  ///< length unit
};

struct HexapodResult {
  MatrixXd M;                  ///< eq. (29), rows of the still-actuated struts, file units
  double residual_M_Jbar_minus_T = 0;  ///< ‖M J̄ − T‖₂ (eq. 32), file units
  VectorXd strut_lengths;      ///< file length unit, every present strut
  std::vector<std::string> strut_names;
  bool has_stroke = false;
  bool within_stroke = true;
  std::vector<StrokeViolation> out_of_stroke;
};

/// Capacity after faults (docs/capacity.md), file units. A
/// utilization is +inf when no finite multiple of the limits reaches it.
struct CapacityResult {
  bool load = false, rates = false;      ///< which criteria the file asks for
  std::vector<std::string> actuators;    ///< every nominal active joint: the entries below
  /// τ = T J̄ᵀ f for the load without disturbance (eq. 18–19, τ_η = 0); NaN for
  /// an actuator that is free (torque failure) or lost, 0 for a stuck one.
  VectorXd actuator_forces, nominal_actuator_forces;
  double load_utilization = 0, nominal_load_utilization = 0;
  bool load_holds = true, load_along_unactuated_motion = false;
  Vector6d worst_load_vertex = Vector6d::Zero();  ///< the load w at the worst vertex
  std::vector<std::string> limiting;     ///< actuators at their force limit there ("NAME (max)")
  double rate_utilization = 0, nominal_rate_utilization = 0;
  bool rates_reached = true;
  VectorXd worst_rate_vertex;            ///< task rates at the worst vertex (rad/s, length unit/s)
  std::vector<std::string> rate_limiting;///< actuators at their rate limit there
};

/// The paper's §3.3 counting estimate (errata: stable when n ≥ m1 + m2).
struct CountingEstimate {
  int n = 0;   ///< redundant constraints with only the position failures applied
  int m1 = 0;  ///< active joints lost to torque failures and lost chains
  int m2 = 0;  ///< independent constraints the lost chains imposed (6 − rank J_i)
  bool stable = true;
};

/// A twist as a screw axis in file units: turn about `direction` through
/// `point` (base frame) while sliding `pitch` length units per radian; a pure
/// translation has `translation` set, `direction` along it and no point or pitch.
struct ScrewAxis {
  Vector3d direction = Vector3d::UnitZ();
  Vector3d point = Vector3d::Zero();
  double pitch = 0;  ///< length unit per rad
  bool translation = false;
};
/// The screw of a dimensionless twist V' = [ω; v/L] at the payload origin O; a
/// slide when |ω| ≤ kResolvable |V'| (its axis would lie ~L/kResolvable away).
ScrewAxis ScrewOf(const VectorXd& twist, double characteristic_length, const Vector3d& p_BO_B);

struct Analysis {
  std::string mechanism;
  std::string length_unit;
  std::string force_unit;                 ///< of the limits, loads and actuator forces
  std::vector<std::string> faults;  ///< canonical names
  double characteristic_length = 1;
  Vector3d payload_origin = Vector3d::Zero();  ///< O, base frame: where the twists are taken
  double rank_tol = 1e-9;
  std::string method;                     ///< "fast" or "dense"
  int nominal_dof = 0;
  std::vector<std::string> active_names;  ///< rows of T
  /// T and J̄ in file units (angles in rad), canonical basis; `dimensionless` holds
  /// the dimensionless T and J̄ every rank decision is made on (units.hpp).
  MatrixXd T_file, Jbar_file;
  MatrixXd T_projector;                   ///< T_file T_fileᵀ: basis-free
  Ellipsoid velocity, force;              ///< dimensionless
  ManipulabilityRatios manipulability;    ///< the whole ellipsoids over nominal (docs/optimize.md)
  /// Orthonormal basis (dimensionless twists) of the nominal mobility range(J̄₀)
  /// orthogonal to the faulted range(J̄): the motions the faults took away.
  MatrixXd lost_motion;
  MatrixXd actuator_null_directions;      ///< n_a × redundant: τ_η directions, file units
  TaskResult task;
  std::optional<HexapodResult> hexapod;
  std::vector<RankDecision> rank_margins;
  bool ill_conditioned = false;
  std::optional<CapacityResult> capacity;  ///< when the file gives a load or task rates
  CountingEstimate counting;
  Verdict verdict;
  Kinematics dimensionless;               ///< the paper's quantities on the dimensionless problem (lengths / L)

  // The counts of the faulted kinematics (`dimensionless`), read from it.
  int joints() const { return static_cast<int>(dimensionless.joint_names.size()); }
  int active() const { return static_cast<int>(dimensionless.active_ids.size()); }
  int passive() const { return static_cast<int>(dimensionless.passive_ids.size()); }
  int constraints() const { return dimensionless.constraints(); }
  bool stable() const { return dimensionless.stable; }
  int dof() const { return dimensionless.dof; }
  int redundant_constraints() const { return dimensionless.redundant_constraints; }
  int case_number() const { return dimensionless.case_number; }
  /// Eq. (18), (20): the redundant internal force's dimension (τ_η, = redundant
  /// constraints) and the dependent constraints' (N(J_Cᵀ)); resolvable when the latter is 0.
  int internal_redundant_dimension() const { return dimensionless.redundant_constraints; }
  int internal_dependent_dimension() const { return dimensionless.dependent_constraints; }
  bool internal_force_resolvable() const { return dimensionless.dependent_constraints == 0; }
};

/// The kinematics by the method in `options` (fast per-chain path or dense paper form).
Kinematics Solve(const Mechanism& mechanism, const FaultedState& state, const Options& options);

/// Analyses `mechanism` with `faults` (and, for comparison, without).
/// Throws InputError when the fault set contradicts itself.
Analysis Analyze(const Mechanism& mechanism, const FaultSet& faults, const Options& options = {});

}  // namespace ocmb
