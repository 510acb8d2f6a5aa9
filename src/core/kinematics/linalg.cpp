#include "ocmb/kinematics/linalg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ocmb/error.hpp"
#include "small_svd.hpp"


namespace ocmb {

namespace {

// Matrices of fewer than 16 columns (and at most 48 rows) go to Eigen's one-sided
// Jacobi SVD (what Eigen's BDCSVD does itself below 16 columns); the others to LAPACK's
// dgesvd (Golub–Kahan bidiagonalization and implicit QR), never Eigen 3.4.0's
// divide and conquer: it returns a U that is not orthogonal, or reads outside
// its index array and may crash, on the rank-deficient J_Cp of platforms of
// about 30 struts or more (tests/dense_large_test.cpp; README "Conventions
// and choices"). JacobiSVD alone also compiles in a fraction of BDCSVD's time.
constexpr Eigen::Index kDivideAndConquerFrom = 16;  // BDCSVD's own switch size
// The Jacobi SVD is small_svd.cpp's one instantiation, on the stack matrices.
bool ByJacobi(const MatrixXd& A) { return A.cols() < kDivideAndConquerFrom && A.rows() <= small::kMax; }
extern "C" void dgesvd_(const char* jobu, const char* jobvt, const int* m, const int* n, double* a, const int* lda,
                        double* s, double* u, const int* ldu, double* vt, const int* ldvt, double* work,
                        const int* lwork, int* info);

// A = U diag(s) Vᵀ; `vectors` false: s only (U, V untouched).
void Gesvd(const MatrixXd& A, bool vectors, Svd& out) {
  const int m = static_cast<int>(A.rows()), n = static_cast<int>(A.cols());
  MatrixXd a = A;  // dgesvd overwrites its input
  out.s.resize(std::min(m, n));
  MatrixXd VT;
  if (vectors) {
    out.U.resize(m, m);
    VT.resize(n, n);
  }
  const char* job = vectors ? "A" : "N";
  const int ldu = vectors ? m : 1, ldvt = vectors ? n : 1;
  double unused = 0, size = 0;
  double* u = vectors ? out.U.data() : &unused;
  double* vt = vectors ? VT.data() : &unused;
  int lwork = -1, info = 0;
  dgesvd_(job, job, &m, &n, a.data(), &m, out.s.data(), u, &ldu, vt, &ldvt, &size, &lwork, &info);
  lwork = static_cast<int>(size);
  std::vector<double> work(static_cast<size_t>(std::max(lwork, 1)));
  dgesvd_(job, job, &m, &n, a.data(), &m, out.s.data(), u, &ldu, vt, &ldvt, work.data(), &lwork, &info);
  OCMB_DEMAND(info == 0);  // info > 0: the QR iteration did not converge (LAPACK's 30·n sweeps)
  if (vectors) out.V = VT.transpose();
}

}  // namespace

Svd FullSvd(const MatrixXd& A) {
  Svd out;
  const Eigen::Index m = A.rows(), n = A.cols();
  if (m == 0 || n == 0) {
    out.U = MatrixXd::Identity(m, m);
    out.V = MatrixXd::Identity(n, n);
    out.s = VectorXd::Zero(0);
    return out;
  }
  if (ByJacobi(A)) {
    const small::Svd svd(small::Matrix(A), Eigen::ComputeFullU | Eigen::ComputeFullV);
    out.U = svd.matrixU();
    out.V = svd.matrixV();
    out.s = svd.singularValues();
    return out;
  }
  Gesvd(A, true, out);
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
  Svd values;
  Gesvd(A, false, values);
  return values.s;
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
