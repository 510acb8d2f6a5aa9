#include "core/kinematics/strut_basis.hpp"

#include <algorithm>
#include <cmath>

#include "ocmb/numerics/linalg.hpp"

namespace ocmb {

bool HasStrutShape(const Chain& chain) {
  if (chain.joints.size() != 3) return false;
  const Joint &base = chain.joints[0], &actuator = chain.joints[1], &top = chain.joints[2];
  return (base.type == JointType::kSpherical || base.type == JointType::kUniversal) && base.p_BJ_B &&
         actuator.type == JointType::kPrismatic && actuator.axes.size() == 1 &&
         top.type == JointType::kSpherical && top.p_BJ_B;
}

double StrutSigmaBound(const Eigen::Vector3d& b, const Eigen::Vector3d& t, double c, bool spherical_base) {
  const double lc = (t - b).norm() * c;
  if (!(lc > 0)) return 0;
  const double tau = spherical_base ? std::min(b.norm(), t.norm()) : t.norm();
  const double square = std::min({0.4, lc * lc / 12, 1 / (2.5 + 12 * tau * tau / (lc * lc))});
  return std::sqrt(square);
}

namespace {

// ‖UᵀU − I‖_F of a joint's axis directions U (∞ unless all revolute).
double GramError(const Joint& joint) {
  const int n = static_cast<int>(joint.axes.size());
  double gram = 0;
  for (int i = 0; i < n; ++i) {
    const Axis& a = joint.axes[static_cast<size_t>(i)];
    if (a.kind != AxisKind::kRevolute) return HUGE_VAL;
    for (int j = 0; j < n; ++j) {
      const double e = a.u_B.dot(joint.axes[static_cast<size_t>(j)].u_B) - (i == j ? 1.0 : 0.0);
      gram += e * e;
    }
  }
  return std::sqrt(gram);
}

// How far a joint's columns of J_ip can be from those of orthonormal axes through
// its point (the bound's structure): ‖ΔU‖_F ≤ √n ‖UᵀU − I‖ for the directions,
// each moving its column by at most |Δe| (1 + |r|), plus each axis point's offset
// |q − p| / L.
double Departure(const Joint& joint, double gram_error, const Eigen::Vector3d& p_BO_B, double L) {
  double offset = 0;
  for (const Axis& a : joint.axes) offset += (a.p_BQ_B - *joint.p_BJ_B).norm() / L;
  const double r = (*joint.p_BJ_B - p_BO_B).norm() / L;
  return static_cast<double>(joint.axes.size()) * gram_error * (1 + r) + offset;
}

}  // namespace

bool StrutLine(const Chain& chain, const Eigen::Vector3d& p_BO_B, double L, const Eigen::MatrixXd& J_i,
               const std::vector<int>& passive, double tol, Eigen::Matrix<double, 1, 6>* W) {
  const Joint &base = chain.joints[0], &top = chain.joints[2];
  const int n_base = static_cast<int>(base.axes.size());
  if (passive.size() != static_cast<size_t>(n_base + 3)) return false;
  for (int j = 0; j < n_base + 3; ++j)  // every end axis passive, the actuator not
    if (passive[static_cast<size_t>(j)] != (j < n_base ? j : j + 1)) return false;
  const Eigen::Vector3d b = (*base.p_BJ_B - p_BO_B) / L, t = (*top.p_BJ_B - p_BO_B) / L;
  const double length = (t - b).norm();
  if (!(length > 0)) return false;
  const Eigen::Vector3d d = (t - b) / length;
  const bool spherical_base = base.type == JointType::kSpherical;
  const double base_error = GramError(base), top_error = GramError(top);
  // c of the orthonormalised axes is within 3 ‖UᵀU − I‖ of this one.
  const double c = spherical_base ? 1.0
                                  : std::abs(base.axes[0].u_B.cross(base.axes[1].u_B).dot(d)) - 3 * base_error;
  const double slack = Departure(base, base_error, p_BO_B, L) + Departure(top, top_error, p_BO_B, L);
  Eigen::Matrix<double, 1, 6> w;
  w << t.cross(d).transpose(), d.transpose();
  w /= w.norm();
  double upper2 = 0, largest2 = 0, residual2 = 0;
  for (int id : passive) {
    const auto column = J_i.col(id);
    const double norm2 = column.squaredNorm(), r = w.dot(column);
    upper2 += norm2;
    largest2 = std::max(largest2, norm2);
    residual2 += r * r;
  }
  const double keep = kClearOfBand * tol * std::sqrt(upper2), drop = tol / kClearOfBand * std::sqrt(largest2);
  if (!(StrutSigmaBound(b, t, c, spherical_base) - slack > keep) || !(std::sqrt(residual2) < drop)) return false;
  *W = w;
  return true;
}

}  // namespace ocmb
