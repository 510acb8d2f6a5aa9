#pragma once
/// Differential kinematics of a constrained multibody system in the paper's
/// dense form (Wen & Wilfinger assembly, paper §2.1–2.2), computed on the
/// non-dimensionalised problem: lengths divided by the characteristic length
/// L, so V = [ω; v/L] and prismatic rates are divided by L too.
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "ocmb/model/fault.hpp"
#include "ocmb/model/mechanism.hpp"
#include "ocmb/numerics/linalg.hpp"

namespace ocmb {

enum class Method { kFast, kDense };
std::string ToString(Method method);
bool StringToMethod(const std::string& text, Method* method);

/// rank_tol's default and range (docs/conventions.md).
inline constexpr double kDefaultRankTol = 1e-9, kMinRankTol = 1e-15, kMaxRankTol = 1e-2;
/// The ill-conditioned band's upper edge at the default tolerance, 1e-6: a part
/// smaller than this, relative to the whole, is within what coordinates given to
/// six digits resolve, and reads as nothing. One rule for a load the structure
/// holds (HeldByStructure, capacity.hpp) and a twist that is a slide (ScrewOf).
inline constexpr double kResolvable = kDefaultRankTol * kIllConditionedBand;

struct Options {
  double rank_tol = kDefaultRankTol;  ///< relative tolerance of every rank decision
  Method method = Method::kFast;      ///< fast per-chain path, or the paper's dense form
  /// False, with the reason and the fix in `error`, when an option is out of
  /// range (Ceres' habit): the command line, Python and the library all ask it.
  bool IsValid(std::string* error) const;
};

/// Chain Jacobian J_i (6×n_i), columns [u; u×(O−Q)/L] (revolute) or [0; u]
/// (prismatic): the twist of each one-axis joint at the payload origin O.
MatrixXd ChainJacobian(const Chain& chain, const Vector3d& p_BO_B, double L);
/// The same into `J_i` (already 6 × axes): no allocation, for a per-cycle pose update.
void ChainJacobian(const Chain& chain, const Vector3d& p_BO_B, double L, MatrixXd& J_i);

using SparseMatrixXd = Eigen::SparseMatrix<double>;

/// Dense copy of the columns `ids` of J_T or J_C: J_Ta, J_Tp, J_Ca, J_Cp of eq. (5)–(6).
MatrixXd DenseColumns(const SparseMatrixXd& A, const std::vector<int>& ids);

/// Everything of paper §2 for one fault set. Matrices are dimensionless.
struct Kinematics {
  std::vector<std::string> joint_names;  ///< θ: one-axis joints of the present chains
  std::vector<int> active_ids, passive_ids;  ///< indices into θ
  std::vector<bool> active_is_prismatic;
  /// eq. (1)–(2): 6×n and m×n, sparse (docs/conventions.md: a block
  /// row couples chain 1 and chain i only); empty on the fast path.
  SparseMatrixXd J_T, J_C;
  RankDecision rank_J_Cp, rank_unactuated, rank_constrained, rank_Jbar, rank_J_C;
  MatrixXd unactuated_task_motion;       ///< 6×r orthonormal basis of range(J_Tp ᴿJ̃_Cp)
  MatrixXd J;                            ///< eq. (6): J_Ta − J_Tp J_Cp⁺ J_Ca, 6×n_a
  double scale_J = 0;                    ///< norm of J's factors: the scale of J̄'s rank decisions
  MatrixXd T;                            ///< eq. (25): n_a×n̄, TᵀT = I
  MatrixXd Jbar;                         ///< eq. (10): J T, 6×n̄
  MatrixXd tau_eta_directions;           ///< n_a×(n_a−n̄): range(ᴸT ᵀ), actuator torques that only fight
  bool stable = true;                    ///< no unactuated task motion
  int dof = 0;                           ///< rank J̄
  int redundant_constraints = 0;         ///< n_a − n̄ = rank ᴸJ̃_Cp J_Ca
  int case_number = 1;                   ///< 1: ᴸJ̃_Cp J_Ca = 0, 2: otherwise
  int dependent_constraints = 0;         ///< dim N(J_Cᵀ): unresolvable internal force
  int constraint_rows = 0;               ///< rows of J_C: 6(k−1) + stuck axes
  int constraints() const { return constraint_rows; }
};


}  // namespace ocmb
