#include "ocmb/kinematics/linalg.hpp"

#include <cmath>
#include <limits>


namespace ocmb {

Svd FullSvd(const MatrixXd& A) {
  Svd out;
  const Eigen::Index m = A.rows(), n = A.cols();
  if (m == 0 || n == 0) {
    out.U = MatrixXd::Identity(m, m);
    out.V = MatrixXd::Identity(n, n);
    out.s = VectorXd::Zero(0);
    return out;
  }
  Eigen::BDCSVD<MatrixXd> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  out.U = svd.matrixU();
  out.V = svd.matrixV();
  out.s = svd.singularValues();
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

double SpectralNorm(const MatrixXd& A) {
  if (A.size() == 0) return 0.0;
  return Eigen::BDCSVD<MatrixXd>(A).singularValues()(0);
}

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
