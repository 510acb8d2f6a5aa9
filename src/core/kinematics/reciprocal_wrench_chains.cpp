// ReciprocalWrenchSolver's chain route: the clear route's decisions (reciprocal_wrench_stack.cpp)
// in time and memory O(n) for n chains of bounded size whose actuators each
// move the payload (B_i of full column rank): struts with their end joints
// free or stuck, fingers of a grasp, arms, passive legs.
//
// Chain i transmits the wrenches W_i (m_i × 6, orthonormal rows) and its a_i
// actuators drive B_i θ̇_i = W_i V, B_i = W_i J_ia (B = blockdiag B_i). With F
// its free actuators: W_i V ∈ range(B_iF) (the rows U⊥_iᵀ W_i, U⊥_i spanning
// range(B_iF)⊥: none when B_iF is square, all of W_i when every actuator is
// stuck or the chain has none) and θ̇_iF = B_iF⁺ W_i V, θ̇_iS = 0. With C the
// stack of those constraint rows, Z spanning N(C) and M the stack of the rate
// rows: T = ᴿ of the feasible rates (eq. 7, 9, 25) is Q_Y of M Z = Q_Y R_Y, and
// J̄ = W⁺ B T = Z R_Y⁻¹ (eq. 10; B M Z = W Z on N(C)). No (p−6) × n
// annihilator and no n × n SVD are formed.
//
// Certificates, so that no decision can differ from the SVD route's on
// A = [ᴸW̃ B; E] (scale max(‖J_a‖, 1 if stuck)): with B_i = Q_i R_i,
//   A = diag(I, D)·K·P, P = blockdiag(R_i), K = [ᴸW̃ U_B; H̃ᵀ], U_B = blockdiag(Q_i),
//   D_j = ‖e_jᵀ P⁻¹‖ and H̃ = P⁻ᵀ E_Sᵀ D⁻¹ (unit columns; E_Sᵀ for struts), so
//   σ_j(A) ≥ σ_min(P) · min(1, min D) · σ_j(K), σ_min(P) ≥ min 1/‖R_i⁻¹‖_F;
//   KᵀK = I + H̃H̃ᵀ − G Gᵀ with G = U_Bᵀ Q_W = U_Bᵀ W R_W⁻¹ (W = Q_W R_W): 1 off the
//   span of F = [H̃, G], on it 1 + the eigenvalues of J FᵀF, J = diag(I, −I),
//   from the (s+6)² FᵀF; where that is too weak, an exact count of AᵀA's eigenvalues
//   below (keep · scale)², or below the band's edge (tol · 1e3 · scale)², by
//   inertia (CountBelow, KeptByCount); the k dropped ones are at most
//   ‖A T‖ ≤ ‖C Z‖ ‖R_Y⁻¹‖ + ‖E T‖, and J̄ = Z R_Y⁻¹ differs from W⁺ B T by at most
//   ‖W⁺‖ ‖C Z‖ ‖R_Y⁻¹‖, kept within the drop margin of J̄'s decisions.
// W's rank (stability) and J̄'s (DOF, task) are decided as on the stack.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/kinematics/reciprocal_wrench_impl.hpp"
#include "core/numerics/small_qr.hpp"
#include "core/numerics/small_svd.hpp"

namespace ocmb {

namespace {
// A chain's wrench rows and actuators (at most six each), on the stack.
using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using ChainRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 12>;  // [B_i W_i]

// The (k+1)-th smallest eigenvalue of KᵀK = I + F J Fᵀ (F = [H̃, G], J = diag(I, −I)),
// less its rounding: 1 off span F, on it 1 + the eigenvalues of S J Sᵀ, S = Λ^½ Vᵀ
// from FᵀF = V Λ Vᵀ. H̃ᵀH̃ = `HtH`, H̃ᵀG = G_S_raw R_W⁻¹, GᵀG = R_W⁻ᵀ gram R_W⁻¹.
// −1 when too many are stuck.
double KeptEigenvalue(const small::Matrix& HtH, const small::SixCols& G_S_raw, const Eigen::Matrix<double, 6, 6>& gram,
                      const small::SixCols& R_W_inverse, Eigen::Index k) {
  const Eigen::Index stuck = G_S_raw.rows(), q = stuck + 6;
  if (q > small::kMax) return -1;
  const auto R_inverse = R_W_inverse.topLeftCorner(6, 6);
  small::Matrix FtF(q, q);
  FtF.topLeftCorner(stuck, stuck) = HtH;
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

// The same when every chain is a strut with free ends (one wrench row): H̃ = E_Sᵀ
// and G = ±Q_W has orthonormal columns, so the eigenvalues are 1 ± √(1 − s²) for
// the singular values s of Q_S = G_S (the cosines between span(e_S) and range W),
// 1 and 2: the kept one is s_ρ² / (1 + √(1 − s_ρ²)) for the smallest kept s_ρ, 1
// with nothing stuck.
double KeptEigenvalueOfStruts(const small::SixCols& G_S_raw, const small::SixCols& R_W_inverse, Eigen::Index rho) {
  if (G_S_raw.rows() == 0 || rho == 0) return 1;
  const VectorXd s = SingularValues(MatrixXd(G_S_raw * R_W_inverse.topLeftCorner(6, 6)));
  if (rho > s.size()) return -1;
  const double c = s(rho - 1);
  return c * c / (1 + std::sqrt(std::max(0.0, 1 - c * c))) - 1e-15;
}

// [B_iF W_i] → Q_Fᵀ[B_iF W_i] = [R_F g_F; 0 U⊥ᵀW_i] for the chain's columns `slots` of B_i.
ChainRows FactorChain(const PassiveBasis& W, const MatrixXd& B, const std::vector<int>& slots, small::Vector& tau) {
  const Eigen::Index m = W.rows(), a = static_cast<Eigen::Index>(slots.size());
  ChainRows X(m, a + 6);
  for (Eigen::Index j = 0; j < a; ++j) X.col(j) = B.col(slots[static_cast<size_t>(j)]);
  X.rightCols(6) = W;
  small::FactorColumns(X, a, tau);
  return X;
}

// Cholesky L Lᵀ of the a × a symmetric X in place (lower triangle); false
// unless every pivot is positive (X positive definite, up to rounding).
bool Cholesky(Square& X) {
  const Eigen::Index a = X.rows();
  for (Eigen::Index j = 0; j < a; ++j) {
    double d = X(j, j);
    for (Eigen::Index l = 0; l < j; ++l) d -= X(j, l) * X(j, l);
    if (!(d > 0)) return false;
    X(j, j) = std::sqrt(d);
    for (Eigen::Index i = j + 1; i < a; ++i) {
      double v = X(i, j);
      for (Eigen::Index l = 0; l < j; ++l) v -= X(i, l) * X(j, l);
      X(i, j) = v / X(j, j);
    }
  }
  return true;
}

}  // namespace

// How many eigenvalues of AᵀA lie below μ, exactly (Haynsworth's inertia
// additivity on [D − μI, G'; G'ᵀ, I]): AᵀA = D − G'G'ᵀ with D = blockdiag(B_iᵀB_i + E_iᵀE_i)
// and G' = Bᵀ Q_W = Bᵀ W R_W⁻¹, so the count is #{λ(D) < μ} + #{λ(S) < 0},
// S = I − G'ᵀ(D − μI)⁻¹G' (6 × 6). Each D_i − 2μI must be positive definite
// (none of D's eigenvalues below μ); −1 when one is not, or when an eigenvalue
// of S lies within its rounding of 0: then the count is not sure.
Eigen::Index ReciprocalWrenchSolver::Impl::CountBelow(const Eigen::Matrix<double, 6, 6>& R_inverse, double mu) const {
  Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Identity();
  double size = 0;  // ‖G'ᵀ(D − μI)⁻¹G'‖_F bounded: the scale of S's rounding
  for (const Variant* v : variants_) {
    const Eigen::Index a = static_cast<Eigen::Index>(v->active_axes.size());
    if (a == 0) continue;
    Square D = v->B.transpose() * v->B;
    for (int slot : v->stuck_slots) D(slot, slot) += 1;
    if (!(mu > 1e-13 * D.diagonal().maxCoeff())) return -1;  // μ within D's rounding
    Square L = D - 2 * mu * Square::Identity(a, a);
    if (!Cholesky(L)) return -1;  // an eigenvalue of D_i below 2μ
    L = D - mu * Square::Identity(a, a);
    Cholesky(L);
    // (D_i − μI)⁻¹ = L⁻ᵀL⁻¹: S −= (L⁻¹G_i)ᵀ(L⁻¹G_i), G_i = B_iᵀ W_i R_W⁻¹.
    Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6> X = v->B.transpose() * v->W * R_inverse;
    for (Eigen::Index i = 0; i < a; ++i) {  // forward substitution, row by row
      for (Eigen::Index l = 0; l < i; ++l) X.row(i) -= L(i, l) * X.row(l);
      X.row(i) /= L(i, i);
    }
    S.noalias() -= X.transpose() * X;
    size += X.squaredNorm();
  }
  // S's eigenvalues with their signs: the singular values of S + tI, t ≥ ‖S‖ (then positive semidefinite).
  const double t = S.norm(), rounding = 1e-12 * (1 + size);
  const small::Matrix shifted = S + t * Eigen::Matrix<double, 6, 6>::Identity();
  const VectorXd sigma = small::Svd(shifted).singularValues();
  Eigen::Index below = 0;
  for (Eigen::Index j = 0; j < 6; ++j) {
    const double lambda = sigma(j) - t;
    if (!(std::abs(lambda) > rounding)) return -1;
    below += lambda < 0 ? 1 : 0;
  }
  return below;
}

// σ_{k+1}(A) kept clear of the ill-conditioned band, as DecideRank decides it:
// exactly k of AᵀA's eigenvalues below (keep · threshold)², or, when σ_{k+1} is
// between the band's edge and keep, below (1e3 · threshold)². The k dropped
// ones are certified below drop · threshold already, so a count of k places
// σ_{k+1} above the level counted.
bool ReciprocalWrenchSolver::Impl::KeptByCount(const Eigen::Matrix<double, 6, 6>& R_W_inverse, Eigen::Index k, double threshold) const {
  for (const double c : {kClearOfBand, kIllConditionedBand})
    if (CountBelow(R_W_inverse, c * threshold * c * threshold) == k) return true;
  return false;
}

// A variant's ChainFactors (reciprocal_wrench_impl.hpp): B_i = Q_i R_i for σ_min(P) and the
// rows g_i of G R_W; for each stuck actuator H̃'s column (row `slot` of P⁻¹ over
// its norm D_j); the free actuators' rates R_F⁻¹ g_F and the constraint rows.
const ReciprocalWrenchSolver::Impl::ChainFactors& ReciprocalWrenchSolver::Impl::MadeFactors(const Variant& v) {
  ChainFactors& f = v.chain_factors;
  if (f.made) return f;
  f.made = true;
  f.usable = false;
  const Eigen::Index m = v.W.rows(), a = static_cast<Eigen::Index>(v.active_axes.size());
  const Eigen::Index n_s = static_cast<Eigen::Index>(v.stuck_slots.size());
  if (a == 0) {  // a passive chain: every wrench row a constraint
    f.constraints = v.W;
    f.rates.resize(0, 6);
    f.G_S.resize(0, 6);
    f.HtH.resize(0, 0);
    f.gram.setZero();
    f.sigma = std::numeric_limits<double>::infinity();
    f.D_min = 1;
    f.usable = true;
    return f;
  }
  std::vector<int> all, free;
  for (int j = 0; j < a; ++j) {
    all.push_back(j);
    if (!v.IsStuck(j)) free.push_back(j);
  }
  const Eigen::Index a_F = static_cast<Eigen::Index>(free.size());
  small::Vector tau;
  Square R_inverse, R_F_inverse;
  const ChainRows QtBW = FactorChain(v.W, v.B, all, tau);
  f.sigma = small::InvertTriangle(QtBW, a, R_inverse);
  if (!(f.sigma > 0)) return f;
  const auto g = QtBW.block(0, a, a, 6);
  f.gram.noalias() = g.transpose() * g;
  f.G_S.resize(n_s, 6);
  f.HtH.resize(n_s, n_s);
  f.D_min = 1;
  for (Eigen::Index s = 0; s < n_s; ++s) {
    const int slot = v.stuck_slots[static_cast<size_t>(s)];
    const double D = R_inverse.row(slot).norm();
    f.D_min = std::min(f.D_min, D);
    f.G_S.row(s) = R_inverse.row(slot) * g / D;
    for (Eigen::Index t = 0; t <= s; ++t) {
      const int other = v.stuck_slots[static_cast<size_t>(t)];
      f.HtH(s, t) = f.HtH(t, s) = R_inverse.row(slot).dot(R_inverse.row(other)) / (D * R_inverse.row(other).norm());
    }
  }
  // The free actuators: θ̇_iF = R_F⁻¹ g_F V, the rest of W_i a constraint.
  const ChainRows QtFBW = a_F == a ? QtBW : FactorChain(v.W, v.B, free, tau);
  if (a_F > 0 && !(small::InvertTriangle(QtFBW, a_F, R_F_inverse) > 0)) return f;
  f.rates = ChainFactors::Rows::Zero(a, 6);
  for (Eigen::Index j = 0; j < a_F; ++j)
    f.rates.row(free[static_cast<size_t>(j)]) = R_F_inverse.row(j) * QtFBW.block(0, a_F, a_F, 6);
  f.constraints = QtFBW.block(a_F, a_F, m - a_F, 6);
  f.usable = true;
  return f;
}

bool ReciprocalWrenchSolver::Impl::DecideByChains(const std::vector<int>& task_rows, int volume_rank, Decision& f) {
  // Chains that hold nothing (no wrench row) must have no actuator either (it
  // would move freely: an internal motion), and each chain's actuators at most
  // its wrench rows (B_i of full column rank, certified below).
  Eigen::Index p = 0, c_rows = 0, n = 0;
  bool one_row_each = true;
  for (const Variant* v : variants_) {
    const Eigen::Index m = v->W.rows(), a = static_cast<Eigen::Index>(v->active_axes.size());
    if (a > m) return false;
    p += m;
    n += a;
    c_rows += m - a + static_cast<Eigen::Index>(v->stuck_slots.size());
    one_row_each = one_row_each && m <= 1 && a == m;  // struts with free ends (or chains holding nothing)
  }
  if (p < 6) return false;  // fewer than six wrench rows: not stable
  const double tol = options_.rank_tol;
  const double keep = kClearOfBand * tol, drop = tol / kClearOfBand;
  const Eigen::Index n_stuck = static_cast<Eigen::Index>(stuck_actives_.size());
  if (n_stuck + 6 > small::kMax) return false;  // G_S and the (s+6)² eigenproblem live on the stack

  // W (p × 6), factored by the plain Householder loops of small_qr.hpp, which
  // take any row count (the Eigen decompositions are compiled once, elsewhere).
  MatrixXd X(p, 6);
  for (Eigen::Index i = 0, row = 0; i < static_cast<Eigen::Index>(variants_.size()); ++i) {
    const Variant& v = *variants_[static_cast<size_t>(i)];
    X.middleRows(row, v.W.rows()) = v.W;
    row += v.W.rows();
  }
  const double norm_W = X.norm();
  // Stability: W of full column rank, σ_min(W) ≥ 1/‖R_W⁻¹‖_F clear of the band.
  small::Vector tau;
  small::FactorColumns(X, 6, tau);
  small::SixCols R_W_inverse;
  const double sigma_W = small::InvertTriangle(X, 6, R_W_inverse);
  if (!(sigma_W > keep * norm_W)) return false;
  const double sigma_W_upper = X.diagonal().head(6).cwiseAbs().minCoeff();

  // Per chain (its factors made once per pose, MadeFactors): the constraint rows
  // C, the rate rows M, GᵀG R_W's part, the stuck actuators' rows of H̃ᵀG R_W
  // (G_S_raw) and H̃ᵀH̃, and the bounds on σ_min(P) and min D.
  MatrixXd C(c_rows, 6), M(n, 6);
  small::SixCols G_S_raw(n_stuck, 6);
  small::Matrix HtH = small::Matrix::Zero(n_stuck, n_stuck);
  Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();
  double sigma_P = std::numeric_limits<double>::infinity(), D_min = 1;
  for (Eigen::Index i = 0, c = 0, s = 0, row = 0; i < static_cast<Eigen::Index>(variants_.size()); ++i) {
    const ChainFactors& cf = MadeFactors(*variants_[static_cast<size_t>(i)]);
    if (!cf.usable) return false;
    const Eigen::Index a = cf.rates.rows(), s_i = cf.G_S.rows(), r_i = cf.constraints.rows();
    sigma_P = std::min(sigma_P, cf.sigma);
    D_min = std::min(D_min, cf.D_min);
    gram += cf.gram;
    G_S_raw.middleRows(s, s_i) = cf.G_S;
    HtH.block(s, s, s_i, s_i) = cf.HtH;
    M.middleRows(row, a) = cf.rates;
    C.middleRows(c, r_i) = cf.constraints;
    s += s_i;
    c += r_i;
    row += a;
  }
  const double scale_A = std::max(active_norm_, n_stuck > 0 ? 1.0 : 0.0);
  const double factor = sigma_P * D_min;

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
  if (k > n) return false;
  // T from M Z (of full column rank: M Z x = 0 gives W Z x = B·0 on N(C), so x = 0);
  // with k = 0 (DOF 0) T is empty and nothing is dropped.
  MatrixXd T = MatrixXd::Zero(n, k);
  small::SixCols R_Y_inverse(k, k);
  if (k > 0) {
    MatrixXd Y = M * Z;
    small::FactorColumns(Y, k, tau);
    const double sigma_Y = small::InvertTriangle(Y, k, R_Y_inverse);
    if (!(sigma_Y > 0)) return false;
    T.topRows(k).setIdentity();
    small::MultiplyQ(Y, k, tau, T);
    // The dropped singular values of A: ‖A T‖ ≤ ‖C Z‖ ‖R_Y⁻¹‖ + ‖E T‖.
    double stuck_rows_of_T = 0;
    for (int a : stuck_actives_) stuck_rows_of_T += T.row(a).squaredNorm();
    if (!(s_dropped / sigma_Y + std::sqrt(stuck_rows_of_T) < drop * scale_A)) return false;
    // J̄ = Z R_Y⁻¹ is W⁺ B T only up to ‖W⁺‖ ‖C Z‖ ‖R_Y⁻¹‖: within the drop margin of
    // J̄'s own decisions (ClearTask's scale ‖J_a‖ / σ_min(W), bounded below), or they could differ.
    if (!(s_dropped / (sigma_Y * sigma_W) < drop * active_norm_ / sigma_W_upper)) return false;
  }
  // The kept ones: above keep · scale_A from the (k+1)-th smallest eigenvalue of KᵀK,
  // or, where σ_min(P) makes that bound too weak (an ill-conditioned chain), from
  // exact counts of AᵀA's eigenvalues (KeptByCount).
  const double kept = one_row_each ? KeptEigenvalueOfStruts(G_S_raw, R_W_inverse, rho)
                                   : KeptEigenvalue(HtH, G_S_raw, gram, R_W_inverse, k);
  if (!(factor * std::sqrt(std::max(0.0, kept)) > keep * scale_A) && !KeptByCount(R_W_inverse.topLeftCorner(6, 6), k, tol * scale_A))
    return false;
  f.stable = true;
  f.redundant_constraints = static_cast<int>(n - k);
  const small::SixRows Jbar = Z * R_Y_inverse;
  if (!ClearTask(Jbar, sigma_W, sigma_W_upper, task_rows, volume_rank, active_norm_, keep, drop, f)) return false;
  f.ill_conditioned = passive_ill_;
  T_chains_.swap(T);
  T_from_chains_ = true;
  Jbar_ = Jbar;
  unactuated_.resize(6, 0);
  return true;
}

}  // namespace ocmb
