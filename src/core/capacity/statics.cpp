#include "ocmb/capacity/statics.hpp"

#include "ocmb/capacity/capacity.hpp"
#include "ocmb/error.hpp"

namespace ocmb {

StaticForces ActuatorForces(const Kinematics& k, const VectorXd& f, const VectorXd& tau_eta) {
  OCMB_DEMAND(f.size() == 6 && (tau_eta.size() == 0 || tau_eta.size() == k.tau_eta_directions.cols()));
  StaticForces s;
  // Eq. (13): (J_Tp ᴿJ̃_Cp)ᵀ f = 0, relative to f.
  s.balanced = (k.unactuated_task_motion.transpose() * f).norm() <= 1e-9 * f.norm();
  s.tau_bar = k.Jbar.transpose() * f;  // eq. (19)
  if (HeldByStructure(k.Jbar, Vector6d(f))) s.tau_bar.setZero();  // held by the structure (capacity.hpp)
  s.tau = k.T * s.tau_bar;             // eq. (18)
  if (tau_eta.size() > 0) s.tau += k.tau_eta_directions * tau_eta;
  return s;
}

StaticForces SolveStatics(const Kinematics& k, const VectorXd& f, const VectorXd& tau_eta) {
  OCMB_DEMAND(k.J_T.cols() == static_cast<Eigen::Index>(k.joint_names.size()));  // the dense form
  StaticForces s = ActuatorForces(k, f, tau_eta);
  const MatrixXd J_Tp = DenseColumns(k.J_T, k.passive_ids), J_Ca = DenseColumns(k.J_C, k.active_ids);
  const Svd svd_Cp = FullSvd(DenseColumns(k.J_C, k.passive_ids));
  const int rank = k.rank_J_Cp.rank;
  const MatrixXd L_Cp = LeftAnnihilator(svd_Cp, rank);  // ᴸJ̃_Cp
  // Eq. (21): f_η = ((ᴸJ̃_Cp J_Ca)ᵀ)⁺ (τ − Jᵀ f), the minimum-norm one when
  // dependent constraints leave part of it unresolvable (eq. 20).
  const MatrixXd A_T = (L_Cp * J_Ca).transpose();
  const Svd svd_A = FullSvd(A_T);
  s.f_eta = PseudoInverse(svd_A, k.rank_constrained.rank) * (s.tau - k.J.transpose() * f);
  // Eq. (14): f_C = −(J_Tp J_Cp⁺)ᵀ f + (ᴸJ̃_Cp)ᵀ f_η.
  s.f_C = -(J_Tp * PseudoInverse(svd_Cp, rank)).transpose() * f + L_Cp.transpose() * s.f_eta;
  return s;
}

}  // namespace ocmb
