// FastAnalyzer's strut route: the clear route's decisions (fast_evaluate.cpp)
// for mechanisms beyond the stack whose present chains are all struts (one
// wrench row w_i, one active axis), in time and memory O(n) for n struts.
//
// A strut's rate is b_i θ̇_i = w_i V with b_i = w_i j_ia (B = diag b), and a
// stuck strut holds w_i V = 0. So the feasible actuator rates (eq. 7, 9, 25)
// are range(B⁻¹ W Z) with Z spanning N(W_S), the stuck struts' rows, and
// J̄ = W⁺ B T (eq. 10). With W = Q_W R_W (thin QR), Q_S the stuck rows of Q_W
// and Z' spanning N(Q_S): B⁻¹ Q_W Z' = Q_Y R_Y gives T = Q_Y, J̄ = R_W⁻¹ Z' R_Y⁻¹.
// No (n−6)×n annihilator and no n×n SVD are formed.
//
// Certificates, so that no decision can differ from the SVD route's on
// A = [ᴸW̃ B; E] (scale max(‖J_a‖, 1 if stuck)):
//   A = diag(I, 1/b_S) [ᴸW̃; E] B, so σ_k(A) ≥ min|b| · min(1, 1/max|b_S|) · σ_k([ᴸW̃; E]);
//   [ᴸW̃; E] stacks two orthonormal row blocks, whose Gram matrix is a sum of
//   two projectors: its nonzero singular values are 1, √2 and √(1 ∓ √(1 − s²))
//   for the singular values s of Q_S (the cosines between span(e_S) and range W),
//   the smallest √(s²/(1 + √(1 − s²))) for the smallest kept s;
//   the k dropped ones are at most ‖A T‖ ≤ max(1/|b_S|) · s_dropped · ‖R_Y⁻¹‖.
// W's rank (stability) and J̄'s (DOF, task) are decided as on the stack.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fast_impl.hpp"
#include "small_qr.hpp"

namespace ocmb {

namespace {

// The smallest nonzero singular value of [ᴸW̃; E] a cosine s of Q_S leaves (see above).
double StackedSigma(double s) { return std::sqrt(s * s / (1 + std::sqrt(std::max(0.0, 1 - s * s)))); }

}  // namespace

bool FastAnalyzer::Impl::EvaluateStruts(const TaskReference& reference, Figures& f, Maps* maps) const {
  // Struts, and chains that hold nothing (a free actuator: no wrench row, no active axis).
  Eigen::Index n = 0;
  for (const Variant* v : variants_) {
    if (v->W.rows() == 0 && v->active_axes.empty()) continue;
    if (v->W.rows() != 1 || v->active_axes.size() != 1) return false;
    ++n;
  }
  if (maps || n < 6) return false;  // maps live on the stack; fewer than six struts: not stable
  const double tol = options_.rank_tol;
  const double keep = kClearOfBand * tol, drop = tol / kClearOfBand;

  // W (n × 6, the strut lines) and b; factored by the plain Householder loops of
  // small_qr.hpp, which take any row count (the Eigen decompositions are compiled once, elsewhere).
  MatrixXd X(n, 6);
  VectorXd b(n);
  Eigen::Index i = 0;
  for (const Variant* v : variants_) {
    if (v->W.rows() == 0) continue;
    X.row(i) = v->W;
    b(i++) = v->B(0, 0);
  }
  const double norm_W = X.norm();
  // Stability: W of full column rank, σ_min(W) ≥ 1/‖R_W⁻¹‖_F clear of the band.
  small::Vector tau;
  small::FactorColumns(X, 6, tau);
  small::SixCols R_W_inverse;
  const double sigma_W = small::InvertTriangle(X, 6, R_W_inverse);
  if (!(sigma_W > keep * norm_W)) return false;
  const double sigma_W_upper = X.diagonal().head(6).cwiseAbs().minCoeff();
  MatrixXd Q_W = MatrixXd::Zero(n, 6);
  Q_W.topRows(6).setIdentity();
  small::MultiplyQ(X, 6, tau, Q_W);

  // The stuck struts: Z' spans N(Q_S), and the bounds on A's kept singular values.
  const Eigen::Index stuck = static_cast<Eigen::Index>(stuck_actives_.size());
  const double scale_A = std::max(active_norm_, stuck > 0 ? 1.0 : 0.0);
  const double b_min = b.cwiseAbs().minCoeff();
  double b_stuck_max = 0, b_stuck_min = std::numeric_limits<double>::infinity();
  for (int s : stuck_actives_) {
    b_stuck_max = std::max(b_stuck_max, std::abs(b(s)));
    b_stuck_min = std::min(b_stuck_min, std::abs(b(s)));
  }
  const double factor = b_min * std::min(1.0, stuck > 0 ? 1 / b_stuck_max : 1.0);
  if (!(factor > keep * scale_A)) return false;  // σ_k([ᴸW̃; E]) ≤ 1: even the best case is not clear
  MatrixXd Z = MatrixXd::Identity(6, 6);
  double s_dropped = 0;
  if (stuck > 0) {
    MatrixXd Q_S(stuck, 6);
    for (Eigen::Index j = 0; j < stuck; ++j) Q_S.row(j) = Q_W.row(stuck_actives_[static_cast<size_t>(j)]);
    const Svd svd_S = FullSvd(Q_S);
    Eigen::Index rho = 0;
    while (rho < svd_S.s.size() && factor * StackedSigma(svd_S.s(rho)) > keep * scale_A) ++rho;
    s_dropped = rho < svd_S.s.size() ? svd_S.s(rho) : 0.0;
    Z = svd_S.V.rightCols(6 - rho);
  }
  // T = ᴿA from B⁻¹ Q_W Z' (of full column rank: σ_min ≥ 1/max|b|).
  const Eigen::Index k = Z.cols();
  MatrixXd Y = b.cwiseInverse().asDiagonal() * (Q_W * Z);
  small::FactorColumns(Y, k, tau);
  small::SixCols R_Y_inverse;
  const double sigma_Y = small::InvertTriangle(Y, k, R_Y_inverse);
  if (!(sigma_Y > 0)) return false;
  if (s_dropped > 0 && !(s_dropped / b_stuck_min / sigma_Y < drop * scale_A)) return false;
  MatrixXd T = MatrixXd::Zero(n, k);
  T.topRows(k).setIdentity();
  small::MultiplyQ(Y, k, tau, T);
  f.stable = true;
  f.redundant_constraints = static_cast<int>(n - k);
  const small::SixRows Jbar = R_W_inverse * Z * R_Y_inverse;
  double manipulability = 0;
  if (!ClearTask(Jbar, sigma_W, sigma_W_upper, reference, active_norm_, keep, drop, f, &manipulability))
    return false;
  f.ill_conditioned = passive_ill_;
  Finish(f, manipulability, reference, T, Jbar, Eigen::MatrixXd(6, 0), maps);
  return true;
}

}  // namespace ocmb
