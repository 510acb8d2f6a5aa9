// FastAnalyzer::Evaluate: the figures a scan needs of one fault set.
//
// Two routes to the same decisions. The clear route decides each rank of the
// chain (W, [ᴸW̃ B; E], J̄, S J̄) from a thin QR factorisation (pivoted where a
// rank drop is possible) and accepts it only when the kept singular values lie
// above, and the dropped ones below, the ill-conditioned band [tol/1e3, tol·1e3]
// (relative to the decision's scale) by a factor 2 (kClearOfBand, linalg.hpp). Such a decision cannot differ
// from the SVD's, so the figures are the SVD route's, at a fraction of the cost.
// When any bound fails (a value near a threshold, or a shape the route does not
// handle) the SVD route decides.
//
// The bounds: for X P = Q [R11 R12; 0 X22] (or the same of Xᵀ when X is wide),
// σ_r(X) ≥ σ_min(R11) ≥ 1/‖R11⁻¹‖_F and σ_{r+1}(X) ≤ ‖X22‖_F; each scale is
// bounded on the conservative side (‖W‖_F ≥ ‖W‖₂; σ_min(W) between 1/‖R⁻¹‖_F and
// min |R_ii| for the product rule's ‖J_a‖ / σ_min(W)).
#include <algorithm>
#include <cmath>

#include "ocmb/error.hpp"
#include "ocmb/kinematics/manipulability.hpp"
#include "fast_impl.hpp"
#include "small_qr.hpp"
#include "small_svd.hpp"

namespace ocmb {

namespace {

using small::Index;

using Order = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, small::kMax, 1>;

// The rank of X when the decision is clear: every kept σ above `keep`, every
// dropped σ below `drop`. Full rank is tried first with an unpivoted QR
// (σ_min ≥ 1/‖R⁻¹‖_F), then a pivoted one, X P = Q [R11 R12; 0 X22], bounds
// σ_r ≥ 1/‖R11⁻¹‖_F and σ_{r+1} ≤ ‖X22‖_F. −1 when neither is clear. X or Xᵀ,
// whichever is tall, is factored in a `Work` matrix; `product` gets Π σ_i at
// full rank.
template <class Work, class M>
int ClearRank(const M& X, double keep, double drop, double* product = nullptr) {
  const Index k = std::min(X.rows(), X.cols());
  if (k == 0) {
    if (product) *product = 1;  // the empty product
    return 0;
  }
  const bool tall = X.rows() >= X.cols();
  Work Y = tall ? Work(X) : Work(X.transpose()), R_inverse;
  small::Vector tau;
  small::FactorColumns(Y, k, tau);
  if (small::InvertTriangle(Y, k, R_inverse) > keep) {
    if (product) *product = small::TriangleDeterminant(Y, k);
    return static_cast<int>(k);
  }
  Y = tall ? Work(X) : Work(X.transpose());
  Order order;
  double rest = 0;
  const Index r = small::FactorPivoted(Y, drop, tau, order, &rest);
  if (!(rest < drop) || (r > 0 && !(small::InvertTriangle(Y, r, R_inverse) > keep))) return -1;
  if (product) *product = small::TriangleDeterminant(Y, r);
  return static_cast<int>(r);
}

}  // namespace

FastAnalyzer::Figures FastAnalyzer::Impl::Evaluate(const FaultedState& state, const TaskReference& reference,
                                             Route route, Maps* maps) {
  Figures f;
  const bool stacked = Assemble(state);
  if (route == Route::kAuto && (!stacked || static_cast<int>(variants_.size()) >= kChainRouteFrom) &&
      EvaluateByChains(reference, f, maps)) {
    ++clear_evaluations_;
    return f;
  }
  if (!stacked) {
    ++svd_evaluations_;
    return EvaluateLarge(state, reference, maps);
  }
  if (rows_ == 0) {  // nothing holds the payload: unstable, only the stuck actuators constrain
    ++clear_evaluations_;
    const Index stuck = static_cast<Index>(stuck_actives_.size());
    f.redundant_constraints = static_cast<int>(stuck);
    f.ill_conditioned = passive_ill_;
    // T: the actuators that are not stuck; J̄ = 0 (W⁺ = 0), every twist unactuated.
    small::Matrix T = small::Matrix::Zero(actives_, actives_ - stuck);
    for (Index a = 0, j = 0; a < actives_; ++a)
      if (std::find(stuck_actives_.begin(), stuck_actives_.end(), a) == stuck_actives_.end()) T(a, j++) = 1;
    const small::SixRows Jbar = small::SixRows::Zero(6, actives_ - stuck);
    Finish(f, reference.nominal_rank == 0 ? 1.0 : 0.0, reference, T, Jbar, small::SixCols::Identity(6, 6), maps);
    return f;
  }
  if (route == Route::kAuto && EvaluateClear(reference, f, maps)) {
    ++clear_evaluations_;
    return f;
  }
  ++svd_evaluations_;
  return EvaluateBySvd(reference, maps);
}

TaskReference FastAnalyzer::Impl::Reference(const std::vector<int>& rows, bool physical) {
  const FaultedState nominal = ApplyFaults(mechanism_, {});
  return MakeTaskReference(
      mechanism_,
      [&](const TaskReference& provisional) {
        TaskReference ref = provisional;
        ref.capacity = {};  // the nominal figures need no capacity
        ref.within_stroke.reset();
        const Figures f = Evaluate(nominal, ref);
        return NominalTaskFigures{f.dof, f.task_rank, f.manipulability_ratio};  // over a nominal manipulability of 1
      },
      rows, physical);
}

namespace {

// What the clear route carries from one step to the next, on the stack.
struct ClearSteps {
  small::Vector tau;
  small::SixRows J;                 // eq. (6): J = W⁺ B (dimensionless)
  small::Matrix A;                  // [ᴸW̃ B; E]: the constraints on θ̇_a (eq. 7)
  small::SixCols unactuated = small::SixCols(6, 0);  // N(W), orthonormal
  double sigma_W = 0, sigma_W_upper = 0;  // σ_min(W) bounded below and above
  small::Matrix T;                  // eq. (9), (25)
  small::SixRows Jbar;              // eq. (10)
};

// Stability and J = W⁺ B (paper eq. 6, 13 on the stacked W V = B θ̇_a): W of full
// column rank (stable; its left null space adds rows to A) or of full row rank
// (p < 6: unstable, N(W) the unactuated motion). False when not clear.
bool ClearW(const small::Matrix& WB, Index p, Index n_a, Index stuck, double keep, ClearSteps& c) {
  const double norm_W = WB.leftCols(6).norm();  // Frobenius ≥ spectral
  small::SixCols R_inverse;
  c.J.resize(6, n_a);
  if (p >= 6) {
    small::Matrix X = WB;  // [W B] → [R Q₁ᵀB; 0 Q₂ᵀB]
    small::FactorColumns(X, 6, c.tau);
    c.sigma_W = small::InvertTriangle(X, 6, R_inverse);
    if (!(c.sigma_W > keep * norm_W)) return false;
    c.sigma_W_upper = X.diagonal().head(6).cwiseAbs().minCoeff();
    c.J.noalias() = R_inverse.lazyProduct(X.block(0, 6, 6, n_a));
    c.A.resize(p - 6 + stuck, n_a);
    c.A.topRows(p - 6) = X.bottomRightCorner(p - 6, n_a);  // ᴸW̃ B, rows in the basis Q₂
  } else {
    small::SixRows X = WB.leftCols(6).transpose();  // Wᵀ = Q R, so W⁺ = Q R⁻ᵀ
    small::FactorColumns(X, p, c.tau);
    c.sigma_W = small::InvertTriangle(X, p, R_inverse);
    if (!(c.sigma_W > keep * norm_W)) return false;
    c.sigma_W_upper = X.diagonal().head(p).cwiseAbs().minCoeff();
    c.J.setZero();
    c.J.topRows(p).noalias() = R_inverse.transpose().lazyProduct(WB.rightCols(n_a));
    small::MultiplyQ(X, p, c.tau, c.J);
    c.unactuated.setZero(6, 6 - p);  // the last 6 − p columns of Q
    c.unactuated.bottomRows(6 - p).setIdentity();
    small::MultiplyQ(X, p, c.tau, c.unactuated);
    c.A.resize(stuck, n_a);
  }
  return true;
}

// T = ᴿ[ᴸW̃ B; E] and J̄ = J T (eq. 9, 10, 25): a pivoted QR of Aᵀ spans A's row
// space with Q's first r columns, so T is the rest of Q. T itself only when
// `want_T` (capacity, maps); J̄ always. False when the rank of A is not clear.
bool ClearT(const std::vector<int>& stuck_actives, double scale_A, double keep, double drop, bool want_T,
            ClearSteps& c, int* redundant) {
  const Index n_a = c.J.cols(), stuck = static_cast<Index>(stuck_actives.size());
  c.A.bottomRows(stuck).setZero();
  for (Index s = 0; s < stuck; ++s) c.A(c.A.rows() - stuck + s, stuck_actives[static_cast<size_t>(s)]) = 1.0;
  if (c.A.rows() == 0) {
    c.Jbar = c.J;
    c.T.setIdentity(n_a, n_a);
    return true;
  }
  small::Matrix Y = c.A.transpose(), A_R_inverse;
  Order order;
  double rest = 0;
  const Index r = small::FactorPivoted(Y, drop * scale_A, c.tau, order, &rest);
  if (!(rest < drop * scale_A)) return false;
  if (r > 0 && !(small::InvertTriangle(Y, r, A_R_inverse) > keep * scale_A)) return false;
  small::MultiplyByQ(Y, r, c.tau, c.J);  // J Q
  c.Jbar = c.J.rightCols(n_a - r);
  *redundant = static_cast<int>(r);
  if (want_T) {  // the last n_a − r columns of Q
    c.T.setZero(n_a, n_a - r);
    c.T.bottomRows(n_a - r).setIdentity();
    small::MultiplyQ(Y, r, c.tau, c.T);
  }
  return true;
}

}  // namespace

// DOF = rank J̄ (eq. 10) and rank S J̄ with the task manipulability, against the
// product rule's scale ‖J_a‖ ‖W⁺‖ bounded both ways. False when not clear.
bool ClearTask(const small::SixRows& Jbar, double sigma_W, double sigma_W_upper, const TaskReference& reference,
               double active_norm, double keep, double drop, FastAnalyzer::Figures& f, double* manipulability) {
  const Index n_bar = Jbar.cols(), task_rows = static_cast<Index>(reference.rows.size());
  const double scale_J = active_norm / sigma_W, scale_J_lower = active_norm / sigma_W_upper;
  *manipulability = reference.nominal_rank == 0 ? 1.0 : 0.0;
  if (n_bar == 0) return true;
  f.dof = ClearRank<small::SixCols>(Jbar, keep * scale_J, drop * scale_J_lower, &f.velocity_volume);
  if (f.dof < 0) return false;
  if (f.dof < std::min<Index>(6, n_bar))  // rank-deficient: |det R11| is not Π σ
    f.velocity_volume = small::Svd(small::Matrix(Jbar)).singularValues().head(f.dof).prod();
  small::SixRows SJbar(task_rows, n_bar);
  for (Index i = 0; i < task_rows; ++i) SJbar.row(i) = Jbar.row(reference.rows[static_cast<size_t>(i)]);
  double product = 0;
  f.task_rank = ClearRank<small::SixCols>(SJbar, keep * scale_J, drop * scale_J_lower, &product);
  if (f.task_rank < 0) return false;
  const bool full = f.task_rank == std::min(task_rows, n_bar);
  if (f.task_rank == reference.nominal_rank && full) {
    *manipulability = product;
  } else if (f.task_rank >= reference.nominal_rank) {  // the first nominal_rank semi-axes only
    const small::Svd svd{small::Matrix(SJbar)};
    *manipulability = svd.singularValues().head(reference.nominal_rank).prod();
  }
  return true;
}

bool FastAnalyzer::Impl::EvaluateClear(const TaskReference& reference, Figures& f, Maps* maps) const {
  const double tol = options_.rank_tol;
  const double keep = kClearOfBand * tol, drop = tol / kClearOfBand;  // the ill-conditioned band's edges, with a factor 2
  const Index stuck = static_cast<Index>(stuck_actives_.size());
  ClearSteps c;
  if (!ClearW(WB_, rows_, actives_, stuck, keep, c)) return false;
  f.stable = rows_ >= 6;
  const double scale_A = std::max(active_norm_, stuck > 0 ? 1.0 : 0.0);
  const bool want_T = maps || reference.capacity.load || reference.capacity.rates;
  if (!ClearT(stuck_actives_, scale_A, keep, drop, want_T, c, &f.redundant_constraints)) return false;
  double manipulability = 0;
  if (!ClearTask(c.Jbar, c.sigma_W, c.sigma_W_upper, reference, active_norm_, keep, drop, f, &manipulability))
    return false;
  f.ill_conditioned = passive_ill_;
  Finish(f, manipulability, reference, c.T, c.Jbar, c.unactuated, maps);
  return true;
}

FastAnalyzer::Figures FiguresOf(const Mechanism& m, const FaultedState& state, const Kinematics& k,
                                const TaskReference& reference, double rank_tol) {
  const TaskFigures t = EvaluateTask(k, reference, rank_tol);
  FastAnalyzer::Figures f;
  f.stable = k.stable;
  f.dof = k.dof;
  f.redundant_constraints = k.redundant_constraints;
  f.task_rank = t.rank.rank;
  f.manipulability_ratio = t.manipulability_ratio;
  f.velocity_volume = VelocityVolume(k.Jbar, k.dof);
  std::optional<CapacityFigures> capacity;
  if (reference.capacity.load || reference.capacity.rates) {
    capacity = EvaluateCapacity(m, state, k, t, reference);
    f.load_utilization = capacity->load_utilization;
    f.rate_utilization = capacity->rate_utilization;
  }
  f.status = DecideVerdict(Criteria(k, t, reference, capacity ? &*capacity : nullptr));
  f.ill_conditioned = VerdictIllConditioned(k, t);
  return f;
}

FastAnalyzer::Figures FastAnalyzer::Impl::EvaluateLarge(const FaultedState& state, const TaskReference& reference,
                                                  Maps* maps) {
  // Large mechanisms: the general path (same decisions, heap allocated).
  const Kinematics k = Solve(state);
  const Figures f = FiguresOf(mechanism_, state, k, reference, options_.rank_tol);
  if (maps) {
    OCMB_DEMAND(k.T.rows() <= 48 && k.T.cols() <= 48);
    maps->T = k.T;
    maps->Jbar = k.Jbar;
    maps->unactuated = k.unactuated_task_motion;
  }
  return f;
}

using Small = small::Matrix;

FastAnalyzer::Figures FastAnalyzer::Impl::EvaluateBySvd(const TaskReference& reference, Maps* maps) const {
  const double tol = options_.rank_tol;
  Figures f;
  const Index rows = rows_, n_a = actives_;
  const Small W = WB_.leftCols(6), B = WB_.rightCols(n_a);
  Eigen::JacobiSVD<Small> svd_W(W, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const VectorXd sW = svd_W.singularValues();
  const RankDecision rank_W = DecideRank("unactuated_motion", "W", sW, sW(0), tol);
  const int r = rank_W.rank;
  f.stable = r == 6;

  // [ᴸW̃ B; E] and its null space T.
  const Index stuck = static_cast<Index>(stuck_actives_.size());
  Small A(rows - r + stuck, n_a);
  A.topRows(rows - r).noalias() = svd_W.matrixU().rightCols(rows - r).transpose() * B;
  A.bottomRows(stuck).setZero();
  for (Index s = 0; s < stuck; ++s) A(rows - r + s, stuck_actives_[s]) = 1.0;
  RankDecision rank_A;
  Eigen::JacobiSVD<Small> svd_A;
  if (A.rows() > 0) {
    svd_A.compute(A, Eigen::ComputeFullV);
    rank_A = DecideRank("constrained_actuators", "[L(W)*B; E]", svd_A.singularValues(),
                        std::max(active_norm_, stuck > 0 ? 1.0 : 0.0), tol);
  }
  f.redundant_constraints = rank_A.rank;
  const Index n_bar = n_a - rank_A.rank;

  // J̄ = W⁺ B T.
  Small J = svd_W.matrixU().leftCols(r).transpose() * B;
  J = sW.head(r).cwiseInverse().asDiagonal() * J;
  J = svd_W.matrixV().leftCols(r) * J;
  const Small T = rank_A.rank == 0 ? Small(Small::Identity(n_a, n_a)) : Small(svd_A.matrixV().rightCols(n_bar));
  Small Jbar = J * T;
  const double scale_J = r > 0 ? active_norm_ / sW[r - 1] : 0.0;
  RankDecision rank_Jbar, rank_task;
  if (n_bar > 0) {
    Eigen::JacobiSVD<Small> svd_Jbar(Jbar);
    rank_Jbar = DecideRank("dof", "Jbar", svd_Jbar.singularValues(), scale_J, tol);
    f.velocity_volume = svd_Jbar.singularValues().head(rank_Jbar.rank).prod();
  }
  f.dof = rank_Jbar.rank;

  // S J̄ for the task rows; manipulability from the kept semi-axes.
  Small SJbar(static_cast<Index>(reference.rows.size()), n_bar);
  for (size_t i = 0; i < reference.rows.size(); ++i) SJbar.row(i) = Jbar.row(reference.rows[i]);
  double manipulability = reference.nominal_rank == 0 ? 1.0 : 0.0;
  if (n_bar > 0) {
    Eigen::JacobiSVD<Small> svd_task(SJbar);
    const VectorXd s = svd_task.singularValues();
    rank_task = DecideRank("task", "S*Jbar", s, scale_J, tol);
    if (rank_task.rank >= reference.nominal_rank) {
      manipulability = 1;
      for (int i = 0; i < reference.nominal_rank; ++i) manipulability *= s[i];
    }
  }
  f.task_rank = rank_task.rank;
  f.ill_conditioned = passive_ill_ || rank_W.ill_conditioned || rank_A.ill_conditioned ||
                      rank_Jbar.ill_conditioned || rank_task.ill_conditioned;
  const Small unactuated = svd_W.matrixV().rightCols(6 - r);
  Finish(f, manipulability, reference, T, Jbar, unactuated, maps);
  return f;
}

void FastAnalyzer::Impl::Finish(Figures& f, double manipulability, const TaskReference& reference,
                          const Eigen::Ref<const MatrixXd>& T, const Eigen::Ref<const MatrixXd>& Jbar,
                          const Eigen::Ref<const MatrixXd>& unactuated, Maps* maps) const {
  f.manipulability_ratio = ManipulabilityRatio(f.stable, manipulability, reference);
  const bool available = TaskAvailable(reference, f.task_rank, f.dof);
  std::optional<CapacityFigures> capacity;
  if (reference.capacity.load || reference.capacity.rates) {
    capacity = EvaluateCapacity(T, Jbar, unactuated, slots_.data(), reference.capacity, reference.rows,
                                available && reference.given);
    f.load_utilization = capacity->load_utilization;
    f.rate_utilization = capacity->rate_utilization;
  }
  const VerdictCriteria c = Criteria(reference, f.stable, available, f.manipulability_ratio,
                                     capacity ? &*capacity : nullptr, f.ill_conditioned);
  f.status = DecideVerdict(c);
  if (maps) {
    maps->T = T;
    maps->Jbar = Jbar;
    maps->unactuated = unactuated;
  }
}

}  // namespace ocmb
