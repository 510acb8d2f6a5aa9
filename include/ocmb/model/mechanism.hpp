#pragma once
/// The immutable model: a ground, one payload body and k serial chains from
/// ground to payload, at the analysed configuration (paper Sec. 2; docs/file-format.md). Points and
/// axes are in base coordinates {B}, lengths in the model's length unit.
///
/// Names of points, vectors and rotations follow Drake's monogram notation:
///   p_BQ_B  the position of point Q relative to point B (the base origin),
///           expressed in frame B;  p_BO_B: of the payload origin O.
///   u_B     a direction expressed in frame B.
///   R_BP    the rotation of frame P (payload) in frame B: v_B = R_BP v_P.
/// Frames: B the base (ground), P the payload; points carry their own letter.
#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ocmb {

using Eigen::Vector3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;

enum class JointType { kRevolute, kPrismatic, kUniversal, kSpherical, kCylindrical };
std::string ToString(JointType type);
/// False when `text` names no joint type.
bool StringToJointType(const std::string& text, JointType* type);
/// All spellings, for error messages.
std::vector<std::string> JointTypeNames();

/// The kind of a one-axis joint.
enum class AxisKind { kRevolute, kPrismatic };

/// A closed interval [min, max] with min < 0 < max: an actuator limit.
struct Range {
  double min = 0, max = 0;
};

/// A one-axis joint: the columns of the chain Jacobian come from these.
struct Axis {
  AxisKind kind = AxisKind::kRevolute;
  Vector3d u_B = Vector3d::UnitZ();   ///< unit axis direction, base frame
  Vector3d p_BQ_B = Vector3d::Zero(); ///< a point Q on the axis (revolute), base frame
  bool active = false;
  /// Active joints only: force (prismatic, force unit) or torque (revolute, force
  /// unit × length unit) it can apply, and its rate (length unit/s or rad/s).
  std::optional<Range> force_limit, velocity_limit;
};

/// A named joint: one-axis, or compound (universal: 2 axes, spherical: 3,
/// cylindrical: revolute + prismatic), expanded to one-axis joints named
/// `JOINT.1`, `JOINT.2`, `JOINT.3`.
struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  std::vector<Axis> axes;
  std::optional<Vector3d> p_BJ_B;  ///< the joint's point, when it has one

  bool IsActive() const;
  /// Name of one-axis joint `axis`: `name` for one-axis joints, else `name.N` (1-based).
  std::string AxisName(int axis) const;
};

Joint MakeRevolute(const std::string& name, const Vector3d& u_B, const Vector3d& p_BQ_B,
                   bool active = false);
Joint MakePrismatic(const std::string& name, const Vector3d& u_B, bool active = false);
/// Axes: u1 then u2 through point p.
Joint MakeUniversal(const std::string& name, const Vector3d& p_BJ_B, const Vector3d& u1_B,
                    const Vector3d& u2_B);
/// Three orthonormal axes (the columns of R_BA) through point p.
Joint MakeSpherical(const std::string& name, const Vector3d& p_BJ_B,
                    const Eigen::Matrix3d& R_BA = Eigen::Matrix3d::Identity());
Joint MakeCylindrical(const std::string& name, const Vector3d& u_B, const Vector3d& p_BQ_B);

struct Chain {
  std::string name;
  std::vector<Joint> joints;
  int AxisCount() const;
};

/// Task coordinates of V = [ω; v]: rx ry rz x y z, indices 0..5.
extern const std::array<const char*, 6> kTaskCoordinateNames;
/// -1 when `name` is not a task coordinate.
int TaskCoordinateIndex(const std::string& name);

/// Stewart-platform data kept beside the chains: the strut geometry at the
/// pose, for the inverse Jacobian M (paper eq. 29) and the stroke check.
struct StrutGeometry {
  std::string chain;                  ///< the chain that is this strut
  Vector3d p_BB_B = Vector3d::Zero(); ///< base attachment point, base frame
  Vector3d p_BT_B = Vector3d::Zero(); ///< payload attachment point at the pose, base frame
  double home_length = 0;             ///< strut length at the home pose
  std::optional<std::array<double, 2>> stroke;  ///< [min, max] displacement from home
};
struct HexapodGeometry {
  std::vector<StrutGeometry> struts;
};

/// What gravity and the environment apply to the payload (
/// docs/capacity.md); the mechanism must hold it at every vertex of the box.
struct PayloadLoad {
  double mass = 0;                     ///< kg
  Vector3d p_PC_P = Vector3d::Zero();  ///< centre of mass, payload frame, length unit
  Vector3d g_B = Vector3d(0, 0, -9.80665);  ///< gravity, base frame, m/s²
  Vector6d wrench_B = Vector6d::Zero();     ///< extra [torque; force] at the payload origin, base frame, file units
  Vector6d disturbance = Vector6d::Zero();  ///< ± half-widths of the box around it, file units
  double force_per_newton = 1;         ///< the file's force unit: 1 (N), 1e-3 (kN), 1/4.448… (lbf)
};

struct Mechanism {
  std::string name;
  std::string length_unit = "m";      ///< for reports only: the math is unit-free
  Vector3d p_BO_B = Vector3d::Zero(); ///< payload frame origin O, base frame
  Eigen::Matrix3d R_BP = Eigen::Matrix3d::Identity();  ///< payload orientation
  double characteristic_length = 1;   ///< L > 0, length unit; lengths are divided by it
  std::vector<Chain> chains;
  std::vector<int> task_required;     ///< task coordinate indices, ascending
  double min_manipulability_ratio = 0;///< optional threshold (0: none)
  /// ± required task rates, one per task_required row (rad/s, length unit/s); empty: none.
  Eigen::VectorXd task_rates;
  std::optional<PayloadLoad> load;    ///< the load to hold, when given
  std::string force_unit = "N";       ///< for reports only
  std::optional<HexapodGeometry> hexapod;

  int AxisCount() const;
  /// -1 when absent.
  int ChainIndex(const std::string& chain) const;
};

/// RMS distance of the joint points from the payload origin (one point per
/// named joint that has one); 1 when there is none or it is zero.
double DefaultCharacteristicLength(const Mechanism& mechanism);

}  // namespace ocmb
