#pragma once
/// Relative manipulability of the whole ellipsoids (
/// docs/optimize.md; Ukidve, McInroy & Jafari 2008; Roberts, Yu & Maciejewski 2008):
/// the product of the velocity ellipsoid's semi-axes {J̄ q : |q| = 1} over the
/// nominal mechanism's, and of the force ellipsoid's, whose semi-axes are their
/// inverses (paper §2.3), on the dimensionless problem.
#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <vector>

#include "ocmb/model/fault.hpp"
#include "ocmb/model/mechanism.hpp"

namespace ocmb {

/// The product of the `dof` largest singular values of the dimensionless J̄
/// (6 × n̄): the velocity ellipsoid's volume up to a constant.
double VelocityVolume(const Eigen::Ref<const Eigen::MatrixXd>& Jbar, int dof);

struct ManipulabilityRatios {
  double velocity_ratio = 0;  ///< Π velocity semi-axes / nominal; 0 when unstable or the DOF drops
  double force_ratio = 0;     ///< Π force semi-axes / nominal = 1 / velocity_ratio; 0 likewise
};

/// The ratios of a fault set from its volume, stability and DOF against the
/// nominal volume and DOF.
ManipulabilityRatios RatiosOverNominal(double volume, bool stable, int dof, double nominal_volume, int nominal_dof);

/// n when `universe` is a lost-strut or a free-strut (torque failure) universe
/// of an n-strut hexapod: one fault of one kind per strut, every strut. Then
/// r² = force_ratio² = det(M_fᵀM_f)/det(MᵀM), and by Cauchy–Binet its mean
/// over all k-sets is C(n−k, 6)/C(n, 6) whatever the geometry. 0 otherwise.
int CauchyBinetStruts(const Mechanism& mechanism, const std::vector<Fault>& universe);

/// C(n−k, 6)/C(n, 6): the mean r² over the k-sets of an n-strut platform's
/// lost-strut universe (Cauchy–Binet).
double ExpectedMeanR2(int n, int k);

}  // namespace ocmb
