// The dense paper form (§2.1–2.2): J_T and J_C of every chain assembled as Wen
// & Wilfinger do (eq. 1–2), then eq. (5)–(25) worked through on them. The
// reference every faster route is checked against (tests/unit/kinematics).
#include "ocmb/kinematics/constraint_jacobian.hpp"

#include "core/kinematics/kinematics_internal.hpp"

#include "ocmb/error.hpp"

namespace ocmb {

namespace {

// Wen & Wilfinger: J_T = [J_1 0 … 0]; J_C block rows [J_1 … −J_i …], i = 2..k,
// then one row e_jᵀ per stuck one-axis joint. Stored sparse: O(n) entries for
// n chains of bounded size, where a dense J_C is 6(k−1) × n.
void Assemble(const Mechanism& m, const FaultedState& state, Kinematics& k) {
  const double L = m.characteristic_length;
  const std::vector<int> stuck_ids = ListAxes(m, state, k);
  std::vector<MatrixXd> blocks;
  std::vector<int> offsets;
  int n = 0;
  for (size_t c = 0; c < m.chains.size(); ++c) {
    if (state.chain_lost[c]) continue;
    blocks.push_back(ChainJacobian(m.chains[c], m.p_BO_B, L));
    offsets.push_back(n);
    n += static_cast<int>(blocks.back().cols());
  }
  const int chains = static_cast<int>(blocks.size());
  const int m_rows = 6 * std::max(chains - 1, 0) + static_cast<int>(stuck_ids.size());
  k.J_T.resize(6, n);
  k.J_C.resize(m_rows, n);
  if (chains == 0) return;
  using Entry = Eigen::Triplet<double>;
  const auto add_block = [](std::vector<Entry>& entries, int row, int col, const MatrixXd& B, double sign) {
    for (Eigen::Index c = 0; c < B.cols(); ++c)
      for (Eigen::Index r = 0; r < B.rows(); ++r)
        if (B(r, c) != 0) entries.emplace_back(row + static_cast<int>(r), col + static_cast<int>(c), sign * B(r, c));
  };
  std::vector<Entry> t_entries, c_entries;
  add_block(t_entries, 0, 0, blocks[0], 1.0);
  for (int i = 1; i < chains; ++i) {
    add_block(c_entries, 6 * (i - 1), 0, blocks[0], 1.0);
    add_block(c_entries, 6 * (i - 1), offsets[i], blocks[i], -1.0);
  }
  for (size_t s = 0; s < stuck_ids.size(); ++s) c_entries.emplace_back(6 * (chains - 1) + static_cast<int>(s), stuck_ids[s], 1.0);
  k.J_T.setFromTriplets(t_entries.begin(), t_entries.end());
  k.J_C.setFromTriplets(c_entries.begin(), c_entries.end());
}

}  // namespace

Kinematics SolveDense(const Mechanism& mechanism, const FaultedState& state, const Options& options) {
  OCMB_DEMAND(mechanism.characteristic_length > 0);
  const double tol = options.rank_tol;
  Kinematics k;
  Assemble(mechanism, state, k);
  const int n_a = static_cast<int>(k.active_ids.size());

  // eq. (11), (20): internal force is resolvable iff N(J_Cᵀ) = {0}. First, so
  // that its dense copy of J_C is gone before J_Cp's factors exist.
  {
    const VectorXd s_C = SingularValues(MatrixXd(k.J_C));  // the rank alone: no U (rows²) or V (joints²)
    k.rank_J_C = DecideRank("resolvability", "J_C", s_C, s_C.size() > 0 ? s_C(0) : 0.0, tol);
    k.constraint_rows = static_cast<int>(k.J_C.rows());
    k.dependent_constraints = k.constraint_rows - k.rank_J_C.rank;
  }

  const MatrixXd J_Ta = DenseColumns(k.J_T, k.active_ids), J_Tp = DenseColumns(k.J_T, k.passive_ids);
  const MatrixXd J_Ca = DenseColumns(k.J_C, k.active_ids);
  MatrixXd A;  // ᴸJ̃_Cp J_Ca
  {
    // eq. (5): ᴸJ̃_Cp, ᴿJ̃_Cp and J_Cp⁺ from one SVD J_Cp = U Σ Vᵀ, its factors
    // applied, never formed: Uᵀ J_Ca and J_Tp V are all eq. (5)–(7) use of them
    // (J_Cp, factored in place, is the dense path's one quadratic need).
    const AppliedSvd svd_Cp = ApplySvd(DenseColumns(k.J_C, k.passive_ids), J_Ca, J_Tp);
    k.rank_J_Cp = DecideRank("passive_mobility", "J_Cp", svd_Cp.s, svd_Cp.s.size() > 0 ? svd_Cp.s(0) : 0.0, tol);
    const Eigen::Index r = k.rank_J_Cp.rank;

    // eq. (6): unactuated task motion J_Tp ᴿJ̃_Cp = (J_Tp V)'s last columns; scale by its factors' norms.
    const Svd svd_U = FullSvd(svd_Cp.D_V.rightCols(svd_Cp.D_V.cols() - r));
    k.rank_unactuated = DecideRank("unactuated_motion", "J_Tp*R(J_Cp)", svd_U.s, SpectralNorm(J_Tp), tol);
    k.unactuated_task_motion = RangeBasis(svd_U, k.rank_unactuated.rank);

    // eq. (6): J = J_Ta − J_Tp J_Cp⁺ J_Ca, J_Cp⁺ = V_r Σ_r⁻¹ U_rᵀ.
    k.J = J_Ta - svd_Cp.D_V.leftCols(r) * svd_Cp.s.head(r).cwiseInverse().asDiagonal() * svd_Cp.Ut_C.topRows(r);
    // ᴸJ̃_Cp = (U's last columns)ᵀ.
    A = svd_Cp.Ut_C.bottomRows(svd_Cp.Ut_C.rows() - r);
  }
  if (k.active_ids.empty() && k.passive_ids.empty()) {
    k.unactuated_task_motion = MatrixXd::Identity(6, 6);  // nothing holds the payload
    k.rank_unactuated.rank = 6;
  }
  FixSigns(k.unactuated_task_motion);
  k.stable = k.unactuated_task_motion.cols() == 0;

  // eq. (7), (9), (25): constrained active joints T = ᴿ(ᴸJ̃_Cp J_Ca).
  const double scale_A = A.rows() > 0 ? SpectralNorm(J_Ca) : 0;
  const Svd svd_A = RightSvd(std::move(A));  // T and the τ_η directions are right singular vectors
  k.rank_constrained = DecideRank("constrained_actuators", "L(J_Cp)*J_Ca", svd_A.s, scale_A, tol);
  k.redundant_constraints = k.rank_constrained.rank;
  k.case_number = k.redundant_constraints == 0 ? 1 : 2;
  k.T = k.redundant_constraints == 0 ? MatrixXd::Identity(n_a, n_a)
                                     : RightAnnihilator(svd_A, k.redundant_constraints);
  k.tau_eta_directions = svd_A.V.leftCols(k.redundant_constraints);
  FixSigns(k.tau_eta_directions);

  // eq. (10): J̄ = J T and DOF = rank J̄. With unactuated motion, J̄ depends on
  // the metric of J_Cp⁺; its part orthogonal to that motion does not, so keep that.
  k.Jbar = k.J * k.T;
  if (!k.stable)
    k.Jbar -= k.unactuated_task_motion * (k.unactuated_task_motion.transpose() * k.Jbar);
  CanonicalBasis(k.T, k.Jbar);
  const Svd svd_Jbar = FullSvd(k.Jbar);
  k.scale_J = SpectralNorm(k.J);
  k.rank_Jbar = DecideRank("dof", "Jbar", svd_Jbar.s, k.scale_J, tol);
  k.dof = k.rank_Jbar.rank;
  return k;
}

}  // namespace ocmb
