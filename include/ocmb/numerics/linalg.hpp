#pragma once
/// Linear algebra of the paper's notation: annihilators with orthonormal bases,
/// pseudo-inverse, numeric rank with margins (docs/conventions.md).
#include <Eigen/Dense>
#include <string>

namespace ocmb {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// Full singular value decomposition A = U diag(s) Vᵀ; U is m×m, V is n×n,
/// s has min(m, n) entries in descending order. Empty matrices are allowed.
struct Svd {
  MatrixXd U, V;
  VectorXd s;
};
Svd FullSvd(const MatrixXd& A);
/// The same, factoring a matrix the caller is done with in place (no copy).
Svd FullSvd(MatrixXd&& A);
/// Thin SVD: U of min(m, n) columns (a tall A's U would be rows²), V n × n.
Svd ThinSvd(const MatrixXd& A);
/// ᴸÃ B from A's thin SVD, ᴸÃ never formed: rows U's columns past `rank`, then
/// an orthonormal basis of range(U)'s complement (Householder), times B. The
/// same singular values and right singular vectors as LeftAnnihilator(full, rank) * B.
MatrixXd LeftAnnihilatorTimes(const Svd& thin, int rank, const MatrixXd& B);
/// s and V alone, U left empty: for a right null space, where U would be
/// rows² of memory and most of the time.
Svd RightSvd(MatrixXd&& A);
/// A = U diag(s) Vᵀ with U and V applied instead of formed: s, Uᵀ C and D V,
/// for C of A's rows and D of its columns (eq. 5–6 need J_Cp's factors only
/// so: U_rᵀ J_Ca, ᴸJ̃_Cp J_Ca, J_Tp V_r and J_Tp ᴿJ̃_Cp). Bidiagonalization and
/// implicit QR (LAPACK's dgebrd, dormbr, dbdsqr: dgesvd's own steps), so s is
/// FullSvd's (small matrices take its Jacobi SVD); memory is A's, in place,
/// plus C's and D's.
struct AppliedSvd {
  VectorXd s;       ///< min(m, n), descending
  MatrixXd Ut_C;    ///< Uᵀ C: m × C's columns
  MatrixXd D_V;     ///< D V: D's rows × n
};
AppliedSvd ApplySvd(MatrixXd&& A, const MatrixXd& C, const MatrixXd& D);
/// The singular values of A alone (FullSvd's `s`, without U and V: for a rank decision).
VectorXd SingularValues(const MatrixXd& A);
VectorXd SingularValues(MatrixXd&& A);

/// The ill-conditioned band (docs/conventions.md): a rank decision
/// is fragile when a singular value lies within this factor of its threshold,
/// rank_tol/kIllConditionedBand < σ/scale < rank_tol·kIllConditionedBand; a
/// verdict resting on one is indeterminate.
inline constexpr double kIllConditionedBand = 1e3;
/// The fast path's certified routes accept a decision only this much further
/// out of the band, so that it cannot differ from the SVD's.
inline constexpr double kClearOfBand = 2 * kIllConditionedBand;

/// One rank decision and its margin. Singular values are divided by `scale`
/// (the product of the norms of the factors, docs/conventions.md), so both margins are
/// relative: `smallest_kept` (+inf when nothing is kept) and
/// `largest_dropped` (0 when nothing is dropped).
struct RankDecision {
  std::string what;           ///< what is decided, e.g. "stability"
  std::string matrix;         ///< on which matrix, e.g. "J_Tp*R(J_Cp)"
  int rank = 0;
  double scale = 0;           ///< the norm the singular values are measured against
  double smallest_kept = 0;   ///< relative; +inf when rank is 0
  double largest_dropped = 0; ///< relative; 0 when full rank
  /// True when a singular value lies within the ill-conditioned band
  /// (kIllConditionedBand) of the threshold: the decision is fragile.
  bool ill_conditioned = false;
};

/// Rank of a matrix with singular values `s` (descending): the number of
/// σ_i > rank_tol · scale. A zero scale gives rank 0.
RankDecision DecideRank(const std::string& what, const std::string& matrix, const VectorXd& s,
                        double scale, double rank_tol);

/// Spectral norm (largest singular value); 0 for an empty matrix.
double SpectralNorm(const MatrixXd& A);

/// Rows form an orthonormal basis of N(Aᵀ): the paper's ᴸÃ, with ᴸÃ A = 0.
/// `rank` is A's numeric rank, decided by the caller from `svd`.
MatrixXd LeftAnnihilator(const Svd& svd, int rank);
/// Columns form an orthonormal basis of N(A): the paper's ᴿÃ, with A ᴿÃ = 0.
MatrixXd RightAnnihilator(const Svd& svd, int rank);
/// Moore-Penrose pseudo-inverse truncated at `rank` singular values.
MatrixXd PseudoInverse(const Svd& svd, int rank);
/// The first `rank` left singular vectors: an orthonormal basis of range(A).
MatrixXd RangeBasis(const Svd& svd, int rank);

/// Orthonormal basis of range(A) for a full-column-rank A (thin QR).
MatrixXd Orthonormalize(const MatrixXd& A);

/// True when the largest-magnitude entry (ties: the first) is negative.
bool NeedsSignFlip(const Eigen::Ref<const VectorXd>& direction);
/// Flips each column so that its largest-magnitude entry is positive (ties:
/// the first), making reported directions deterministic.
void FixSigns(MatrixXd& directions);

}  // namespace ocmb
