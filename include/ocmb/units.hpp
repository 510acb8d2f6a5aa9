#pragma once
/// Units (docs/conventions.md): π and degrees, and the scalings
/// between the dimensionless problem every rank decision is made on (lengths
/// divided by the characteristic length L) and the file's units.
///
/// A dimensionless twist is V' = [ω; v/L] and a prismatic rate θ̇' = θ̇/L, so
///   V = D_V V',   D_V = diag(1, 1, 1, L, L, L),
///   θ̇_a = D_a θ̇'_a,   D_a = L on prismatic actuators, 1 on revolute ones,
/// and a wrench f = [torque; force] (fᵀV is power) becomes f' = D_V f.
#include <Eigen/Dense>
#include <string>

namespace ocmb {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadiansPerDegree = kPi / 180;

/// Radians per unit of a file's angle unit: π/180 for "deg", else 1 ("rad").
inline double RadiansPer(const std::string& angle_unit) { return angle_unit == "deg" ? kRadiansPerDegree : 1.0; }

/// D_V = diag(1, 1, 1, L, L, L): a dimensionless twist to file units (V = D_V V'),
/// and a file-unit wrench to the dimensionless one (f' = D_V f).
inline Eigen::Matrix<double, 6, 1> TwistScale(double L) {
  Eigen::Matrix<double, 6, 1> D_V;
  D_V << 1, 1, 1, L, L, L;
  return D_V;
}

/// D_a's entry for one actuator: L for a prismatic rate, 1 for a revolute one.
inline double ActuatorRateScale(bool prismatic, double L) { return prismatic ? L : 1.0; }

}  // namespace ocmb
