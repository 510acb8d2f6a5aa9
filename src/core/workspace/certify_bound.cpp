// The bound of the certified workspace (include/ocmb/workspace/certify.hpp):
// strut lines enclosed over a box of poses, and Weyl's inequality on the
// matrices of the fault set's full-rank conditions.
#include "ocmb/workspace/certify.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "core/kinematics/strut_basis.hpp"
#include "ocmb/error.hpp"
#include "ocmb/numerics/linalg.hpp"

namespace ocmb {

namespace {

using interval_detail::Down;
using interval_detail::Up;
using IVec3 = std::array<Interval, 3>;

IVec3 Cross(const IVec3& a, const IVec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// R = Rz(yaw) Ry(pitch) Rx(roll) (RotationFromRpy) over intervals of the angles.
std::array<IVec3, 3> RotationOver(const IVec3& rpy) {
  const Interval sr = Sin(rpy[0]), cr = Cos(rpy[0]), sp = Sin(rpy[1]), cp = Cos(rpy[1]), sy = Sin(rpy[2]),
                 cy = Cos(rpy[2]);
  return {IVec3{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
          IVec3{sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr}, IVec3{-sp, cp * sr, cp * cr}};
}

}  // namespace

Pose OffsetPose(const Pose& centre, const std::array<double, 6>& offset) {
  Pose p = centre;
  for (int k = 0; k < 3; ++k) {
    p.rpy[k] += offset[k];
    p.p_BP_B[k] += offset[3 + k];
  }
  return p;
}

double CertifyMargin(double rank_tol) { return rank_tol * kIllConditionedBand * kCertifyBridge; }

StrutLineBounds BoundStrutLines(const HexapodSpec& spec, const Pose& centre, const PoseBox& box, double L) {
  IVec3 rpy, p;
  for (int k = 0; k < 3; ++k) {
    rpy[k] = Interval(centre.rpy[k]) + box[k];
    p[k] = Interval(centre.p_BP_B[k]) + box[3 + k];
  }
  const std::array<IVec3, 3> R = RotationOver(rpy);
  StrutLineBounds out;
  for (const StrutSpec& s : spec.struts) {
    IVec3 r, strut, from_base;  // R p_i; t − b = p + R p_i − b; p − b
    for (int k = 0; k < 3; ++k) {
      r[k] = R[k][0] * s.p_PT_P[0] + R[k][1] * s.p_PT_P[1] + R[k][2] * s.p_PT_P[2];
      from_base[k] = p[k] - s.p_BB_B[k];
      strut[k] = from_base[k] + r[k];
    }
    const Interval length = Sqrt(Square(strut[0]) + Square(strut[1]) + Square(strut[2]));
    // (R p_i) × d = (R p_i) × (p − b) / ℓ, since (R p_i) × (R p_i) = 0: one fewer dependency.
    const IVec3 moment = Cross(r, from_base);
    const Interval scaled = length * Interval(L);
    std::array<Interval, 6> line;
    for (int k = 0; k < 3; ++k) {
      line[k] = moment[k] / scaled;
      line[3 + k] = strut[k] / length;
    }
    out.lines.push_back(line);
    out.lengths.push_back(length);
  }
  return out;
}

std::vector<std::array<double, 6>> StrutLinesAt(const HexapodSpec& spec, const Pose& pose, double L) {
  const Eigen::Matrix3d R = RotationFromRpy(pose.rpy);
  std::vector<std::array<double, 6>> out;
  for (const StrutSpec& s : spec.struts) {
    const Vector3d r = R * s.p_PT_P, d = (pose.p_BP_B + r - s.p_BB_B).normalized(), m = r.cross(d) / L;
    out.push_back({m[0], m[1], m[2], d[0], d[1], d[2]});
  }
  return out;
}

SigmaBounds BoundSingularValues(const std::vector<std::array<Interval, 6>>& entries,
                                const std::vector<std::array<double, 6>>& centre) {
  const int rows = static_cast<int>(entries.size());
  OCMB_DEMAND(rows <= kMaxBoundRows);
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxBoundRows, 6>;  // on the stack
  Matrix A(rows, 6);
  double reach2 = 0, frobenius2 = 0;  // ‖A(x) − A_c‖_F² and ‖A_c‖_F², rounded up
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < 6; ++j) {
      A(i, j) = centre[static_cast<size_t>(i)][static_cast<size_t>(j)];
      const double reach = Reach(entries[static_cast<size_t>(i)][static_cast<size_t>(j)], A(i, j));
      reach2 = Up(reach2 + Up(reach * reach));
      frobenius2 = Up(frobenius2 + Up(A(i, j) * A(i, j)));
    }
  }
  SigmaBounds b;
  if (rows == 0) return b;
  const double perturbation = Up(std::sqrt(reach2));
  // σ(A_c)² are the eigenvalues of the Gram matrix G (AᵀA, or AAᵀ when A is
  // wide: at most 6×6). Forming G in floating point errs by ≤ γ_m‖A‖_F²
  // (m = the inner dimension ≤ rows), and the symmetric eigensolver is backward
  // stable, ≤ p(6)·ε·‖G‖₂ ≤ p(6)·ε·‖A‖_F²: (rows + 1024)·ε·‖A‖_F² exceeds both
  // many times over.
  using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  const Gram G = rows >= 6 ? Gram(A.transpose() * A) : Gram(A * A.transpose());
  const Eigen::SelfAdjointEigenSolver<Gram> eigen(G, Eigen::EigenvaluesOnly);
  const double error = Up(Up((rows + 1024) * std::numeric_limits<double>::epsilon()) * frobenius2);
  const double smallest = Down(eigen.eigenvalues()[0] - error), largest = Up(eigen.eigenvalues()[G.rows() - 1] + error);
  const double sigma_min = smallest > 0 ? Down(std::sqrt(smallest)) : 0.0;
  const double sigma_max = std::min(Up(std::sqrt(std::max(largest, 0.0))), Up(std::sqrt(frobenius2)));
  // Weyl: σ_i(A_c + E) lies within ‖E‖₂ ≤ ‖E‖_F of σ_i(A_c).
  b.min_lower = Down(sigma_min - perturbation);
  b.max_upper = Up(sigma_max + perturbation);
  return b;
}

namespace {

// Full rank, clear of the margin: σ_min(A(x)) > margin × σ_max(A(x)) for every x.
bool Clear(const std::vector<std::array<Interval, 6>>& entries, const std::vector<std::array<double, 6>>& centre,
           double margin) {
  const SigmaBounds b = BoundSingularValues(entries, centre);
  return b.min_lower > 0 && b.min_lower > Up(margin * b.max_upper);
}

}  // namespace

bool StabilityProven(const StrutFaults& faults, const StrutLineBounds& bounds,
                     const std::vector<std::array<double, 6>>& centre, double margin) {
  if (!faults.unbounded.empty()) return false;
  // The struts that still transmit a force along their line (every one but
  // the free and the lost) must span the six twist directions.
  std::vector<std::array<Interval, 6>> entries;
  std::vector<std::array<double, 6>> values;
  for (size_t i = 0; i < faults.state.size(); ++i) {
    if (faults.state[i] == StrutState::kFree || faults.state[i] == StrutState::kLost) continue;
    entries.push_back(bounds.lines[i]);
    values.push_back(centre[i]);
  }
  return entries.size() >= 6 && Clear(entries, values, margin);
}

bool TaskProven(const StrutFaults& faults, const std::vector<int>& task_rows, const StrutLineBounds& bounds,
                const std::vector<std::array<double, 6>>& centre, double margin) {
  if (!faults.unbounded.empty()) return false;
  // The motions left are those no stuck strut's line resists (a stuck actuator
  // adds its line to the constraints); they reach every task coordinate iff
  // [stuck lines; task rows] has full row rank.
  std::vector<std::array<Interval, 6>> entries;
  std::vector<std::array<double, 6>> values;
  for (size_t i = 0; i < faults.state.size(); ++i) {
    if (faults.state[i] != StrutState::kStuck) continue;
    entries.push_back(bounds.lines[i]);
    values.push_back(centre[i]);
  }
  for (int r : task_rows) {
    std::array<Interval, 6> row{};
    std::array<double, 6> value{};
    row[static_cast<size_t>(r)] = Interval(1);
    value[static_cast<size_t>(r)] = 1;
    entries.push_back(row);
    values.push_back(value);
  }
  return entries.size() <= 6 && Clear(entries, values, margin);
}

bool ConditionsProven(const StrutFaults& faults, const std::vector<int>& task_rows, const StrutLineBounds& bounds,
                      const std::vector<std::array<double, 6>>& centre, double margin) {
  return StabilityProven(faults, bounds, centre, margin) && TaskProven(faults, task_rows, bounds, centre, margin);
}

bool StrokesProven(const Mechanism& m, const StrutLineBounds& bounds) {
  for (size_t i = 0; i < m.hexapod->struts.size(); ++i) {
    const StrutGeometry& g = m.hexapod->struts[i];
    if (!g.stroke) continue;
    // Inside [min, max] itself: the rule's slack (kStrokeSlack × home length)
    // then covers the rounding of a length computed at any pose in the box.
    const Interval d = bounds.lengths[i] - Interval(g.home_length);
    if (!(d.lo >= (*g.stroke)[0] && d.hi <= (*g.stroke)[1])) return false;
  }
  return true;
}

StrutFaults ToStrutFaults(const Mechanism& m, const FaultSet& faults) {
  StrutFaults out;
  out.state.assign(m.chains.size(), StrutState::kNormal);
  for (const Fault& f : faults) {
    if (f.kind == FaultKind::kLost) {
      out.state[static_cast<size_t>(f.chain)] = StrutState::kLost;
    } else if (f.joint == 1) {  // the strut's actuator (BuildHexapod: base, actuator, top)
      out.state[static_cast<size_t>(f.chain)] = f.kind == FaultKind::kStuck ? StrutState::kStuck : StrutState::kFree;
    } else if (out.unbounded.empty()) {
      out.unbounded = FaultName(m, f);
    }
  }
  return out;
}

std::string UnboundedCriterion(const Mechanism& m) {
  if (!m.hexapod) return "not a hexapod";
  if (static_cast<int>(m.chains.size()) > kMaxBoundRows)
    return "more than " + std::to_string(kMaxBoundRows) + " struts are not bounded";
  for (const Chain& c : m.chains) {
    bool shape = HasStrutShape(c) && c.joints[1].axes[0].active;
    for (int j : {0, 2})
      for (const Axis& a : c.joints[static_cast<size_t>(j)].axes) shape = shape && !a.active;
    if (!shape) return "strut '" + c.name + "' is not S-P-S or U-P-S with an active prismatic joint";
  }
  if (m.min_manipulability_ratio > 0) return "the manipulability threshold (min_manipulability_ratio) is not bounded";
  if (m.load) return "the load (capacity) is not bounded";
  if (m.task_rates.size() > 0) return "the task rates (capacity) are not bounded";
  return "";
}

}  // namespace ocmb
