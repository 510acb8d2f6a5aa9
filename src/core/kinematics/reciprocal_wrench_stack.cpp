// ReciprocalWrenchSolver::Decide: the rank decisions a scan needs of one fault set.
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

#include "core/kinematics/reciprocal_wrench_impl.hpp"
#include "core/numerics/small_qr.hpp"
#include "core/numerics/small_svd.hpp"
#include "ocmb/error.hpp"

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

bool ReciprocalWrenchSolver::Impl::Decide(const FaultedState& state, const std::vector<int>& task_rows,
                                          int volume_rank, Route route, Keep keep, Decision& d) {
  T_from_chains_ = false;
  const bool stacked = Assemble(state);
  // Each route starts from a fresh Decision: one that is not clear leaves it half made.
  if (route == Route::kAuto && keep != Keep::kStackMaps &&
      (!stacked || static_cast<int>(variants_.size()) >= kChainRouteFrom) &&
      DecideByChains(task_rows, volume_rank, d = Decision{})) {
    ++clear_evaluations_;
    return true;
  }
  T_from_chains_ = false;
  if (!stacked) {  // the caller solves it: the SVD route, heap allocated
    ++svd_evaluations_;
    return false;
  }
  if (rows_ == 0) {
    ++clear_evaluations_;
    DecideHeldByNothing(volume_rank, d = Decision{});
    return true;
  }
  if (route == Route::kAuto && DecideClear(task_rows, volume_rank, keep, d = Decision{})) {
    ++clear_evaluations_;
    return true;
  }
  ++svd_evaluations_;
  DecideBySvd(task_rows, volume_rank, d = Decision{});
  return true;
}

void ReciprocalWrenchSolver::Impl::DecideHeldByNothing(int volume_rank, Decision& d) {
  const Index stuck = static_cast<Index>(stuck_actives_.size());
  d.redundant_constraints = static_cast<int>(stuck);
  d.ill_conditioned = passive_ill_;
  d.task_manipulability = volume_rank == 0 ? 1.0 : 0.0;
  // T: the actuators that are not stuck; J̄ = 0 (W⁺ = 0), every twist unactuated.
  T_.setZero(actives_, actives_ - stuck);
  for (Index a = 0, j = 0; a < actives_; ++a)
    if (std::find(stuck_actives_.begin(), stuck_actives_.end(), a) == stuck_actives_.end()) T_(a, j++) = 1;
  Jbar_.setZero(6, actives_ - stuck);
  unactuated_.setIdentity(6, 6);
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
bool ClearTask(const small::SixRows& Jbar, double sigma_W, double sigma_W_upper, const std::vector<int>& rows,
               int volume_rank, double active_norm, double keep, double drop, ReciprocalWrenchSolver::Decision& f) {
  const Index n_bar = Jbar.cols(), task_rows = static_cast<Index>(rows.size());
  const double scale_J = active_norm / sigma_W, scale_J_lower = active_norm / sigma_W_upper;
  f.task_manipulability = volume_rank == 0 ? 1.0 : 0.0;
  if (n_bar == 0) return true;
  f.dof = ClearRank<small::SixCols>(Jbar, keep * scale_J, drop * scale_J_lower, &f.velocity_volume);
  if (f.dof < 0) return false;
  if (f.dof < std::min<Index>(6, n_bar))  // rank-deficient: |det R11| is not Π σ
    f.velocity_volume = small::Svd(small::Matrix(Jbar)).singularValues().head(f.dof).prod();
  small::SixRows SJbar(task_rows, n_bar);
  for (Index i = 0; i < task_rows; ++i) SJbar.row(i) = Jbar.row(rows[static_cast<size_t>(i)]);
  double product = 0;
  f.task_rank = ClearRank<small::SixCols>(SJbar, keep * scale_J, drop * scale_J_lower, &product);
  if (f.task_rank < 0) return false;
  const bool full = f.task_rank == std::min(task_rows, n_bar);
  if (f.task_rank == volume_rank && full) {
    f.task_manipulability = product;
  } else if (f.task_rank >= volume_rank) {  // the first volume_rank semi-axes only
    const small::Svd svd{small::Matrix(SJbar)};
    f.task_manipulability = svd.singularValues().head(volume_rank).prod();
  }
  return true;
}

bool ReciprocalWrenchSolver::Impl::DecideClear(const std::vector<int>& task_rows, int volume_rank, Keep keep,
                                               Decision& f) {
  const double tol = options_.rank_tol;
  const double keep_band = kClearOfBand * tol, drop = tol / kClearOfBand;  // the ill-conditioned band's edges, with a factor 2
  const Index stuck = static_cast<Index>(stuck_actives_.size());
  ClearSteps c;
  if (!ClearW(WB_, rows_, actives_, stuck, keep_band, c)) return false;
  f.stable = rows_ >= 6;
  const double scale_A = std::max(active_norm_, stuck > 0 ? 1.0 : 0.0);
  const bool want_T = keep != Keep::kRanks;
  if (!ClearT(stuck_actives_, scale_A, keep_band, drop, want_T, c, &f.redundant_constraints)) return false;
  if (!ClearTask(c.Jbar, c.sigma_W, c.sigma_W_upper, task_rows, volume_rank, active_norm_, keep_band, drop, f))
    return false;
  f.ill_conditioned = passive_ill_;
  if (want_T) T_ = c.T;
  Jbar_ = c.Jbar;
  unactuated_ = c.unactuated;
  return true;
}

using Small = small::Matrix;

void ReciprocalWrenchSolver::Impl::DecideBySvd(const std::vector<int>& task_rows, int volume_rank, Decision& f) {
  const double tol = options_.rank_tol;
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
  Small SJbar(static_cast<Index>(task_rows.size()), n_bar);
  for (size_t i = 0; i < task_rows.size(); ++i) SJbar.row(i) = Jbar.row(task_rows[i]);
  f.task_manipulability = volume_rank == 0 ? 1.0 : 0.0;
  if (n_bar > 0) {
    Eigen::JacobiSVD<Small> svd_task(SJbar);
    const VectorXd s = svd_task.singularValues();
    rank_task = DecideRank("task", "S*Jbar", s, scale_J, tol);
    if (rank_task.rank >= volume_rank) {
      f.task_manipulability = 1;
      for (int i = 0; i < volume_rank; ++i) f.task_manipulability *= s[i];
    }
  }
  f.task_rank = rank_task.rank;
  f.ill_conditioned = passive_ill_ || rank_W.ill_conditioned || rank_A.ill_conditioned ||
                      rank_Jbar.ill_conditioned || rank_task.ill_conditioned;
  T_ = T;
  Jbar_ = Jbar;
  unactuated_ = svd_W.matrixV().rightCols(6 - r);
}

}  // namespace ocmb
