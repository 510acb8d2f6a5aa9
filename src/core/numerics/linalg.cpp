#include "ocmb/numerics/linalg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/numerics/small_svd.hpp"
#include "ocmb/error.hpp"


namespace ocmb {

namespace {

// Matrices of fewer than 16 columns (and at most 48 rows) go to Eigen's one-sided
// Jacobi SVD (what Eigen's BDCSVD does itself below 16 columns); the others to LAPACK's
// dgesvd (Golub–Kahan bidiagonalization and implicit QR), never Eigen 3.4.0's
// divide and conquer: it returns a U that is not orthogonal, or reads outside
// its index array and may crash, on the rank-deficient J_Cp of platforms of
// about 30 struts or more (tests/unit/kinematics/dense_large_test.cpp;
// docs/conventions.md). JacobiSVD alone also compiles in a fraction of BDCSVD's time.
constexpr Eigen::Index kDivideAndConquerFrom = 16;  // BDCSVD's own switch size
// The Jacobi SVD is small_svd.cpp's one instantiation, on the stack matrices.
bool ByJacobi(const MatrixXd& A) { return A.cols() < kDivideAndConquerFrom && A.rows() <= small::kMax; }
extern "C" void dgesvd_(const char* jobu, const char* jobvt, const int* m, const int* n, double* a, const int* lda,
                        double* s, double* u, const int* ldu, double* vt, const int* ldvt, double* work,
                        const int* lwork, int* info);
extern "C" void dgebrd_(const int* m, const int* n, double* a, const int* lda, double* d, double* e, double* tauq,
                        double* taup, double* work, const int* lwork, int* info);
extern "C" void dormbr_(const char* vect, const char* side, const char* trans, const int* m, const int* n, const int* k,
                        const double* a, const int* lda, const double* tau, double* c, const int* ldc, double* work,
                        const int* lwork, int* info);
extern "C" void dbdsqr_(const char* uplo, const int* n, const int* ncvt, const int* nru, const int* ncc, double* d,
                        double* e, double* vt, const int* ldvt, double* u, const int* ldu, double* c, const int* ldc,
                        double* work, int* info);

// A = U diag(s) Vᵀ by Golub–Kahan bidiagonalization and implicit QR (dgesvd).
// Which factors: U and V, V alone (most of dgesvd's time goes into applying
// its rotations to U and V, and U is rows²), or neither. `a` is overwritten
// (dgesvd works in place), so a caller that is done with its matrix hands it
// over and no copy is made.
enum class Factors { kUV, kThinUV, kV, kNone };  // kThinUV: U of min(m, n) columns
void Gesvd(MatrixXd& a, Factors factors, Svd& out) {
  const int m = static_cast<int>(a.rows()), n = static_cast<int>(a.cols());
  const bool thin = factors == Factors::kThinUV;
  const bool with_U = factors == Factors::kUV || thin, with_V = factors != Factors::kNone;
  out.s.resize(std::min(m, n));
  MatrixXd VT;
  if (with_U) out.U.resize(m, thin ? std::min(m, n) : m);
  if (with_V) VT.resize(n, n);
  const char* job_U = with_U ? (thin ? "S" : "A") : "N";
  const char* job_V = with_V ? "A" : "N";
  const int ldu = with_U ? m : 1, ldvt = with_V ? n : 1;
  double unused = 0, size = 0;
  double* u = with_U ? out.U.data() : &unused;
  double* vt = with_V ? VT.data() : &unused;
  int lwork = -1, info = 0;
  dgesvd_(job_U, job_V, &m, &n, a.data(), &m, out.s.data(), u, &ldu, vt, &ldvt, &size, &lwork, &info);
  lwork = static_cast<int>(size);
  std::vector<double> work(static_cast<size_t>(std::max(lwork, 1)));
  dgesvd_(job_U, job_V, &m, &n, a.data(), &m, out.s.data(), u, &ldu, vt, &ldvt, work.data(), &lwork, &info);
  OCMB_DEMAND(info == 0);  // info > 0: the QR iteration did not converge (LAPACK's 30·n sweeps)
  if (with_V) {
    VT.transposeInPlace();  // square: no second n × n
    out.V = std::move(VT);
  }
}

// Empty matrices and those ByJacobi take: true, with `out` filled.
bool SvdWithoutLapack(const MatrixXd& A, Svd& out) {
  const Eigen::Index m = A.rows(), n = A.cols();
  if (m == 0 || n == 0) {
    out.U = MatrixXd::Identity(m, m);
    out.V = MatrixXd::Identity(n, n);
    out.s = VectorXd::Zero(0);
    return true;
  }
  if (!ByJacobi(A)) return false;
  const small::Svd svd(small::Matrix(A), Eigen::ComputeFullU | Eigen::ComputeFullV);
  out.U = svd.matrixU();
  out.V = svd.matrixV();
  out.s = svd.singularValues();
  return true;
}

}  // namespace

Svd FullSvd(const MatrixXd& A) {
  Svd out;
  if (SvdWithoutLapack(A, out)) return out;
  MatrixXd a = A;
  Gesvd(a, Factors::kUV, out);
  return out;
}

Svd FullSvd(MatrixXd&& A) {
  Svd out;
  if (!SvdWithoutLapack(A, out)) Gesvd(A, Factors::kUV, out);
  return out;
}

Svd ThinSvd(const MatrixXd& A) {
  Svd out;
  if (SvdWithoutLapack(A, out)) {
    out.U.conservativeResize(A.rows(), std::min(A.rows(), A.cols()));  // its first columns
    return out;
  }
  MatrixXd a = A;
  Gesvd(a, Factors::kThinUV, out);
  return out;
}

MatrixXd LeftAnnihilatorTimes(const Svd& thin, int rank, const MatrixXd& B) {
  const Eigen::Index m = thin.U.rows(), q = thin.U.cols();
  OCMB_DEMAND(B.rows() == m && rank <= q);
  MatrixXd out(m - rank, B.cols());
  out.topRows(q - rank) = thin.U.rightCols(q - rank).transpose() * B;
  if (m > q) {
    // range(U)'s complement: the last m − q columns of the Householder Q of U.
    const Eigen::HouseholderQR<MatrixXd> qr(thin.U);
    const MatrixXd QtB = qr.householderQ().transpose() * B;
    out.bottomRows(m - q) = QtB.bottomRows(m - q);
  }
  return out;
}

Svd RightSvd(MatrixXd&& A) {
  Svd out;
  if (!SvdWithoutLapack(A, out)) Gesvd(A, Factors::kV, out);
  else out.U.resize(0, 0);  // the same contract on every size
  return out;
}

RankDecision DecideRank(const std::string& what, const std::string& matrix, const VectorXd& s,
                        double scale, double rank_tol) {
  RankDecision d;
  d.what = what;
  d.matrix = matrix;
  d.scale = scale;
  const double inf = std::numeric_limits<double>::infinity();
  if (!(scale > 0)) {
    d.smallest_kept = inf;
    return d;
  }
  int rank = 0;
  while (rank < s.size() && s[rank] > rank_tol * scale) ++rank;
  d.rank = rank;
  d.smallest_kept = rank > 0 ? s[rank - 1] / scale : inf;
  d.largest_dropped = rank < s.size() ? s[rank] / scale : 0.0;
  d.ill_conditioned = d.smallest_kept < rank_tol * kIllConditionedBand || d.largest_dropped > rank_tol / kIllConditionedBand;
  return d;
}

VectorXd SingularValues(const MatrixXd& A) {
  if (A.size() == 0) return VectorXd::Zero(0);
  if (ByJacobi(A)) return small::Svd(small::Matrix(A)).singularValues();
  MatrixXd a = A;
  return SingularValues(std::move(a));
}

VectorXd SingularValues(MatrixXd&& A) {
  if (A.size() == 0) return VectorXd::Zero(0);
  if (ByJacobi(A)) return small::Svd(small::Matrix(A)).singularValues();
  Svd values;
  Gesvd(A, Factors::kNone, values);
  return values.s;
}

namespace {

// C := Qᵀ C (vect "Q", side "L", trans "T") or C := C P (vect "P", side "R",
// trans "N") with dgebrd's Q or P, held in `a`; `k` as dormbr defines it.
void ApplyBidiagonalFactor(const char* vect, const char* side, const char* trans, int k, const MatrixXd& a,
                           const VectorXd& tau, MatrixXd& c) {
  if (c.size() == 0) return;
  const int rows = static_cast<int>(c.rows()), cols = static_cast<int>(c.cols()), lda = static_cast<int>(a.rows());
  double size = 0;
  int lwork = -1, info = 0;
  dormbr_(vect, side, trans, &rows, &cols, &k, a.data(), &lda, tau.data(), c.data(), &rows, &size, &lwork, &info);
  lwork = static_cast<int>(size);
  std::vector<double> work(static_cast<size_t>(std::max(lwork, 1)));
  dormbr_(vect, side, trans, &rows, &cols, &k, a.data(), &lda, tau.data(), c.data(), &rows, work.data(), &lwork, &info);
  OCMB_DEMAND(info == 0);
}

}  // namespace

AppliedSvd ApplySvd(MatrixXd&& A, const MatrixXd& C, const MatrixXd& D) {
  OCMB_DEMAND(C.rows() == A.rows() && D.cols() == A.cols());
  AppliedSvd out;
  out.Ut_C = C;
  out.D_V = D;
  const int m = static_cast<int>(A.rows()), n = static_cast<int>(A.cols()), q = std::min(m, n);
  out.s = VectorXd::Zero(q);
  if (q == 0) return out;
  if (ByJacobi(A)) {  // small: FullSvd's one-sided Jacobi, the factors formed (they are small)
    const Svd svd = FullSvd(A);
    out.s = svd.s;
    out.Ut_C = svd.U.transpose() * C;
    out.D_V = D * svd.V;
    return out;
  }
  // A = Q B Pᵀ, B bidiagonal (upper when m ≥ n, lower otherwise: A = Q [B 0] Pᵀ).
  VectorXd e = VectorXd::Zero(q), tauq(q), taup(q);
  double size = 0;
  int lwork = -1, info = 0;
  dgebrd_(&m, &n, A.data(), &m, out.s.data(), e.data(), tauq.data(), taup.data(), &size, &lwork, &info);
  lwork = static_cast<int>(size);
  std::vector<double> work(static_cast<size_t>(std::max(lwork, 1)));
  dgebrd_(&m, &n, A.data(), &m, out.s.data(), e.data(), tauq.data(), taup.data(), work.data(), &lwork, &info);
  OCMB_DEMAND(info == 0);
  ApplyBidiagonalFactor("Q", "L", "T", n, A, tauq, out.Ut_C);  // Qᵀ C
  ApplyBidiagonalFactor("P", "R", "N", m, A, taup, out.D_V);   // D P
  // B = U_B Σ V_Bᵀ by implicit QR (dgesvd's dbdsqr), sorted descending, with
  // U_Bᵀ applied to the first q rows of Qᵀ C and V_B to the first q columns of D P.
  MatrixXd VT = out.D_V.leftCols(q).transpose();  // q × D's rows
  const int ncvt = static_cast<int>(VT.cols()), ncc = static_cast<int>(C.cols()), nru = 0, one = 1;
  std::vector<double> rotations(4 * static_cast<size_t>(q));
  double unused = 0;
  dbdsqr_(m >= n ? "U" : "L", &q, &ncvt, &nru, &ncc, out.s.data(), e.data(), ncvt > 0 ? VT.data() : &unused, &q,
          &unused, &one, ncc > 0 ? out.Ut_C.data() : &unused, &m, rotations.data(), &info);
  OCMB_DEMAND(info == 0);  // info > 0: the QR iteration did not converge (LAPACK's 30·n sweeps)
  out.D_V.leftCols(q) = VT.transpose();
  return out;
}

double SpectralNorm(const MatrixXd& A) { return A.size() == 0 ? 0.0 : SingularValues(A)(0); }

MatrixXd LeftAnnihilator(const Svd& svd, int rank) {
  const Eigen::Index m = svd.U.rows();
  return svd.U.rightCols(m - rank).transpose();
}

MatrixXd RightAnnihilator(const Svd& svd, int rank) {
  const Eigen::Index n = svd.V.rows();
  return svd.V.rightCols(n - rank);
}

MatrixXd PseudoInverse(const Svd& svd, int rank) {
  const MatrixXd Vr = svd.V.leftCols(rank);
  const MatrixXd Ur = svd.U.leftCols(rank);
  return Vr * svd.s.head(rank).cwiseInverse().asDiagonal() * Ur.transpose();
}

MatrixXd RangeBasis(const Svd& svd, int rank) { return svd.U.leftCols(rank); }

MatrixXd Orthonormalize(const MatrixXd& A) {
  if (A.cols() == 0) return MatrixXd(A.rows(), 0);
  Eigen::HouseholderQR<MatrixXd> qr(A);
  MatrixXd Q = qr.householderQ() * MatrixXd::Identity(A.rows(), A.cols());
  return Q;
}

bool NeedsSignFlip(const Eigen::Ref<const VectorXd>& direction) {
  Eigen::Index best = -1;
  double best_abs = 0;
  for (Eigen::Index i = 0; i < direction.size(); ++i) {
    // A tiny relative margin keeps near-ties on the first entry, deterministically.
    if (std::abs(direction[i]) > best_abs * (1 + 1e-12)) {
      best_abs = std::abs(direction[i]);
      best = i;
    }
  }
  return best >= 0 && direction[best] < 0;
}

void FixSigns(MatrixXd& directions) {
  for (Eigen::Index j = 0; j < directions.cols(); ++j)
    if (NeedsSignFlip(directions.col(j))) directions.col(j) *= -1;
}

}  // namespace ocmb
