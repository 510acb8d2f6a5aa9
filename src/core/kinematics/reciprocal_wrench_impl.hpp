#pragma once
// ReciprocalWrenchSolver's insides (include/ocmb/kinematics/reciprocal_wrench.hpp):
// per-chain variants cached per local fault state, and the stack scratch Decide works on.
#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/numerics/small_qr.hpp"
#include "ocmb/kinematics/reciprocal_wrench.hpp"

namespace ocmb {

/// The present chains stacked for Solve: W V = B θ̇_a (each chain's W_i (V − J_ia θ̇_ia) = 0),
/// the stuck actuators' columns, and W_all (rows spanning N(J_i'ᵀ)) for resolvability.
struct StackedChains {
  MatrixXd W, B, W_all;
  std::vector<int> stuck_actives;
  RankDecision passive;   ///< the worst chain's J_ip margins
  int free_dims = 0;      ///< Σ dim N(J_i')
  int chains = 0;
  double active_norm = 0; ///< max ‖J_ia‖: the scale of B = W J_a
};

/// At most six orthonormal rows of R⁶, without a heap allocation: a chain's W_i.
using PassiveBasis = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6>;

/// The clear route's task step (reciprocal_wrench_stack.cpp): DOF = rank J̄ and rank S J̄ with
/// the task manipulability (Decision::task_manipulability), each decided only when clear of
/// the band; σ_min(W) bounded below by `sigma_W` and above by `sigma_W_upper`. False when not clear.
bool ClearTask(const small::SixRows& Jbar, double sigma_W, double sigma_W_upper, const std::vector<int>& task_rows,
               int volume_rank, double active_norm, double keep, double drop, ReciprocalWrenchSolver::Decision& d);

class ReciprocalWrenchSolver::Impl {
 public:
  Impl(const Mechanism& mechanism, const Options& options);
  Kinematics Solve(const FaultedState& state);
  bool Decide(const FaultedState& state, const std::vector<int>& task_rows, int volume_rank, Route route, Keep keep,
              Decision& d);
  using Basis = PassiveBasis;

  /// After the mechanism moved in place (SetHexapodPose, or a chain's axes and
  /// points edited where its configuration changed): recomputes the chain
  /// Jacobians; cached chain variants are redone in place when next used. No
  /// heap allocation for chains of one active joint (hexapod struts).
  void Refresh();

  /// One chain under one local fault state.
  struct Variant {
    Basis W;                        ///< (6−r)×6, orthonormal rows spanning N(J_ipᵀ)
    MatrixXd B;                     ///< W J_ia, columns: the chain's actives in order
    double active_norm = 0;         ///< ‖J_ia‖: with ‖W‖ = 1, the scale of B (product rule)
    std::vector<int> active_axes;   ///< chain-local indices of the (still) active axes
    std::vector<int> stuck_slots;   ///< positions in active_axes of the stuck actuators
    std::vector<int> passive_axes;  ///< non-stuck passive axes: the columns of J_ip
    /// Rank of J_ip; when a QR certificate decided it (clear of the ill-conditioned
    /// band), the margins are the SVD's only once Complete has run.
    RankDecision rank_passive;
    bool exact_margins = false;
    // Solve only (Complete): the resolvability pieces.
    bool complete = false;
    std::uint64_t generation = 0;   ///< the pose (Refresh count) it was computed at
    MatrixXd W_all;                 ///< rows spanning N(J_i'ᵀ), J_i' = every non-stuck column
    int free_axes = 0;              ///< non-stuck axes
    int free_rank = 0;              ///< rank J_i'
    /// The chain route's factors of this variant's [B W] (reciprocal_wrench_chains.cpp), made
    /// there on first use at each pose: a scan factors a chain once, not once a set.
    struct ChainFactors {
      using Rows = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6>;
      bool made = false;
      bool usable = false;            ///< B_i and B_iF of full column rank
      double sigma = 0;               ///< 1/‖R_i⁻¹‖_F ≤ σ_min(B_i), B_i = Q_i R_i
      Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();  ///< g_iᵀg_i, g_i = Q_iᵀ W_i
      Rows G_S;                       ///< per stuck actuator its row of H̃ᵀ G R_W
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> HtH;  ///< H̃ᵀH̃ among them
      double D_min = 1;               ///< min(1, their D_j = ‖e_jᵀ R_i⁻¹‖)
      Rows rates;                     ///< a rows: θ̇_j = rates.row(j) V (0 for the stuck)
      Rows constraints;               ///< U⊥ᵀ W_i: the rows V must satisfy
    };
    mutable ChainFactors chain_factors;
    bool IsStuck(int slot) const {
      return std::find(stuck_slots.begin(), stuck_slots.end(), slot) != stuck_slots.end();
    }
  };
  Variant& ChainVariant(int chain, const std::vector<bool>& stuck, const std::vector<bool>& active);
  Variant MakeVariant(int chain, const std::vector<bool>& stuck, const std::vector<bool>& active) const;
  void FillVariant(int chain, const std::vector<bool>& stuck, const std::vector<bool>& active, Variant& v) const;
  /// The pose-dependent part of a variant (W, B, the rank of J_ip) from J_i, its axes kept.
  void FactorVariant(int chain, Variant& v) const;
  StackedChains Stack(const FaultedState& state);
  /// Fills what only Solve reports: the SVD's passive margins and J_i'.
  void Complete(int chain, Variant& variant) const;

  /// Gathers the present chains' variants into WB_ = [W B] (and the stuck
  /// actuators); false when the mechanism is too large for the stack matrices.
  bool Assemble(const FaultedState& state);
  // The routes of Decide (reciprocal_wrench_stack.cpp), on the assembled WB_; each
  // keeps the set's maps.
  bool DecideClear(const std::vector<int>& task_rows, int volume_rank, Keep keep, Decision& d);
  /// Beyond the stack, when every present chain's actuators move the payload
  /// (struts, fingers, arms): the same certified decisions in O(n) (reciprocal_wrench_chains.cpp).
  bool DecideByChains(const std::vector<int>& task_rows, int volume_rank, Decision& d);
  /// A variant's chain-route factors, made on first use at each pose (reciprocal_wrench_chains.cpp).
  using ChainFactors = Variant::ChainFactors;
  static const ChainFactors& MadeFactors(const Variant& v);
  /// The chain route's exact count of the eigenvalues of AᵀA below μ; −1 when unsure.
  Eigen::Index CountBelow(const Eigen::Matrix<double, 6, 6>& R_W_inverse, double mu) const;
  /// σ_{k+1}(A) certified above the ill-conditioned band by such counts.
  bool KeptByCount(const Eigen::Matrix<double, 6, 6>& R_W_inverse, Eigen::Index k, double threshold) const;
  void DecideBySvd(const std::vector<int>& task_rows, int volume_rank, Decision& d);
  /// Nothing holds the payload: unstable, only the stuck actuators constrain.
  void DecideHeldByNothing(int volume_rank, Decision& d);

  const Mechanism& mechanism_;
  Options options_;
  // Scratch reused across calls (a scan calls Decide millions of times).
  std::vector<const Variant*> variants_;
  std::vector<int> stuck_actives_;
  std::vector<ActiveAxis> active_axes_;  ///< the assembled actives, T's rows
  double active_norm_ = 0;
  bool passive_ill_ = false;
  static constexpr int kMaxStack = 48;  ///< rows and columns of the fixed-capacity matrices
  /// From this many present chains the chain route is tried first: measured, it costs
  /// less than the stack from about 20 struts on (docs/performance.md).
  static constexpr int kChainRouteFrom = 20;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStack, kMaxStack> WB_;
  int rows_ = 0, actives_ = 0;  ///< WB_ is rows_ × (6 + actives_)
  std::vector<MatrixXd> J_;  ///< per chain, dimensionless
  std::vector<bool> strut_shape_;  ///< per chain: HasStrutShape (strut_basis.hpp)
  std::vector<std::unordered_map<std::uint64_t, Variant>> cache_;
  std::vector<Variant> uncached_;  ///< per chain: the variant of a chain of more than 32 axes
  std::vector<std::uint64_t> last_key_;  ///< per chain: the last cached variant looked up
  std::vector<Variant*> last_variant_;
  // The last decided set's maps: on the stack, or T from the chain route on the heap.
  small::Matrix T_;
  small::SixRows Jbar_;
  small::SixCols unactuated_;
  MatrixXd T_chains_;
  bool T_from_chains_ = false;
  std::uint64_t clear_evaluations_ = 0, svd_evaluations_ = 0;
  std::uint64_t generation_ = 0;  ///< Refresh count
};

}  // namespace ocmb
