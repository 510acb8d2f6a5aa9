#pragma once
/// Per control cycle after faults: the model apart from the data (Pinocchio's
/// habit). A Controller keeps the model (the mechanism, its fault set, the task
/// rows) and owns what a pose changes; every cycle a controller calls
///
///   controller.SetPose(pose);                    // hexapods: the joints move in place
///   const ocmb::CycleMaps& c = controller.Evaluate();
///   theta_dot = c.command_map * x_dot;           // θ̇_a = T (S J̄)⁺ ẋ
///
/// with no heap allocation once warm (tests/alloc_test.cpp), in a few
/// microseconds (scripts/bench: controller_cycle_us).
#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <vector>

#include "ocmb/kinematics/fast.hpp"
#include "ocmb/kinematics/hexapod.hpp"

namespace ocmb {

/// One cycle's maps in file units (angles in rad; rows of T: the active joints
/// in chain order, as Kinematics lists them):
/// - θ̇_a = T θ̄̇ honours the constraints (T's columns orthonormal in the
///   physical actuator rates; any orthonormal basis: T Tᵀ, J̄ Tᵀ and the
///   command map do not depend on it), V = J̄ θ̄̇ (paper eq. 9, 10);
/// - command_map = T (S J̄)⁺: actuator rates for a task velocity ẋ in the task
///   rows' order (n_a × |S|);
/// - M: for hexapods the inverse Jacobian rows (eq. 29) of the struts whose
///   actuator is active, in T's row order (M J̄ = T, eq. 32).
struct CycleMaps {
  bool stable = false;
  int dof = 0, task_rank = 0;
  VerdictStatus status = VerdictStatus::kNotTolerated;  ///< kinematic: without the stroke, load or rates
  MatrixXd T, Jbar, SJbar, command_map, M;
};

class Controller {
 public:
  /// Copies `mechanism`: the controller moves its own copy. `task_rows` are
  /// task coordinate indices (0..5 for rx ry rz x y z) in the order the command
  /// map's columns take; empty: the file's task, or all six. Throws
  /// InputError when the fault set contradicts itself.
  Controller(const Mechanism& mechanism, const FaultSet& faults, std::vector<int> task_rows = {},
             const Options& options = {});
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// Hexapods: moves the payload to `pose` (base frame; rpy in rad), joints and
  /// all, in place. Throws InputError for another mechanism or a strut of zero length.
  void SetPose(const Pose& pose);
  /// General chains: edit mechanism()'s axes and points where the configuration
  /// changed, then call Refresh().
  Mechanism& mechanism() { return *mechanism_; }
  void Refresh();

  /// The maps at the current pose. The reference stays valid until the next call.
  const CycleMaps& Evaluate();

  const std::vector<int>& task_rows() const { return rows_; }

 private:
  std::unique_ptr<Mechanism> mechanism_;  // a stable address: the analyzer refers to it
  std::optional<HexapodSpec> spec_;
  FaultedState state_;
  std::vector<int> rows_;
  std::vector<bool> prismatic_;           // per active joint
  std::vector<int> active_struts_;        // hexapods: the strut of each active joint
  FastAnalyzer analyzer_;
  TaskReference reference_;
  FastAnalyzer::Maps dimensionless_;
  CycleMaps maps_;
};

}  // namespace ocmb
