#pragma once
/// The immutable model: a ground, one payload body and k serial chains from
/// ground to payload, at the analysed configuration (SPEC §2, §3). Points and
/// axes are in base coordinates {B}, lengths in the model's length unit.
#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ocmb {

using Eigen::Vector3d;

enum class JointType { kRevolute, kPrismatic, kUniversal, kSpherical, kCylindrical };
std::string ToString(JointType type);
/// False when `text` names no joint type.
bool StringToJointType(const std::string& text, JointType* type);
/// All spellings, for error messages.
std::vector<std::string> JointTypeNames();

/// The kind of a one-axis joint.
enum class AxisKind { kRevolute, kPrismatic };

/// A one-axis joint: the columns of the chain Jacobian come from these.
struct Axis {
  AxisKind kind = AxisKind::kRevolute;
  Vector3d u_B = Vector3d::UnitZ();   ///< unit axis direction, base frame
  Vector3d p_BQ_B = Vector3d::Zero(); ///< a point Q on the axis (revolute), base frame
  bool active = false;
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

struct Mechanism {
  std::string name;
  std::string length_unit = "m";      ///< for reports only: the math is unit-free
  Vector3d p_BO_B = Vector3d::Zero(); ///< payload frame origin O, base frame
  Eigen::Matrix3d R_BP = Eigen::Matrix3d::Identity();  ///< payload orientation
  double characteristic_length = 1;   ///< L > 0, length unit; lengths are divided by it
  std::vector<Chain> chains;
  std::vector<int> task_required;     ///< task coordinate indices, ascending
  double min_manipulability_ratio = 0;///< optional threshold (0: none)
  std::optional<HexapodGeometry> hexapod;

  int AxisCount() const;
  /// -1 when absent.
  int ChainIndex(const std::string& chain) const;
};

/// RMS distance of the joint points from the payload origin (one point per
/// named joint that has one); 1 when there is none or it is zero.
double DefaultCharacteristicLength(const Mechanism& mechanism);

}  // namespace ocmb
