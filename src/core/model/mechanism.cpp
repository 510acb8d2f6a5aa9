#include "ocmb/model/mechanism.hpp"

#include <cmath>

namespace ocmb {

namespace {
const std::array<std::pair<JointType, const char*>, 5> kJointTypeNames = {{
    {JointType::kRevolute, "revolute"},
    {JointType::kPrismatic, "prismatic"},
    {JointType::kUniversal, "universal"},
    {JointType::kSpherical, "spherical"},
    {JointType::kCylindrical, "cylindrical"},
}};
}  // namespace

std::string ToString(JointType type) {
  for (const auto& [t, name] : kJointTypeNames)
    if (t == type) return name;
  return "?";
}

bool StringToJointType(const std::string& text, JointType* type) {
  for (const auto& [t, name] : kJointTypeNames) {
    if (text == name) {
      *type = t;
      return true;
    }
  }
  return false;
}

std::vector<std::string> JointTypeNames() {
  std::vector<std::string> names;
  for (const auto& entry : kJointTypeNames) names.push_back(entry.second);
  return names;
}

bool Joint::IsActive() const {
  for (const Axis& a : axes)
    if (a.active) return true;
  return false;
}

std::string Joint::AxisName(int axis) const {
  return axes.size() == 1 ? name : name + "." + std::to_string(axis + 1);
}

Joint MakeRevolute(const std::string& name, const Vector3d& u_B, const Vector3d& p_BQ_B,
                   bool active) {
  return Joint{name, JointType::kRevolute, {Axis{AxisKind::kRevolute, u_B, p_BQ_B, active, std::nullopt, std::nullopt}},
               p_BQ_B};
}

Joint MakePrismatic(const std::string& name, const Vector3d& u_B, bool active) {
  return Joint{name, JointType::kPrismatic,
               {Axis{AxisKind::kPrismatic, u_B, Vector3d::Zero(), active, std::nullopt, std::nullopt}}, std::nullopt};
}

Joint MakeUniversal(const std::string& name, const Vector3d& p_BJ_B, const Vector3d& u1_B,
                    const Vector3d& u2_B) {
  return Joint{name,
               JointType::kUniversal,
               {Axis{AxisKind::kRevolute, u1_B, p_BJ_B, false, std::nullopt, std::nullopt},
                Axis{AxisKind::kRevolute, u2_B, p_BJ_B, false, std::nullopt, std::nullopt}},
               p_BJ_B};
}

Joint MakeSpherical(const std::string& name, const Vector3d& p_BJ_B, const Eigen::Matrix3d& R_BA) {
  Joint j{name, JointType::kSpherical, {}, p_BJ_B};
  for (int c = 0; c < 3; ++c) j.axes.push_back(Axis{AxisKind::kRevolute, R_BA.col(c), p_BJ_B, false, std::nullopt, std::nullopt});
  return j;
}

Joint MakeCylindrical(const std::string& name, const Vector3d& u_B, const Vector3d& p_BQ_B) {
  return Joint{name,
               JointType::kCylindrical,
               {Axis{AxisKind::kRevolute, u_B, p_BQ_B, false, std::nullopt, std::nullopt},
                Axis{AxisKind::kPrismatic, u_B, p_BQ_B, false, std::nullopt, std::nullopt}},
               p_BQ_B};
}

int Chain::AxisCount() const {
  int n = 0;
  for (const Joint& j : joints) n += static_cast<int>(j.axes.size());
  return n;
}

const std::array<const char*, 6> kTaskCoordinateNames = {"rx", "ry", "rz", "x", "y", "z"};

int TaskCoordinateIndex(const std::string& name) {
  for (int i = 0; i < 6; ++i)
    if (name == kTaskCoordinateNames[i]) return i;
  return -1;
}

int Mechanism::AxisCount() const {
  int n = 0;
  for (const Chain& c : chains) n += c.AxisCount();
  return n;
}

int Mechanism::ChainIndex(const std::string& chain) const {
  for (size_t i = 0; i < chains.size(); ++i)
    if (chains[i].name == chain) return static_cast<int>(i);
  return -1;
}

double DefaultCharacteristicLength(const Mechanism& mechanism) {
  double sum = 0;
  int count = 0;
  for (const Chain& c : mechanism.chains) {
    for (const Joint& j : c.joints) {
      if (!j.p_BJ_B) continue;
      sum += (*j.p_BJ_B - mechanism.p_BO_B).squaredNorm();
      ++count;
    }
  }
  const double rms = count > 0 ? std::sqrt(sum / count) : 0.0;
  return rms > 0 && std::isfinite(rms) ? rms : 1.0;
}

}  // namespace ocmb
