#pragma once
/// Per control cycle after faults: the model apart from the data (Pinocchio's
/// habit). A Controller keeps the model (the mechanism as given, the task rows,
/// the reference) and owns the data a pose or a fault changes; every cycle a
/// controller calls
///
///   controller.SetPose(pose);                    // hexapods: the joints move in place
///   const ocmb::CycleMaps& c = controller.Evaluate();
///   theta_dot = c.command_map * x_dot;           // θ̇_a = T (S J̄)⁺ ẋ
///
/// with no heap allocation once warm (tests/unit/analysis/alloc_test.cpp), in a few
/// microseconds (scripts/bench: controller_cycle_us).
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <vector>

#include "ocmb/analysis/set_evaluator.hpp"
#include "ocmb/model/hexapod.hpp"

namespace ocmb {

/// One cycle's maps in file units (angles in rad; rows of T: the active joints
/// in chain order, as Kinematics lists them):
/// - θ̇_a = T_file θ̄̇ honours the constraints (T_file's columns orthonormal in
///   the physical actuator rates; any orthonormal basis: T Tᵀ, J̄ Tᵀ and the
///   command map do not depend on it), V = J̄_file θ̄̇ (paper eq. 9, 10);
/// - command_map = T (S J̄)⁺: actuator rates for a task velocity ẋ in the task
///   rows' order (n_a × |S|);
/// - M: for hexapods the inverse Jacobian rows (eq. 29) of the struts whose
///   actuator is active, in T's row order (M J̄ = T, eq. 32).
struct CycleMaps {
  bool stable = false;
  int dof = 0, task_rank = 0;
  /// DecideVerdict at the current configuration (as `ocmb analyze`): the kinematic
  /// criteria, the stroke at the pose and, when the file gives them, the load and
  /// the rates (the rates when the controller's task rows are the file's task).
  VerdictStatus status = VerdictStatus::kNotTolerated;
  std::optional<bool> within_stroke;        ///< hexapods with a stroke: every strut within it
  double load_utilization = 0, rate_utilization = 0;  ///< when judged (docs/capacity.md)
  MatrixXd T_file, Jbar_file, SJbar_file, command_map, M;
};

/// The model apart from the data (Pinocchio's Model/Data): the model, fixed at
/// construction, is the mechanism as given (never edited), the task rows, the
/// options and the task reference; the data, which every cycle changes, is
/// the configuration (the joints at the current pose), the fault state and the
/// maps.
class Controller {
 public:
  /// Copies `model`. `task_rows` are task coordinate indices (0..5 for rx ry rz
  /// x y z) in the order the command map's columns take; empty: the file's
  /// task, or all six. Throws InputError when the fault set contradicts itself.
  Controller(const Mechanism& model, const FaultSet& faults, std::vector<int> task_rows = {},
             const Options& options = {});
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// The mechanism as given: the configuration it started from.
  const Mechanism& model() const { return model_; }
  const std::vector<int>& task_rows() const { return rows_; }

  /// Hexapods: moves the configuration to `pose` (base frame; rpy in rad),
  /// joints and all, in place. Throws InputError for another mechanism or a
  /// strut of zero length.
  void SetPose(const Pose& pose);
  /// General chains: the configuration to edit (the axes and points where it
  /// changed), then call Refresh().
  Mechanism& configuration() { return configuration_; }
  const Mechanism& configuration() const { return configuration_; }
  void Refresh();
  /// A new fault state (a fault detected in flight); allocates. Throws
  /// InputError when the set contradicts itself.
  void SetFaults(const FaultSet& faults);

  /// The maps at the current configuration and fault state. The reference
  /// stays valid until the next call.
  const CycleMaps& Evaluate();

 private:
  void ListActives();
  void UpdatePhysical();  // the reference's stroke and load at the current configuration

  // The model.
  const Mechanism model_;
  const std::optional<HexapodSpec> spec_;
  const std::vector<int> rows_;
  // The data.
  Mechanism configuration_;               // the analyzer refers to it: declared before it
  FaultedState state_;
  std::vector<bool> prismatic_;           // per active joint
  std::vector<int> active_struts_;        // hexapods: the strut of each active joint
  SetEvaluator analyzer_;
  TaskReference reference_;
  SetMaps dimensionless_;
  CycleMaps maps_;
};

}  // namespace ocmb
