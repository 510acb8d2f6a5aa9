#pragma once
// Helpers both methods share (constraint_jacobian.cpp, reciprocal_wrench.cpp, analysis.cpp), not part
// of the public API.
#include <vector>

#include "ocmb/kinematics/kinematics.hpp"

namespace ocmb {

/// Lists θ (the one-axis joints of the present chains, chain by chain) into
/// k.joint_names, k.active_ids, k.passive_ids and k.active_is_prismatic, and
/// returns the θ indices of the stuck axes. Both methods order θ this way.
std::vector<int> ListAxes(const Mechanism& mechanism, const FaultedState& state, Kinematics& k);

/// T ← T V, J̄ ← J̄ V with J̄ = U Σ Vᵀ, then each column's sign fixed by T.
void CanonicalBasis(MatrixXd& T, MatrixXd& Jbar);

}  // namespace ocmb
