// The text report: for a person reading a terminal. What the mechanism is, the
// verdict and its reasons first, then the numbers behind them.
#include <cmath>
#include <cstdio>
#include <string>

#include "common/number_text.hpp"
#include "ocmb/io/report/report.hpp"

namespace ocmb::io {

namespace {

std::string G(double x, int digits = 4) { return std::isfinite(x) ? Significant(SnapToZero(x), digits) : "unbounded"; }

// Small numbers (residuals, margins) in exponent form; rounding noise written
// 0 as in the JSON report.
std::string E(double x) {
  if (!std::isfinite(x)) return "-";
  return SnapToZero(x) == 0 ? "0" : Scientific(x, 2);
}

std::string List(const Eigen::VectorXd& v, int digits = 4) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + G(v[i], digits);
  return s;
}

std::string Coordinates(const std::vector<int>& c) {
  std::string s;
  for (size_t i = 0; i < c.size(); ++i) s += (i ? ", " : "") + std::string(kTaskCoordinateNames[c[i]]);
  return s;
}

// A matrix with row labels, fixed-width columns.
void Matrix(std::ostream& out, const Eigen::MatrixXd& M, const std::vector<std::string>& labels) {
  size_t width = 0;
  for (const std::string& l : labels) width = std::max(width, l.size());
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    const std::string label = r < static_cast<Eigen::Index>(labels.size()) ? labels[r] : "";
    out << "    " << label << std::string(width - label.size(), ' ') << "  ";
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      const std::string x = Fixed(std::abs(M(r, c)) < 5e-7 ? 0.0 : M(r, c), 6);  // a 6-decimal -0 is 0
      out << std::string(x.size() < 10 ? 10 - x.size() : 0, ' ') << x;
    }
    out << "\n";
  }
}

std::string Direction(const Eigen::VectorXd& v) {
  // A 6-vector [ω; v/L] named by its coordinates, largest first.
  std::string s;
  for (int i = 0; i < 6 && i < v.size(); ++i) {
    if (std::abs(v[i]) < 1e-6) continue;
    s += (s.empty() ? "" : " ") + std::string(v[i] < 0 ? "-" : "+") + G(std::abs(v[i]), 3) +
         kTaskCoordinateNames[i];
  }
  return s.empty() ? "0" : s;
}

std::string Vector3Text(const Vector3d& v) { return "[" + G(v.x()) + ", " + G(v.y()) + ", " + G(v.z()) + "]"; }

// "turn about [0, 0, 1] through [1, 2, 0] in, pitch 0 in/rad" or "slide along [1, 0, 0]".
std::string ScrewText(const Analysis& a, const Eigen::VectorXd& twist) {
  const ScrewAxis s = ScrewOf(twist, a.characteristic_length, a.payload_origin);
  if (s.translation) return "slide along " + Vector3Text(s.direction);
  return "turn about " + Vector3Text(s.direction) + " through " + Vector3Text(s.point) + " " + a.length_unit +
         (std::abs(s.pitch) < 1e-12 ? std::string("") : ", pitch " + G(s.pitch) + " " + a.length_unit + "/rad");
}

// Capacity after faults: utilizations first, then the forces behind them.
void Capacity(const Analysis& a, std::ostream& out) {
  const CapacityResult& c = *a.capacity;
  const std::string torque = a.force_unit + "·" + a.length_unit;
  out << "Capacity after faults (100 % = at the limits; the redundancy used at its best):\n";
  if (c.load) {
    out << "  load utilization: " << PercentText(c.load_utilization) << " (nominal " << PercentText(c.nominal_load_utilization)
        << "): " << (c.load_holds ? "held" : "NOT held") << "\n";
    out << "    worst vertex of the load box w = [" << List(c.worst_load_vertex) << "] (" << torque << ", "
        << a.force_unit << ")\n";
    if (!c.limiting.empty()) {
      out << "    at their limit there:";
      for (const std::string& l : c.limiting) out << " " << l;
      out << "\n";
    }
    out << "  actuator forces for the load without disturbance (tau = T Jbar^T f, tau_eta = 0):\n";
    size_t width = 0;
    for (const std::string& n : c.actuators) width = std::max(width, n.size());
    for (size_t i = 0; i < c.actuators.size(); ++i) {
      const double now = c.actuator_forces[static_cast<Eigen::Index>(i)];
      const double before = c.nominal_actuator_forces[static_cast<Eigen::Index>(i)];
      out << "    " << c.actuators[i] << std::string(width - c.actuators[i].size(), ' ') << "  "
          << (std::isnan(now) ? std::string("none (free or lost)") : G(now)) << " (nominal " << G(before) << ")\n";
    }
  }
  if (c.rates) {
    out << "  rate utilization: " << PercentText(c.rate_utilization) << " (nominal " << PercentText(c.nominal_rate_utilization)
        << "): " << (c.rates_reached ? "reached" : "NOT reached") << "\n";
    if (c.worst_rate_vertex.size() > 0 && std::isfinite(c.rate_utilization)) {
      std::string vertex;  // task rates as stored: rad/s for rotations, length unit/s for translations
      for (Eigen::Index k = 0; k < c.worst_rate_vertex.size(); ++k)
        vertex += (k ? ", " : "") + G(c.worst_rate_vertex[k]) + " " +
                  (a.task.required[static_cast<size_t>(k)] < 3 ? std::string("rad/s") : a.length_unit + "/s");
      out << "    worst vertex of the rate box [" << Coordinates(a.task.required) << "] = [" << vertex << "]\n";
      if (!c.rate_limiting.empty()) {
        out << "    at their limit there:";
        for (const std::string& l : c.rate_limiting) out << " " << l;
        out << "\n";
      }
    }
  }
  out << "\n";
}

}  // namespace

void WriteTextReport(const Analysis& a, std::ostream& out) {
  const std::string& unit = a.length_unit;
  out << "ocmb analyze: " << a.mechanism << "\n";
  out << "  " << a.joints() << " one-axis joints (" << a.active() << " active, " << a.passive()
      << " passive), " << a.constraints() << " constraint rows; L = " << G(a.characteristic_length)
      << " " << unit << "\n";
  out << "  faults: ";
  if (a.faults.empty()) out << "none (nominal)";
  for (size_t i = 0; i < a.faults.size(); ++i) out << (i ? ", " : "") << a.faults[i];
  out << "\n\n";

  out << "Verdict: " << VerdictHeadline(a.verdict.status) << (a.ill_conditioned ? " (ill-conditioned)" : "")
      << "\n";
  for (const std::string& r : VerdictReasons(a)) out << "  - " << r << "\n";
  out << "\n";

  out << "Degrees of freedom: " << a.dof() << " (nominal " << a.nominal_dof << ")\n";
  out << "Redundant constraints: " << a.redundant_constraints();
  if (a.case_number() == 2)
    out << " (case 2: the actuators are constrained; T is " << a.T_file.rows() << "x" << a.T_file.cols() << ")\n";
  else
    out << " (case 1: the actuators move freely; T spans every actuator rate, shown below in J̄'s basis)\n";
  out << "Stable: " << (a.stable() ? "yes" : "no");
  if (!a.stable()) {
    out << "; unactuated task motion along";
    for (Eigen::Index c = 0; c < a.dimensionless.unactuated_task_motion.cols(); ++c)
      out << " [" << Direction(a.dimensionless.unactuated_task_motion.col(c)) << "]";
    out << "\n";
    for (Eigen::Index c = 0; c < a.dimensionless.unactuated_task_motion.cols(); ++c)
      out << "  unactuated: " << ScrewText(a, a.dimensionless.unactuated_task_motion.col(c)) << "\n";
  } else {
    out << "\n";
  }
  if (a.lost_motion.cols() > 0) {
    out << "Lost motion (nominal twists the faults took away" <<
        (a.lost_motion.cols() > 1 ? "; a basis: every combination is lost too" : "") << "):\n";
    for (Eigen::Index c = 0; c < a.lost_motion.cols(); ++c)
      out << "  lost: " << ScrewText(a, a.lost_motion.col(c)) << "\n";
  }
  const TaskResult& t = a.task;
  if (t.given)
    out << "Task " << Coordinates(t.required) << ": rank " << t.rank.rank << " of " << t.required.size();
  else
    out << "Task (none given: every nominal DOF is required): DOF " << a.dof() << " of " << a.nominal_dof;
  out << (t.available ? ", available" : ", NOT available") << "\n";
  if (!t.physical_unit.empty())
    out << "  semi-axes: " << List(t.semi_axes_physical) << " " << t.physical_unit << " (nominal "
        << List(t.nominal_semi_axes_physical) << ")\n";
  out << "  semi-axes (dimensionless): " << List(t.semi_axes) << " (nominal " << List(t.nominal_semi_axes) << ")\n";
  out << "  manipulability: " << G(t.manipulability_ratio) << " x nominal"
      << (a.stable() ? "" : " (unstable: the payload moves with the actuators locked, so no task motion is commanded)")
      << "\n\n";

  std::vector<std::string> rows = {"rx", "ry", "rz", "x", "y", "z"};
  out << "Constrained active-joint map T (theta_a = T theta_bar; columns orthonormal, any "
         "orthonormal basis of the same span is equally valid):\n";
  Matrix(out, a.T_file, a.active_names);
  out << "Jbar = J T (V = Jbar theta_bar; rows rx ry rz in rad, x y z in " << unit << ", per unit of actuator motion):\n";
  Matrix(out, a.Jbar_file, rows);
  out << "\n";

  out << "Velocity ellipsoid (dimensionless, lengths / L):\n";
  for (Eigen::Index i = 0; i < a.velocity.semi_axes.size(); ++i)
    out << "  " << G(a.velocity.semi_axes[i]) << " along [" << Direction(a.velocity.axes.col(i)) << "]\n";
  out << "Force ellipsoid (dimensionless):\n";
  for (Eigen::Index i = 0; i < a.force.semi_axes.size(); ++i)
    out << "  " << G(a.force.semi_axes[i]) << " along [" << Direction(a.force.axes.col(i)) << "]\n";
  for (Eigen::Index i = 0; i < a.force.unbounded_axes.cols(); ++i)
    out << "  unbounded along [" << Direction(a.force.unbounded_axes.col(i))
        << "] (held by the structure, no actuator torque)\n";
  out << "Relative manipulability (products of the semi-axes over nominal): velocity "
      << G(a.manipulability.velocity_ratio) << ", force " << G(a.manipulability.force_ratio)
      << (a.manipulability.force_ratio > 0 ? "" : " (unstable, or the DOF dropped)") << "\n";
  out << "\n";

  if (a.capacity) Capacity(a, out);
  out << "Internal force: " << a.internal_redundant_dimension()
      << " redundant direction(s) (actuator torques that only make the chains fight); "
      << (a.internal_force_resolvable() ? "resolvable" : "NOT resolvable: " +
                                                           std::to_string(a.internal_dependent_dimension()) +
                                                           " dependent constraint(s)")
      << "\n";
  if (a.hexapod) {
    const HexapodResult& h = *a.hexapod;
    out << "Stewart relation (eq. 32): ||M Jbar - T|| = " << E(h.residual_M_Jbar_minus_T) << "\n";
    out << "Strut lengths [" << unit << "]: ";
    for (Eigen::Index i = 0; i < h.strut_lengths.size(); ++i)
      out << (i ? ", " : "") << h.strut_names[i] << " " << G(h.strut_lengths[i], 6);
    out << "\n";
    if (h.has_stroke) out << "Within stroke: " << (h.within_stroke ? "yes" : "no") << "\n";
  }
  out << "Counting estimate (paper 3.3): n = " << a.counting.n << ", m1 = " << a.counting.m1
      << ", m2 = " << a.counting.m2 << " -> " << (a.counting.stable ? "stable" : "unstable") << "\n";
  out << "Rank decisions (singular values relative to the factors' norms; rank_tol = " << G(a.rank_tol, 3) << "):\n";
  for (const RankDecision& d : a.rank_margins)
    out << "  " << d.what << " (" << d.matrix << "): rank " << d.rank << ", smallest kept " << E(d.smallest_kept)
        << ", largest dropped " << E(d.largest_dropped) << (d.ill_conditioned ? "  ILL-CONDITIONED" : "")
        << "\n";
}

}  // namespace ocmb::io
