#pragma once
/// The per-chain reciprocal-wrench route: the same invariants as SolveDense
/// (paper §2, constraint_jacobian.hpp) from per-chain reciprocal wrenches
/// instead of the stacked 6(k−1)-row J_C.
///
/// Chain i with non-stuck passive columns J_ip admits a payload twist V for
/// actuator rates θ̇_ia iff W_i (V − J_ia θ̇_ia) = 0, where the rows of W_i span
/// N(J_ipᵀ) (the wrenches the passive joints transmit). Stacking W V = B θ̇_a:
///   stable            ⇔ rank W = 6 (else N(W) is the unactuated task motion)
///   T                 = ᴿ[ᴸW̃ B; E_stuck]    (feasible actuator rates)
///   J̄                 = W⁺ B T
/// so every rank decision is on a matrix with 6 columns or n_a columns, and a
/// fault changes only its own chain's W_i, B_i (cached per chain and local state).
///
/// Decide makes a fault set's rank decisions only (what a scan needs); what they
/// mean for the task, the capacity and the verdict is judged above, by the
/// SetEvaluator (analysis/set_evaluator.hpp).
#include <Eigen/Dense>
#include <cstdint>
#include <memory>
#include <vector>

#include "ocmb/kinematics/kinematics.hpp"

namespace ocmb {

class ReciprocalWrenchSolver {
 public:
  /// Keeps a reference to `mechanism`, which must outlive the solver.
  ReciprocalWrenchSolver(const Mechanism& mechanism, const Options& options);

  /// The invariants of SolveDense (J_T and J_C are left empty; J = W⁺ B).
  Kinematics Solve(const FaultedState& state);

  /// One fault set's rank decisions on the dimensionless problem: the same as
  /// Solve's, without names, bases or the resolvability test.
  struct Decision {
    bool stable = false;
    int dof = 0, redundant_constraints = 0;
    int task_rank = 0;  ///< rank of S J̄, S the task rows
    /// Π of S J̄'s first `volume_rank` semi-axes when task_rank ≥ volume_rank,
    /// else 0 (the empty product 1 when both are 0).
    double task_manipulability = 0;
    bool ill_conditioned = false;
    /// Π of J̄'s `dof` largest singular values (1 when dof = 0): VelocityVolume (manipulability.hpp).
    double velocity_volume = 1;
  };
  /// kAuto takes the certified QR routes when every decision is clearly away from
  /// its threshold, else the SVD route; kSvd always takes the SVD route (for tests).
  enum class Route { kAuto, kSvd };
  /// What Decide keeps of the set besides its ranks: J̄ and the unactuated motion
  /// (kRanks); T too (kT: a capacity check); or all three within the stack's
  /// 48 × 48 (kStackMaps: a caller that copies them out, as the controller).
  enum class Keep { kRanks, kT, kStackMaps };
  /// Decides `state` with S = `task_rows` (task coordinate indices) on the stack
  /// or, beyond it, by the chain route. False when neither can (too large for
  /// the stack, and not certified by the chains): then Solve the set.
  bool Decide(const FaultedState& state, const std::vector<int>& task_rows, int volume_rank, Route route, Keep keep,
              Decision& decision);
  /// The last decided set's maps, dimensionless: T (n_a × n̄, orthonormal; when
  /// kept), J̄ (6 × n̄) and the unactuated motion (6 × u, orthonormal). Valid
  /// until the next Decide.
  Eigen::Ref<const MatrixXd> T() const;
  Eigen::Ref<const MatrixXd> Jbar() const;
  Eigen::Ref<const MatrixXd> unactuated() const;
  /// The last decided set's actuators, T's rows in order: chain, axis within the
  /// chain, and whether the actuator is stuck.
  struct ActiveAxis {
    int chain = 0, axis = 0;
    bool stuck = false;
  };
  const std::vector<ActiveAxis>& active_axes() const;

  /// How many Decide calls each route decided (the benchmark reports the share);
  /// a call that returns false counts as the SVD route's (the caller solves the set).
  std::uint64_t clear_evaluations() const;
  std::uint64_t svd_evaluations() const;

  const Mechanism& mechanism() const;
  const Options& options() const;

  /// After the mechanism moved in place (SetHexapodPose, or a chain's axes and
  /// points edited where its configuration changed): recomputes the chain
  /// Jacobians; cached chain variants are redone in place when next used. No
  /// heap allocation for chains of one active joint (hexapod struts).
  void Refresh();

  ~ReciprocalWrenchSolver();
  ReciprocalWrenchSolver(ReciprocalWrenchSolver&&) noexcept;
  ReciprocalWrenchSolver& operator=(ReciprocalWrenchSolver&&) noexcept;

 private:
  class Impl;  // per-chain variants, caches and stack scratch (src/core/kinematics/reciprocal_wrench_impl.hpp)
  std::unique_ptr<Impl> impl_;
};

}  // namespace ocmb
