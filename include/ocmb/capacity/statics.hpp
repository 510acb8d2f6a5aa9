#pragma once
/// The static force model of paper §2.2 for one fault state, on the
/// dimensionless problem of Kinematics: payload force f' = [torque; force·L],
/// prismatic actuator force τ' = τ·L, so that τ'ᵀθ̇' = τᵀθ̇ and f'ᵀV' = fᵀV.
#include <Eigen/Dense>

#include "ocmb/kinematics/kinematics.hpp"

namespace ocmb {

struct StaticForces {
  /// Eq. (13): f has no component along the unactuated task motion (else no
  /// actuator force and internal force balance it; the rest is then meaningless).
  bool balanced = true;
  VectorXd tau_bar;  ///< eq. (19): τ̄ = J̄ᵀ f, one per column of T
  VectorXd tau;      ///< eq. (18): τ = T τ̄ + (ᴸT̃)ᵀ τ_η, one per active joint
  VectorXd f_eta;    ///< eq. (21): the redundant internal force, one per row of ᴸJ̃_Cp
  VectorXd f_C;      ///< eq. (14): the internal force, one per row of J_C
};

/// τ̄ and τ (eq. 18–19) from T and J̄ of either method; `tau_eta` holds the
/// coordinates along k.tau_eta_directions (n_a − n̄ of them; empty means 0,
/// the paper's minimum-norm choice). f_eta and f_C are left empty.
StaticForces ActuatorForces(const Kinematics& k, const VectorXd& f, const VectorXd& tau_eta = {});

/// Everything of eq. (13)–(21) from the dense form (k from SolveDense: J_T and
/// J_C assembled): τ̄ and τ as ActuatorForces, then f_η (eq. 21) and f_C (eq. 14),
/// which together satisfy [τ; 0] = J_Tᵀ f + J_Cᵀ f_C (eq. 11) when balanced.
StaticForces SolveStatics(const Kinematics& dense, const VectorXd& f, const VectorXd& tau_eta = {});

}  // namespace ocmb
