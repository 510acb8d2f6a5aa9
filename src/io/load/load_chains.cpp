// Mechanism files: the `chains:` section (docs/file-format.md), general
// chains of one-axis and compound joints from ground to the payload, given at
// the analysed configuration.
#include <Eigen/Dense>
#include <set>
#include <string>
#include <vector>

#include "common/names.hpp"
#include "io/load/load_schema.hpp"

namespace ocmb::io::loader {

namespace {

// Sets an active axis's limits: velocities of revolute joints from the file's angle unit to rad/s.
void SetLimits(Axis& axis, const Limits& limits, const Units& units) {
  axis.force_limit = limits.force;
  axis.velocity_limit = limits.velocity;
  if (axis.velocity_limit && axis.kind == AxisKind::kRevolute)
    axis.velocity_limit = Range{axis.velocity_limit->min * units.to_rad, axis.velocity_limit->max * units.to_rad};
}

Joint ReadJoint(const Node& n, const Units& units, const Limits& defaults, std::vector<std::string>& warnings) {
  n.ExpectMap({"name", "type", "axis", "point", "axes", "active", "limits"});
  const std::string name = n.Get("name", "give the joint a name, e.g. name: a").Name();
  const Node type_node = n.Get("type", "give its type: " + JoinNames(JointTypeNames()));
  JointType type;
  if (!StringToJointType(type_node.String(), &type))
    throw type_node.Error("joint type '" + type_node.String() + "' is unknown" +
                          Suggest(type_node.String(), JointTypeNames(), "types"));
  auto forbid = [&](const char* key, const std::string& why) {
    if (n.Has(key)) throw n.Child(key).Error(std::string("a ") + ToString(type) + " joint takes no '" + key + "'; " + why);
  };
  bool active = false;
  if (n.Has("active")) {
    active = n.Child("active").Bool();
    if (active && type != JointType::kRevolute && type != JointType::kPrismatic)
      throw n.Child("active").Error("joint '" + name + "' is " + ToString(type) +
                                    "; only one-axis joints (revolute, prismatic) may be active");
  }
  if (n.Has("limits") && !active)
    throw n.Child("limits").Error("joint '" + name + "' is passive; only active joints have limits (add "
                                  "'active: true' or drop 'limits')");
  const Limits limits = Merge(n.Has("limits") ? ReadLimits(n.Child("limits")) : Limits{}, defaults);
  auto point = [&] { return n.Get("point", "give a point on the joint, point: [x, y, z]").Vector3(); };
  auto axis = [&] { return ReadAxis(n.Get("axis", "give its unit axis, axis: [x, y, z]"), warnings); };
  auto limited = [&](Joint j) {
    if (active) SetLimits(j.axes[0], limits, units);
    return j;
  };
  switch (type) {
    case JointType::kRevolute:
      forbid("axes", "use 'axis'");
      return limited(MakeRevolute(name, axis(), point(), active));
    case JointType::kPrismatic:
      forbid("axes", "use 'axis'");
      forbid("point", "a sliding joint has a direction only");
      return limited(MakePrismatic(name, axis(), active));
    case JointType::kCylindrical:
      forbid("axes", "use 'axis'");
      return MakeCylindrical(name, axis(), point());
    case JointType::kUniversal: {
      forbid("axis", "give both axes as axes: [[…], […]]");
      const Node axes = n.Get("axes", "give both axes, axes: [[x, y, z], [x, y, z]]");
      const std::vector<Node> items = axes.Items();
      if (items.size() != 2) throw axes.Error("a universal joint has 2 axes; " + axes.path() + " lists " + std::to_string(items.size()));
      const Vector3d u1 = ReadAxis(items[0], warnings), u2 = ReadAxis(items[1], warnings);
      if (u1.cross(u2).norm() < 1e-6) throw axes.Error("the two axes of universal joint '" + name + "' are parallel; they must cross at an angle");
      return MakeUniversal(name, point(), u1, u2);
    }
    case JointType::kSpherical: {
      forbid("axis", "a spherical joint turns about every axis");
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      if (n.Has("axes")) {
        const Node axes = n.Child("axes");
        const std::vector<Node> items = axes.Items();
        if (items.size() != 3) throw axes.Error("a spherical joint has 3 axes; " + axes.path() + " lists " + std::to_string(items.size()));
        for (int c = 0; c < 3; ++c) R.col(c) = ReadAxis(items[c], warnings);
        if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6)
          throw axes.Error("the axes of spherical joint '" + name + "' must be mutually orthogonal");
      }
      return MakeSpherical(name, point(), R);
    }
  }
  throw n.Error("unreachable joint type");
}

}  // namespace

void ReadChains(const Node& root, const Units& units, const Limits& defaults, LoadedMechanism& out) {
  Mechanism& m = out.mechanism;
  const Node payload = root.Get("payload", "give the payload frame origin, payload: {origin: [x, y, z]}");
  payload.ExpectMap({"origin"});
  m.p_BO_B = payload.Get("origin", "give origin: [x, y, z] in the base frame").Vector3();
  const Node chains = root.Child("chains");
  std::set<std::string> names;
  for (const Node& c : chains.Items()) {
    c.ExpectMap({"name", "joints"});
    Chain chain;
    const Node name = c.Get("name", "give the chain a name, e.g. name: left");
    chain.name = name.Name();
    if (!names.insert(chain.name).second) throw name.Error("chain name '" + chain.name + "' is used twice; names must be unique");
    const Node joints = c.Get("joints", "list its joints from ground to payload");
    std::set<std::string> joint_names;
    for (const Node& j : joints.Items()) {
      chain.joints.push_back(ReadJoint(j, units, defaults, out.warnings));
      if (!joint_names.insert(chain.joints.back().name).second)
        throw j.Child("name").Error("joint name '" + chain.joints.back().name + "' is used twice in chain '" +
                                    chain.name + "'; names must be unique per chain");
    }
    if (chain.joints.empty()) throw joints.Error("chain '" + chain.name + "' has no joints; a chain joins ground to payload through at least one joint");
    m.chains.push_back(chain);
  }
  if (m.chains.empty()) throw chains.Error("'chains' is empty; a mechanism needs at least one chain");
}

}  // namespace ocmb::io::loader
