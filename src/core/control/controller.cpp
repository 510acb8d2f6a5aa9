// The per-cycle maps: FastAnalyzer::Evaluate's dimensionless T and J̄ (paper
// eq. 9–10, the fast path of fast.hpp), taken to file units and to the command
// map T (S J̄)⁺, on fixed-capacity matrices so that a cycle allocates nothing.
#include "ocmb/control/controller.hpp"

#include <algorithm>

#include "ocmb/error.hpp"
#include "kinematics/small_qr.hpp"
#include "kinematics/small_svd.hpp"

namespace ocmb {

using small::Index;

namespace {

// The first `count` columns of Q for the reflectors of X (X.rows() rows).
void QColumns(const small::Matrix& X, Index count, const small::Vector& tau, small::Matrix& Q) {
  Q.setZero(X.rows(), count);
  Q.topRows(count).setIdentity();
  small::MultiplyQ(X, count, tau, Q);
}

}  // namespace

Controller::Controller(const Mechanism& mechanism, const FaultSet& faults, std::vector<int> task_rows,
                       const Options& options)
    : mechanism_(std::make_unique<Mechanism>(mechanism)),
      state_(ApplyFaults(mechanism, faults)),
      rows_(std::move(task_rows)),
      analyzer_(*mechanism_, options) {
  if (mechanism.hexapod) spec_ = HexapodSpecOf(mechanism);
  if (rows_.empty()) rows_ = mechanism.task_required.empty() ? std::vector<int>{0, 1, 2, 3, 4, 5} : mechanism.task_required;
  for (int r : rows_) OCMB_DEMAND(r >= 0 && r < 6);
  // The reference's rows: the task rows as a set (the verdict's availability is on them).
  std::vector<int> sorted = rows_;
  std::sort(sorted.begin(), sorted.end());
  mechanism_->task_required = sorted;
  // A cycle needs the maps, not the capacity: no load or rates to judge.
  mechanism_->task_rates.resize(0);
  mechanism_->load.reset();
  reference_ = analyzer_.Reference();
  for (size_t c = 0; c < mechanism.chains.size(); ++c) {
    if (state_.chain_lost[c]) continue;
    int axis = 0;
    for (const Joint& j : mechanism.chains[c].joints)
      for (const Axis& a : j.axes) {
        if (state_.active[c][axis++]) {
          prismatic_.push_back(a.kind == AxisKind::kPrismatic);
          active_struts_.push_back(static_cast<int>(c));
        }
      }
  }
}

void Controller::SetPose(const Pose& pose) {
  if (!spec_)
    throw InputError("'" + mechanism_->name + "' is not a hexapod: move a general mechanism by editing its "
                     "joints' axes and points (Controller::mechanism()), then Refresh()");
  SetHexapodPose(*spec_, pose, *mechanism_);
  analyzer_.Refresh();
}

void Controller::Refresh() { analyzer_.Refresh(); }

const CycleMaps& Controller::Evaluate() {
  const FastAnalyzer::Figures f = analyzer_.Evaluate(state_, reference_, FastAnalyzer::Route::kAuto, &dimensionless_);
  maps_.stable = f.stable;
  maps_.dof = f.dof;
  maps_.task_rank = f.task_rank;
  maps_.status = f.status;

  // File units: θ̇_a = D_a θ̇'_a (D_a = L on prismatic rates), V = D_V V' (D_V = diag(1, 1, 1, L, L, L)).
  // T_file spans D_a range(T'), orthonormal: D_a T' = T_file R, so J̄_file = D_V J̄' R⁻¹ = D_V J̄' G
  // with G = T'ᵀ D_a⁻¹ T_file (T'ᵀ T' = I).
  const double L = mechanism_->characteristic_length;
  const FastAnalyzer::Maps::Matrix& T = dimensionless_.T;
  const Index n_a = T.rows(), n_bar = T.cols();
  const bool all_prismatic = std::all_of(prismatic_.begin(), prismatic_.end(), [](bool p) { return p; });
  const bool none_prismatic = std::none_of(prismatic_.begin(), prismatic_.end(), [](bool p) { return p; });
  small::Matrix T_file;
  small::SixRows Jbar(6, n_bar);
  if (all_prismatic || none_prismatic) {  // D_a = s I: T' is orthonormal in file units too, G = I / s
    T_file = T;
    Jbar = dimensionless_.Jbar;
    if (all_prismatic) Jbar /= L;
  } else {
    small::Matrix X = T;
    for (Index i = 0; i < n_a; ++i)
      if (prismatic_[static_cast<size_t>(i)]) X.row(i) *= L;
    small::Vector tau;
    small::FactorColumns(X, n_bar, tau);
    QColumns(X, n_bar, tau, T_file);
    small::Matrix D_inverse_T = T_file;
    for (Index i = 0; i < n_a; ++i)
      if (prismatic_[static_cast<size_t>(i)]) D_inverse_T.row(i) /= L;
    small::Matrix G(n_bar, n_bar);
    G.noalias() = T.transpose().lazyProduct(D_inverse_T);
    Jbar.noalias() = dimensionless_.Jbar.lazyProduct(G);
  }
  Jbar.bottomRows(3) *= L;
  maps_.T = T_file;
  maps_.Jbar = Jbar;

  // The command map T (S J̄)⁺, the pseudo-inverse truncated at the decided task rank.
  const Index task = static_cast<Index>(rows_.size());
  small::SixRows SJbar(task, n_bar);
  for (Index k = 0; k < task; ++k) SJbar.row(k) = Jbar.row(rows_[static_cast<size_t>(k)]);
  maps_.SJbar = SJbar;
  small::Matrix K = small::Matrix::Zero(n_a, task);
  if (n_bar > 0 && maps_.task_rank == task && task <= n_bar) {
    // Full row rank: (S J̄)ᵀ = Q R, so (S J̄)⁺ = Q R⁻ᵀ.
    small::Matrix Y = SJbar.transpose();
    small::Vector tau;
    small::FactorColumns(Y, task, tau);
    small::Matrix Q;
    QColumns(Y, task, tau, Q);
    small::SixCols R_inverse;
    small::InvertTriangle(Y, task, R_inverse);
    small::Matrix TQ(n_a, task);
    TQ.noalias() = T_file.lazyProduct(Q);
    K.noalias() = TQ.lazyProduct(R_inverse.transpose());
  } else if (n_bar > 0 && maps_.task_rank > 0) {  // rank-deficient: the truncated SVD
    const small::Svd svd(small::Matrix(SJbar), Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Index r = std::min<Index>(maps_.task_rank, svd.singularValues().size());
    small::Matrix pseudo_inverse(n_bar, task);
    pseudo_inverse.noalias() = svd.matrixV().leftCols(r) *
                               svd.singularValues().head(r).cwiseInverse().asDiagonal() *
                               svd.matrixU().leftCols(r).transpose();
    K.noalias() = T_file * pseudo_inverse;
  }
  maps_.command_map = K;

  // Hexapods: M's rows [((p_T − O) × u)ᵀ, uᵀ] of the struts whose actuator is active (eq. 29).
  if (mechanism_->hexapod) {
    maps_.M.resize(n_a, 6);
    for (Index i = 0; i < n_a; ++i) {
      const StrutGeometry& s = mechanism_->hexapod->struts[static_cast<size_t>(active_struts_[static_cast<size_t>(i)])];
      const Vector3d u = (s.p_BT_B - s.p_BB_B).normalized();
      maps_.M.row(i) << (s.p_BT_B - mechanism_->p_BO_B).cross(u).transpose(), u.transpose();
    }
  }
  return maps_;
}

}  // namespace ocmb
