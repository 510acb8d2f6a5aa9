#pragma once
/// The fast path: the same invariants as SolveDense (paper §2) from per-chain
/// reciprocal wrenches instead of the stacked 6(k−1)-row J_C.
///
/// Chain i with non-stuck passive columns J_ip admits a payload twist V for
/// actuator rates θ̇_ia iff W_i (V − J_ia θ̇_ia) = 0, where the rows of W_i span
/// N(J_ipᵀ) (the wrenches the passive joints transmit). Stacking W V = B θ̇_a:
///   stable            ⇔ rank W = 6 (else N(W) is the unactuated task motion)
///   T                 = ᴿ[ᴸW̃ B; E_stuck]    (feasible actuator rates)
///   J̄                 = W⁺ B T
/// so every rank decision is on a matrix with 6 columns or n_a columns, and a
/// fault changes only its own chain's W_i, B_i (cached per chain and local state).
#include <Eigen/Dense>
#include <cstdint>
#include <memory>
#include <vector>

#include "ocmb/kinematics/kinematics.hpp"
#include "ocmb/faults/task.hpp"

namespace ocmb {

class FastAnalyzer {
 public:
  /// Keeps a reference to `mechanism`, which must outlive the analyzer.
  FastAnalyzer(const Mechanism& mechanism, const Options& options);

  /// The invariants of SolveDense (J_T and J_C are left empty; J = W⁺ B).
  Kinematics Solve(const FaultedState& state);

  /// What a scan needs of one fault set, without names, bases or the
  /// resolvability test: the same decisions as Solve + EvaluateTask + DecideVerdict.
  struct Figures {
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
  /// kAuto takes the certified QR route when every decision is clearly away from
  /// its threshold, else the SVD route; kSvd always takes the SVD route (for tests).
  enum class Route { kAuto, kSvd };
  /// The maps behind the figures, on the dimensionless problem and the stack:
  /// T (n_a × n̄, orthonormal), J̄ (6 × n̄) and the unactuated motion (6 × u).
  struct Maps {
    using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 48, 48>;
    Matrix T, Jbar, unactuated;
  };
  /// `maps`, when given, receives T, J̄ and the unactuated motion of the set.
  Figures Evaluate(const FaultedState& state, const TaskReference& reference, Route route = Route::kAuto,
                   Maps* maps = nullptr);

  /// MakeTaskReference (task.hpp) of the nominal mechanism, from Evaluate's
  /// figures (the nominal DOF, task rank and manipulability) instead of a full
  /// Solve: rows `rows` (empty: the file's task, or all six), with the file's
  /// load, rates and the stroke at the pose when `physical`.
  TaskReference Reference(const std::vector<int>& rows = {}, bool physical = true);

  /// How many Evaluate calls each route decided (the benchmark reports the share).
  std::uint64_t clear_evaluations() const;
  std::uint64_t svd_evaluations() const;

  const Mechanism& mechanism() const;

  /// After the mechanism moved in place (SetHexapodPose, or a chain's axes and
  /// points edited where its configuration changed): recomputes the chain
  /// Jacobians; cached chain variants are redone in place when next used. No
  /// heap allocation for chains of one active joint (hexapod struts).
  void Refresh();

  ~FastAnalyzer();
  FastAnalyzer(FastAnalyzer&&) noexcept;
  FastAnalyzer& operator=(FastAnalyzer&&) noexcept;

 private:
  class Impl;  // per-chain variants, caches and stack scratch (src/core/kinematics/fast_impl.hpp)
  std::unique_ptr<Impl> impl_;
};

/// Evaluate's figures from a full solution `k` (SolveDense, or FastAnalyzer::Solve
/// for large mechanisms): EvaluateTask, the capacity when the reference asks for
/// it, DecideVerdict. The one place the general path turns kinematics into figures.
FastAnalyzer::Figures FiguresOf(const Mechanism& m, const FaultedState& state, const Kinematics& k,
                                const TaskReference& reference, double rank_tol);

}  // namespace ocmb
