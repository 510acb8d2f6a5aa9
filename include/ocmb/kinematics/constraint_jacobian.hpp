#pragma once
/// The dense paper form (§2.1–2.2): J_T and J_C of every chain assembled (Wen
/// & Wilfinger, eq. 1–2), the reference every faster route is checked against.
#include "ocmb/kinematics/kinematics.hpp"

namespace ocmb {

/// The dense paper form: assembles J_T and J_C (one block row per chain 2..k,
/// one row e_jᵀ per stuck axis) and works through eq. (5)–(25). Lost chains
/// are left out. T's basis is canonical: the right singular vectors of J̄,
/// signs fixed.
Kinematics SolveDense(const Mechanism& mechanism, const FaultedState& state, const Options& options);

}  // namespace ocmb
