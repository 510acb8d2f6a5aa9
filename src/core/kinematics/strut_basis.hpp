#pragma once
// The constraint of an S-P-S or U-P-S strut in closed form: with every end
// joint passive, N(J_ipᵀ) is one wrench, the force along the strut line (the
// strut's row of M, paper eq. 29). The fast path uses it, instead of a QR of
// J_ip, when a certificate shows that J_ip's rank decision is the SVD's.
#include <Eigen/Dense>

#include "ocmb/model/mechanism.hpp"

namespace ocmb {

/// Which chains have the strut's shape: joint 0 spherical or universal, joint 1
/// one prismatic axis, joint 2 spherical; the shape alone, the geometry is
/// checked by StrutLine.
bool HasStrutShape(const Chain& chain);

/// Lower bound on σ_5(J_ip) for the strut's passive columns (dimensionless,
/// lengths over L, points relative to the payload origin), when the end
/// joints' axes are orthonormal and pass through their joint points: with
/// ℓ = |t − b| and c = |n · d| (n the universal's normal, d the strut
/// direction; c = 1 for a spherical base),
///   σ_5² ≥ min(0.4, (ℓc)²/12, 1/(2.5 + 12 τ²/(ℓc)²)),
/// τ = |t| (universal base) or min(|b|, |t|) (spherical base). Derivation:
/// for x ⊥ N(J_ip), split the end rotations α (base), β (top) into parts
/// along and across d; with γ = α + β, ‖J_ip x‖² = |γ|² + |t×γ − ℓ d×α|² and
/// |x|² ≤ 2.5|γ|² + 3|α⊥|², two cases on ℓc|α⊥| ≥ 2τ|γ|.
double StrutSigmaBound(const Eigen::Vector3d& b, const Eigen::Vector3d& t, double c, bool spherical_base);

/// W (one unit row, [t × d; d]) of a chain with HasStrutShape whose passive
/// axes are exactly those of joints 0 and 2, when the rank decision is clear:
/// σ_5 above the ill-conditioned band by a factor 2 (StrutSigmaBound less the
/// axes' departure from the assumed structure), and W J_ip below it (for a
/// spherical base σ_6 ≤ ‖W J_ip‖). False otherwise (the QR route decides).
/// `J_i` is the chain Jacobian (dimensionless), `passive` its passive columns.
bool StrutLine(const Chain& chain, const Eigen::Vector3d& p_BO_B, double L, const Eigen::MatrixXd& J_i,
               const std::vector<int>& passive, double tol, Eigen::Matrix<double, 1, 6>* W);

}  // namespace ocmb
