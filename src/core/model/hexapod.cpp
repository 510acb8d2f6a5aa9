#include "ocmb/model/hexapod.hpp"

#include <cmath>
#include <random>

#include "ocmb/error.hpp"

namespace ocmb {

Eigen::Matrix3d RotationFromRpy(const Vector3d& rpy) {
  using Eigen::AngleAxisd;
  return (AngleAxisd(rpy.z(), Vector3d::UnitZ()) * AngleAxisd(rpy.y(), Vector3d::UnitY()) *
          AngleAxisd(rpy.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

namespace {

// Horizontal and perpendicular to the strut; falls back to x when the strut is vertical.
Vector3d DefaultFirstAxis(const Vector3d& u_home_B) {
  Vector3d a = Vector3d::UnitZ().cross(u_home_B);
  if (a.norm() < 1e-9) a = Vector3d::UnitX();
  return a.normalized();
}

Vector3d SecondAxis(const std::string& strut, const std::string& joint, const Vector3d& first_B, const Vector3d& u_B);

// The joint's structure (type, name, axis count); SetHexapodPose places it.
Joint EndJoint(const std::string& strut, const std::string& name, JointType type, const Vector3d& p_BJ_B,
               const Eigen::Matrix3d& R_BA, const Vector3d& first_axis_B, const Vector3d& u_B) {
  if (type == JointType::kUniversal)
    return MakeUniversal(name, p_BJ_B, first_axis_B, SecondAxis(strut, name, first_axis_B, u_B));
  OCMB_DEMAND(type == JointType::kSpherical);
  return MakeSpherical(name, p_BJ_B, R_BA);
}

}  // namespace

namespace {

// Strut i's geometry at `pose`: the top point, the strut direction, the universal
// joints' axes. Shared by BuildHexapod (which makes the joints) and
// SetHexapodPose (which moves them), so that a rebuilt and a moved platform agree.
struct StrutAtPose {
  Vector3d p_BT_B, u_B, first_B;
  double home_length = 0;
};
StrutAtPose PlaceStrut(const StrutSpec& s, const Pose& home, const Eigen::Matrix3d& R_BP_home, const Pose& pose,
                       const Eigen::Matrix3d& R_BP) {
  StrutAtPose out;
  out.p_BT_B = pose.p_BP_B + R_BP * s.p_PT_P;
  const Vector3d p_BT_home_B = home.p_BP_B + R_BP_home * s.p_PT_P;
  const Vector3d strut_B = out.p_BT_B - s.p_BB_B;
  out.home_length = (p_BT_home_B - s.p_BB_B).norm();
  if (strut_B.norm() <= 1e-12 * (1 + s.p_BB_B.norm()) || out.home_length <= 0)
    throw InputError("strut '" + s.name + "': top equals base; a strut needs non-zero length");
  out.u_B = strut_B.normalized();
  out.first_B = s.base_axis_B ? s.base_axis_B->normalized() : DefaultFirstAxis((p_BT_home_B - s.p_BB_B).normalized());
  return out;
}

// A universal joint's second axis, first × strut.
Vector3d SecondAxis(const std::string& strut, const std::string& joint, const Vector3d& first_B, const Vector3d& u_B) {
  const Vector3d second = first_B.cross(u_B);
  if (second.norm() < 1e-9)
    throw InputError("strut '" + strut + "': the first axis of universal joint '" + joint +
                     "' is along the strut; give a 'base_axis' that is not parallel to the strut");
  return second.normalized();
}

// Moves end joint `j` (spherical: axes R_BA's columns; universal: first, first × strut) to point p.
void PlaceEndJoint(const std::string& strut, Joint& j, const Vector3d& p_BJ_B, const Eigen::Matrix3d& R_BA,
                   const Vector3d& first_B, const Vector3d& u_B) {
  j.p_BJ_B = p_BJ_B;
  if (j.type == JointType::kUniversal) {
    j.axes[0].u_B = first_B;
    j.axes[1].u_B = SecondAxis(strut, j.name, first_B, u_B);
  } else {
    for (int c = 0; c < 3; ++c) j.axes[c].u_B = R_BA.col(c);
  }
  for (Axis& a : j.axes) a.p_BQ_B = p_BJ_B;
}

}  // namespace

Mechanism BuildHexapod(const HexapodSpec& spec, const Pose& pose, const std::string& name) {
  Mechanism m;
  m.name = name;
  HexapodGeometry geometry;
  for (const StrutSpec& s : spec.struts) {
    const StrutAtPose at = PlaceStrut(s, spec.home, RotationFromRpy(spec.home.rpy), pose, RotationFromRpy(pose.rpy));
    Chain chain;
    chain.name = s.name;
    chain.joints.push_back(EndJoint(s.name, "base", s.base_joint, s.p_BB_B, Eigen::Matrix3d::Identity(),
                                    at.first_B, at.u_B));
    chain.joints.push_back(MakePrismatic("actuator", at.u_B, /*active=*/true));
    chain.joints.back().axes[0].force_limit = s.force_limit;
    chain.joints.back().axes[0].velocity_limit = s.velocity_limit;
    chain.joints.push_back(EndJoint(s.name, "top", s.top_joint, at.p_BT_B, Eigen::Matrix3d::Identity(),
                                    at.first_B, at.u_B));
    m.chains.push_back(chain);
    geometry.struts.push_back(StrutGeometry{s.name, s.p_BB_B, at.p_BT_B, at.home_length, s.stroke});
  }
  m.hexapod = geometry;
  SetHexapodPose(spec, pose, m);
  m.characteristic_length = DefaultCharacteristicLength(m);
  return m;
}

void SetHexapodPose(const HexapodSpec& spec, const Pose& pose, Mechanism& m) {
  OCMB_DEMAND(m.hexapod && m.chains.size() == spec.struts.size());
  m.p_BO_B = pose.p_BP_B;
  m.R_BP = RotationFromRpy(pose.rpy);
  const Eigen::Matrix3d R_BP_home = RotationFromRpy(spec.home.rpy);
  for (size_t i = 0; i < spec.struts.size(); ++i) {
    const StrutSpec& s = spec.struts[i];
    const StrutAtPose at = PlaceStrut(s, spec.home, R_BP_home, pose, m.R_BP);
    Chain& chain = m.chains[i];
    PlaceEndJoint(s.name, chain.joints[0], s.p_BB_B, Eigen::Matrix3d::Identity(), at.first_B, at.u_B);
    chain.joints[1].axes[0].u_B = at.u_B;
    PlaceEndJoint(s.name, chain.joints[2], at.p_BT_B, m.R_BP, at.first_B, at.u_B);
    m.hexapod->struts[i].p_BT_B = at.p_BT_B;
  }
}

Eigen::MatrixXd InverseJacobian(const HexapodGeometry& geometry, const Vector3d& p_BO_B,
                                const std::vector<std::string>& chains) {
  std::vector<const StrutGeometry*> rows;
  if (chains.empty()) {
    for (const StrutGeometry& s : geometry.struts) rows.push_back(&s);
  } else {
    for (const std::string& c : chains)
      for (const StrutGeometry& s : geometry.struts)
        if (s.chain == c) rows.push_back(&s);
  }
  Eigen::MatrixXd M(rows.size(), 6);
  for (size_t i = 0; i < rows.size(); ++i) {
    const Vector3d u_B = (rows[i]->p_BT_B - rows[i]->p_BB_B).normalized();
    const Vector3d p_OT_B = rows[i]->p_BT_B - p_BO_B;  // R p_i of eq. (29)
    M.row(i) << p_OT_B.cross(u_B).transpose(), u_B.transpose();
  }
  return M;
}

Eigen::VectorXd StrutLengths(const HexapodGeometry& geometry) {
  Eigen::VectorXd l(geometry.struts.size());
  for (size_t i = 0; i < geometry.struts.size(); ++i)
    l[i] = (geometry.struts[i].p_BT_B - geometry.struts[i].p_BB_B).norm();
  return l;
}

Mechanism RebuildHexapod(const Mechanism& base, const HexapodSpec& spec, const Pose& pose) {
  Mechanism m = BuildHexapod(spec, pose, base.name);
  m.length_unit = base.length_unit;
  m.task_required = base.task_required;
  m.min_manipulability_ratio = base.min_manipulability_ratio;
  m.task_rates = base.task_rates;
  m.load = base.load;
  m.force_unit = base.force_unit;
  m.characteristic_length = base.characteristic_length;
  // The home lengths are the model's: a spec recovered at another pose (HexapodSpecOf) keeps them.
  if (base.hexapod && base.hexapod->struts.size() == m.hexapod->struts.size())
    for (size_t i = 0; i < m.hexapod->struts.size(); ++i)
      m.hexapod->struts[i].home_length = base.hexapod->struts[i].home_length;
  return m;
}

Vector3d RpyFromRotation(const Eigen::Matrix3d& R) {
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = −sin p, R(2,1) = cos p sin r, R(1,0) = sin y cos p.
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Vector3d(roll, pitch, yaw);
}

HexapodSpec HexapodSpecOf(const Mechanism& m) {
  if (!m.hexapod)
    throw InputError("'" + m.name + "' is not a hexapod (no 'hexapod' section): tracking is simulated for "
                     "Gough-Stewart platforms only; use 'ocmb analyze' or 'ocmb plot' for this mechanism");
  HexapodSpec spec;
  spec.home.p_BP_B = m.p_BO_B;
  spec.home.rpy = RpyFromRotation(m.R_BP);
  for (const StrutGeometry& g : m.hexapod->struts) {
    const int ch = m.ChainIndex(g.chain);
    OCMB_DEMAND(ch >= 0);
    const Chain& chain = m.chains[ch];
    OCMB_DEMAND(chain.joints.size() == 3);
    StrutSpec s;
    s.name = g.chain;
    s.p_BB_B = g.p_BB_B;
    s.p_PT_P = m.R_BP.transpose() * (g.p_BT_B - m.p_BO_B);
    s.base_joint = chain.joints[0].type;
    s.top_joint = chain.joints[2].type;
    // Both universal joints of a strut share the first axis, fixed in the base frame.
    if (s.base_joint == JointType::kUniversal) s.base_axis_B = chain.joints[0].axes[0].u_B;
    else if (s.top_joint == JointType::kUniversal) s.base_axis_B = chain.joints[2].axes[0].u_B;
    s.stroke = g.stroke;
    spec.struts.push_back(s);
  }
  return spec;
}

double LargestStroke(const HexapodSpec& spec) {
  double stroke = 0;
  for (const StrutSpec& s : spec.struts)
    if (s.stroke) stroke = std::max({stroke, -(*s.stroke)[0], (*s.stroke)[1]});
  return stroke;
}

double PayloadRadius(const HexapodSpec& spec) {
  double radius = 0;
  for (const StrutSpec& s : spec.struts) radius = std::max(radius, s.p_PT_P.norm());
  return radius;
}

bool WithinStroke(double displacement, const std::array<double, 2>& stroke, double home_length) {
  const double slack = kStrokeSlack * home_length;
  return displacement >= stroke[0] - slack && displacement <= stroke[1] + slack;
}

std::optional<bool> WithinStrokes(const Mechanism& m) {
  if (!m.hexapod) return std::nullopt;
  std::optional<bool> within;
  for (const StrutGeometry& g : m.hexapod->struts) {
    if (!g.stroke) continue;
    const double d = (g.p_BT_B - g.p_BB_B).norm() - g.home_length;
    within = within.value_or(true) && WithinStroke(d, *g.stroke, g.home_length);
  }
  return within;
}

bool WithinStrokes(const HexapodSpec& spec, const Pose& pose) {
  const Eigen::Matrix3d R_home = RotationFromRpy(spec.home.rpy), R = RotationFromRpy(pose.rpy);
  for (const StrutSpec& s : spec.struts) {
    if (!s.stroke) continue;
    const double home = (spec.home.p_BP_B + R_home * s.p_PT_P - s.p_BB_B).norm();
    const double d = (pose.p_BP_B + R * s.p_PT_P - s.p_BB_B).norm() - home;
    if (!WithinStroke(d, *s.stroke, home)) return false;
  }
  return true;
}

std::vector<Pose> SampleWorkspace(const HexapodSpec& spec, int count, unsigned seed) {
  const double stroke = LargestStroke(spec), radius = PayloadRadius(spec);
  if (!(stroke > 0)) throw InputError("--workspace needs a strut stroke: add 'stroke' to the hexapod");
  const Eigen::Matrix3d R_home = RotationFromRpy(spec.home.rpy);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<Pose> poses;
  for (long tries = 0; static_cast<int>(poses.size()) < count && tries < 1000L * count + 1000; ++tries) {
    Pose p = spec.home;
    for (int i = 0; i < 3; ++i) p.p_BP_B[i] += stroke * unit(rng);
    const Vector3d w = (stroke / std::max(radius, 1e-12)) * Vector3d(unit(rng), unit(rng), unit(rng));
    const Eigen::Matrix3d R = Eigen::AngleAxisd(w.norm(), w.norm() > 0 ? w.normalized() : Vector3d::UnitZ())
                                  .toRotationMatrix() * R_home;
    const Vector3d ypr = R.eulerAngles(2, 1, 0);  // R = Rz(yaw) Ry(pitch) Rx(roll)
    p.rpy = Vector3d(ypr[2], ypr[1], ypr[0]);
    if (WithinStrokes(spec, p)) poses.push_back(p);
  }
  if (static_cast<int>(poses.size()) < count)
    throw InputError("found only " + std::to_string(poses.size()) + " of " + std::to_string(count) +
                     " poses within the stroke; the stroke may be too small or inconsistent");
  return poses;
}

HexapodSpec MakeCubicHexapod(double edge, double inset, JointType base_joint, JointType top_joint) {
  // Cube {0,1}³ with bottom vertex 0 and top vertex (1,1,1); each strut runs from a
  // vertex next to the bottom to one next to the top, along a cube axis.
  const Vector3d lower[6] = {{1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}};
  const Vector3d upper[6] = {{1, 1, 0}, {1, 0, 1}, {0, 1, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};
  // R_BC turns the body diagonal to z; the base origin lies under the cube centre,
  // in the plane of the lower vertices.
  // The least rotation taking a onto b (Rodrigues, v = a × b, c = a · b):
  // R = I + [v]× + [v]×² / (1 + c). (Eigen's FromTwoVectors would compile an SVD.)
  const Vector3d a = Vector3d::Ones().normalized(), b = Vector3d::UnitZ(), v = a.cross(b);
  Eigen::Matrix3d v_cross;
  v_cross << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  const Eigen::Matrix3d R_BC = Eigen::Matrix3d::Identity() + v_cross + v_cross * v_cross / (1 + a.dot(b));
  const Vector3d centre_C = Vector3d::Constant(0.5);
  const double base_height = 1.0 / std::sqrt(3.0);  // lower vertices' height along the diagonal
  HexapodSpec spec;
  spec.home.p_BP_B = Vector3d(0, 0, edge * (std::sqrt(3.0) / 2 - base_height));
  for (int i = 0; i < 6; ++i) {
    const Vector3d b_C = lower[i] + inset * (upper[i] - lower[i]);
    const Vector3d t_C = upper[i] - inset * (upper[i] - lower[i]);
    StrutSpec s;
    s.name = "strut" + std::to_string(i + 1);
    s.p_BB_B = edge * (R_BC * (b_C - centre_C)) + spec.home.p_BP_B;
    s.p_PT_P = edge * (R_BC * (t_C - centre_C));
    s.base_joint = base_joint;
    s.top_joint = top_joint;
    spec.struts.push_back(s);
  }
  return spec;
}

}  // namespace ocmb
