// FastAnalyzer's strut route: the clear route's decisions (fast_evaluate.cpp)
// for mechanisms whose present chains each have one active axis (struts, with
// their end joints free or stuck), in time and memory O(n) for n chains.
//
// Chain i transmits the wrenches W_i (m_i × 6, orthonormal rows) and its
// actuator drives b_i θ̇_i = W_i V, b_i = W_i j_ia (B = blockdiag b_i). So a
// free strut needs W_i V ∈ span(b_i) (the rows U⊥_iᵀ W_i, none when m_i = 1)
// and moves θ̇_i = b̂_iᵀ W_i V / ‖b_i‖; a stuck one holds W_i V = 0. With C the
// stack of those constraint rows, Z spanning N(C) and M the stack of the rows
// b̂_iᵀ W_i / ‖b_i‖ (0 for stuck ones): T = ᴿ of the feasible rates (eq. 7, 9,
// 25) is Q_Y of M Z = Q_Y R_Y, and J̄ = W⁺ B T = Z R_Y⁻¹ (eq. 10; B M Z = W Z
// on N(C)). No (p−6) × n annihilator and no n × n SVD are formed.
//
// Certificates, so that no decision can differ from the SVD route's on
// A = [ᴸW̃ B; E] (scale max(‖J_a‖, 1 if stuck)):
//   A = diag(I, 1/‖b_S‖)·K·diag(‖b‖) with K = [ᴸW̃ U_B; E], U_B = blockdiag(b̂_i),
//   so σ_j(A) ≥ min‖b‖ · min(1, 1/max‖b_S‖) · σ_j(K); KᵀK = I + P_S − G Gᵀ with
//   G = U_Bᵀ Q_W = U_Bᵀ W R_W⁻¹ (W = Q_W R_W): 1 off the span of F = [E_Sᵀ, G],
//   on it 1 + the eigenvalues of J FᵀF, J = diag(I, −I), from the (s+6)² FᵀF;
//   the k dropped ones are at most ‖A T‖ ≤ ‖C Z‖ ‖R_Y⁻¹‖ + ‖E T‖.
// W's rank (stability) and J̄'s (DOF, task) are decided as on the stack.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "fast_impl.hpp"
#include "small_qr.hpp"
#include "small_svd.hpp"

namespace ocmb {

namespace {
// A chain's wrench-row space (at most six rows), on the stack.
using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
// The (k+1)-th smallest eigenvalue of KᵀK = I + F J Fᵀ (F = [E_Sᵀ, G], J = diag(I, −I)),
// less its rounding: 1 off span F, on it 1 + the eigenvalues of S J Sᵀ, S = Λ^½ Vᵀ
// from FᵀF = V Λ Vᵀ. G_S = G_S_raw R_W⁻¹, GᵀG = R_W⁻ᵀ gram R_W⁻¹. −1 when too many are stuck.
double KeptEigenvalue(const small::SixCols& G_S_raw, const Eigen::Matrix<double, 6, 6>& gram,
                      const small::SixCols& R_W_inverse, Eigen::Index k) {
  const Eigen::Index stuck = G_S_raw.rows(), q = stuck + 6;
  if (q > small::kMax) return -1;
  const auto R_inverse = R_W_inverse.topLeftCorner(6, 6);
  small::Matrix FtF = small::Matrix::Identity(q, q);
  FtF.topRightCorner(stuck, 6) = G_S_raw * R_inverse;
  FtF.bottomLeftCorner(6, stuck) = FtF.topRightCorner(stuck, 6).transpose();
  FtF.bottomRightCorner(6, 6) = R_inverse.transpose() * gram * R_inverse;
  const small::Svd gram_svd(FtF, Eigen::ComputeFullV);  // positive semidefinite: its eigenvalues
  const small::Matrix S = gram_svd.singularValues().cwiseSqrt().asDiagonal() * gram_svd.matrixV().transpose();
  small::Matrix H = small::Matrix::Identity(q, q);
  H.noalias() += S.leftCols(stuck) * S.leftCols(stuck).transpose();
  H.noalias() -= S.rightCols(6) * S.rightCols(6).transpose();
  VectorXd lambda = small::Svd(H).singularValues();  // H = KᵀK on span F: positive semidefinite
  std::sort(lambda.data(), lambda.data() + lambda.size());
  const double kept = k < q ? std::min(lambda(k), 1.0) : 1.0;  // beyond span F every eigenvalue is 1
  return kept - 1e-13 * (1 + FtF.norm());
}

// The same when every chain is a strut with free ends (one wrench row): G = ±Q_W has
// orthonormal columns, so the eigenvalues are 1 ± √(1 − s²) for the singular values s
// of Q_S = G_S (the cosines between span(e_S) and range W), 1 and 2: the kept one is
// s_ρ² / (1 + √(1 − s_ρ²)) for the smallest kept s_ρ, 1 with nothing stuck.
double KeptEigenvalueOfStruts(const small::SixCols& G_S_raw, const small::SixCols& R_W_inverse, Eigen::Index rho) {
  if (G_S_raw.rows() == 0 || rho == 0) return 1;
  const VectorXd s = SingularValues(MatrixXd(G_S_raw * R_W_inverse.topLeftCorner(6, 6)));
  if (rho > s.size()) return -1;
  const double c = s(rho - 1);
  return c * c / (1 + std::sqrt(std::max(0.0, 1 - c * c))) - 1e-15;
}

}  // namespace

bool FastAnalyzer::Impl::EvaluateStruts(const TaskReference& reference, Figures& f, Maps* maps) const {
  // Chains of one active axis, and chains that hold nothing (a free actuator: no wrench row, no active axis).
  Eigen::Index n = 0, p = 0;
  for (const Variant* v : variants_) {
    if (v->W.rows() == 0 && v->active_axes.empty()) continue;
    if (v->W.rows() == 0 || v->active_axes.size() != 1) return false;
    ++n;
    p += v->W.rows();
  }
  if (maps || n < 6) return false;  // maps live on the stack; fewer than six struts: not stable
  const double tol = options_.rank_tol;
  const double keep = kClearOfBand * tol, drop = tol / kClearOfBand;
  std::vector<bool> stuck(static_cast<size_t>(n), false);
  for (int a : stuck_actives_) stuck[static_cast<size_t>(a)] = true;
  const Eigen::Index n_stuck = static_cast<Eigen::Index>(stuck_actives_.size());
  if (n_stuck + 6 > small::kMax) return false;  // G_S and the (s+6)² eigenproblem live on the stack

  // W (p × 6), factored by the plain Householder loops of small_qr.hpp, which
  // take any row count (the Eigen decompositions are compiled once, elsewhere).
  MatrixXd X(p, 6);
  std::vector<const Variant*> chains;
  chains.reserve(static_cast<size_t>(n));
  Eigen::Index row = 0;
  for (const Variant* v : variants_) {
    if (v->W.rows() == 0) continue;
    X.middleRows(row, v->W.rows()) = v->W;
    row += v->W.rows();
    chains.push_back(v);
  }
  const double norm_W = X.norm();
  // Stability: W of full column rank, σ_min(W) ≥ 1/‖R_W⁻¹‖_F clear of the band.
  small::Vector tau;
  small::FactorColumns(X, 6, tau);
  small::SixCols R_W_inverse;
  const double sigma_W = small::InvertTriangle(X, 6, R_W_inverse);
  if (!(sigma_W > keep * norm_W)) return false;
  const double sigma_W_upper = X.diagonal().head(6).cwiseAbs().minCoeff();

  // Per chain: the constraint rows C, the rate rows M, the rows g_i = b̂_iᵀ W_i of
  // G R_W (G = U_Bᵀ Q_W = U_Bᵀ W R_W⁻¹) gathered as GᵀG and G_S, the scale of b.
  MatrixXd C(p - n + n_stuck, 6), M(n, 6);
  small::SixCols G_S_raw(n_stuck, 6);
  Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();
  double b_min = std::numeric_limits<double>::infinity(), b_stuck_max = 0;
  for (Eigen::Index i = 0, c = 0, s = 0; i < n; ++i) {
    const Variant& v = *chains[static_cast<size_t>(i)];
    const Eigen::Index m = v.W.rows();
    const double norm_b = m == 1 ? std::abs(v.B(0, 0)) : v.B.col(0).norm();
    b_min = std::min(b_min, norm_b);
    if (!(norm_b > 0)) return false;
    const Column b_hat = v.B.col(0) / norm_b;
    Eigen::Matrix<double, 1, 6> g;
    if (m == 1) g = b_hat(0) * v.W.row(0);  // a strut with free ends: ±its line
    else g.noalias() = b_hat.transpose() * v.W;
    gram.noalias() += g.transpose() * g;
    if (stuck[static_cast<size_t>(i)]) {
      b_stuck_max = std::max(b_stuck_max, norm_b);
      C.middleRows(c, m) = v.W;
      c += m;
      M.row(i).setZero();
      G_S_raw.row(s++) = g;
    } else {
      M.row(i) = g / norm_b;
      if (m > 1) {  // U⊥ᵀ W_i: W_i's rows without their component along b̂
        Square U = Square::Zero(m, m);
        U.col(0) = b_hat;
        Eigen::Index added = 0;
        for (Eigen::Index e = 0; e < m && added < m - 1; ++e) {  // Gram–Schmidt on the unit vectors
          Column u = Column::Unit(m, e);
          for (int pass = 0; pass < 2; ++pass) u -= U.leftCols(1 + added) * (U.leftCols(1 + added).transpose() * u);
          if (u.norm() > 0.5) U.col(1 + added++) = u.normalized();
        }
        C.middleRows(c, m - 1) = U.rightCols(m - 1).transpose() * v.W;
        c += m - 1;
      }
    }
  }
  const double scale_A = std::max(active_norm_, n_stuck > 0 ? 1.0 : 0.0);
  const double factor = b_min * std::min(1.0, n_stuck > 0 ? 1 / b_stuck_max : 1.0);
  if (!(factor > keep * scale_A)) return false;  // σ_j(K) ≤ √2: even the best case is not clear

  // N(C): its rank from the SVD of C's triangle (6 × 6), Z its null space.
  Eigen::Index rho = 0;
  double s_dropped = 0;
  MatrixXd Z = MatrixXd::Identity(6, 6);
  if (C.rows() > 0) {
    const Eigen::Index kept_rows = std::min<Eigen::Index>(C.rows(), 6);
    small::FactorColumns(C, kept_rows, tau);
    const MatrixXd R_C = C.topRows(kept_rows).triangularView<Eigen::Upper>();
    const Svd svd_C = FullSvd(R_C);
    while (rho < svd_C.s.size() && svd_C.s(rho) > tol) ++rho;
    s_dropped = rho < svd_C.s.size() ? svd_C.s.tail(svd_C.s.size() - rho).norm() : 0.0;
    Z = svd_C.V.rightCols(6 - rho);
  }
  const Eigen::Index k = 6 - rho;
  // T from M Z (of full column rank: M Z x = 0 gives W Z x = B·0 on N(C), so x = 0).
  MatrixXd Y = M * Z;
  small::FactorColumns(Y, k, tau);
  small::SixCols R_Y_inverse;
  const double sigma_Y = small::InvertTriangle(Y, k, R_Y_inverse);
  if (!(sigma_Y > 0)) return false;
  MatrixXd T = MatrixXd::Zero(n, k);
  T.topRows(k).setIdentity();
  small::MultiplyQ(Y, k, tau, T);
  // The dropped singular values of A: ‖A T‖ ≤ ‖C Z‖ ‖R_Y⁻¹‖ + ‖E T‖.
  double stuck_rows_of_T = 0;
  for (int a : stuck_actives_) stuck_rows_of_T += T.row(a).squaredNorm();
  if (!(s_dropped / sigma_Y + std::sqrt(stuck_rows_of_T) < drop * scale_A)) return false;
  // The kept ones: the (k+1)-th smallest eigenvalue of KᵀK.
  const double kept = p == n ? KeptEigenvalueOfStruts(G_S_raw, R_W_inverse, rho)
                             : KeptEigenvalue(G_S_raw, gram, R_W_inverse, k);
  if (!(factor * std::sqrt(std::max(0.0, kept)) > keep * scale_A)) return false;
  f.stable = true;
  f.redundant_constraints = static_cast<int>(n - k);
  const small::SixRows Jbar = Z * R_Y_inverse;
  double manipulability = 0;
  if (!ClearTask(Jbar, sigma_W, sigma_W_upper, reference, active_norm_, keep, drop, f, &manipulability))
    return false;
  f.ill_conditioned = passive_ill_;
  Finish(f, manipulability, reference, T, Jbar, Eigen::MatrixXd(6, 0), maps);
  return true;
}

}  // namespace ocmb
