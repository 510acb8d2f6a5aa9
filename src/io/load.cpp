#include "ocmb/io/load.hpp"

#include "names.hpp"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <iostream>
#include <set>
#include <sstream>
#include <string_view>

#include "ocmb/kinematics/hexapod.hpp"
#include "ocmb/units.hpp"
#include "line_column.hpp"
#include "ocmb/io/read.hpp"
#include "yaml_node.hpp"

namespace ocmb::io {

namespace {

struct Units {
  std::string length = "m", angle = "rad", force = "N";
  double to_rad = 1;
  double force_per_newton = 1;
};

const std::vector<std::string> kTopKeys = {"ocmb", "name", "description", "units",
                                           "characteristic_length", "hexapod", "chains", "payload",
                                           "pose", "task", "limits", "load", "scenarios"};

Units ReadUnits(const Node& root) {
  Units u;
  if (!root.Has("units")) return u;
  const Node units = root.Child("units");
  units.ExpectMap({"length", "angle", "force"});
  if (units.Has("length")) {
    const Node n = units.Child("length");
    u.length = n.String();
    if (u.length != "m" && u.length != "mm" && u.length != "in")
      throw n.Error("units.length '" + u.length + "' is not supported; use m, mm or in");
  }
  if (units.Has("angle")) {
    const Node n = units.Child("angle");
    u.angle = n.String();
    if (u.angle != "deg" && u.angle != "rad")
      throw n.Error("units.angle '" + u.angle + "' is not supported; use deg or rad");
  }
  u.to_rad = RadiansPer(u.angle);
  if (units.Has("force")) {
    const Node n = units.Child("force");
    u.force = n.String();
    if (u.force == "N") u.force_per_newton = 1;
    else if (u.force == "kN") u.force_per_newton = 1e-3;
    else if (u.force == "lbf") u.force_per_newton = 1 / 4.4482216152605;
    else throw n.Error("units.force '" + u.force + "' is not supported; use N, kN or lbf");
  }
  return u;
}

// Actuator limits (README "Capacity after faults"), as written: a ± value or [min, max].
struct Limits {
  std::optional<Range> force, velocity;
};

Range ReadLimit(const Node& n) {
  if (n.IsScalar()) {
    const double v = n.Number();
    if (!(v > 0))
      throw n.Error(n.path() + " is " + n.String() + "; a ± limit must be positive (2000 allows -2000 to +2000), "
                    "or give [min, max] with min < 0 < max");
    return Range{-v, v};
  }
  if (!n.IsSequence() || n.yaml().size() != 2)
    throw n.Error(n.path() + " must be a number (±) or [min, max]");
  const std::vector<Node> items = n.Items();
  const double lo = items[0].Number(), hi = items[1].Number();
  if (!(lo < hi))
    throw n.Error(n.path() + " [" + items[0].String() + ", " + items[1].String() + "] has min ≥ max; write [min, max] with min < max");
  if (!(lo < 0 && hi > 0))
    throw n.Error(n.path() + " [" + items[0].String() + ", " + items[1].String() +
                  "] must contain 0 inside (min < 0 < max); one-sided limits are not supported yet");
  return Range{lo, hi};
}

Limits ReadLimits(const Node& n) {
  n.ExpectMap({"force", "velocity"});
  Limits l;
  if (n.Has("force")) l.force = ReadLimit(n.Child("force"));
  if (n.Has("velocity")) l.velocity = ReadLimit(n.Child("velocity"));
  return l;
}

// `own` over `defaults`, per kind of limit.
Limits Merge(const Limits& own, const Limits& defaults) {
  return Limits{own.force ? own.force : defaults.force, own.velocity ? own.velocity : defaults.velocity};
}

// Sets an active axis's limits: velocities of revolute joints from the file's angle unit to rad/s.
void SetLimits(Axis& axis, const Limits& limits, const Units& units) {
  axis.force_limit = limits.force;
  axis.velocity_limit = limits.velocity;
  if (axis.velocity_limit && axis.kind == AxisKind::kRevolute)
    axis.velocity_limit = Range{axis.velocity_limit->min * units.to_rad, axis.velocity_limit->max * units.to_rad};
}

// `warnings` (when given) gets one for each angle of a `rad` file beyond 2π in
// magnitude: a pose written in degrees without `units.angle: deg`.
Pose ReadPose(const Node& n, const Units& units, std::vector<std::string>* warnings) {
  n.ExpectMap({"position", "rpy"});
  Pose p;
  p.p_BP_B = n.Get("position", "give the payload origin as position: [x, y, z]").Vector3();
  if (!n.Has("rpy")) return p;
  const Node rpy = n.Child("rpy");
  p.rpy = rpy.Vector3() * units.to_rad;
  if (warnings && units.angle == "rad") {
    constexpr double kTwoPi = 2 * kPi;
    for (const Node& angle : rpy.Items())
      if (std::abs(angle.Number()) > kTwoPi)
        warnings->push_back(angle.Warning(angle.path() + " is " + angle.String() +
                                          " rad, more than a full turn; probably degrees: set units.angle: deg"));
  }
  return p;
}

// A unit axis: zero or far from unit is an error; close to unit is normalised with a warning.
Vector3d ReadAxis(const Node& n, std::vector<std::string>& warnings) {
  const Vector3d a = n.Vector3();
  const double norm = a.norm();
  if (norm < 1e-12) throw n.Error(n.path() + " is the zero vector; an axis needs a direction, e.g. [0, 0, 1]");
  if (std::abs(norm - 1) > 1e-3) {
    const Vector3d u = a / norm;
    std::ostringstream fix;
    fix.precision(6);
    fix << "[" << u.x() << ", " << u.y() << ", " << u.z() << "]";
    std::ostringstream shown;
    shown << norm;
    throw n.Error(n.path() + " has norm " + shown.str() + "; axes must be unit vectors, e.g. " + fix.str());
  }
  if (std::abs(norm - 1) > 1e-9) {
    std::ostringstream shown;
    shown.precision(10);
    shown << norm;
    warnings.push_back(n.Warning(n.path() + " has norm " + shown.str() + "; normalised to a unit vector"));
  }
  return a / norm;
}

std::optional<std::array<double, 2>> ReadStroke(const Node& n) {
  if (n.IsScalar()) {
    const double s = n.Number();
    if (s <= 0) throw n.Error(n.path() + " must be positive (± about the home length), not " + n.String());
    return std::array<double, 2>{-s, s};
  }
  if (!n.IsSequence() || n.yaml().size() != 2)
    throw n.Error(n.path() + " must be a number (±) or [min, max] about the home length");
  const std::vector<Node> items = n.Items();
  const double lo = items[0].Number(), hi = items[1].Number();
  if (!(lo <= 0 && hi >= 0 && lo < hi))
    throw n.Error(n.path() + " [" + items[0].String() + ", " + items[1].String() +
                  "] must satisfy min ≤ 0 ≤ max and min < max (displacements from the home length)");
  return std::array<double, 2>{lo, hi};
}

JointType ReadEndJoint(const Node& n) {
  JointType t;
  const std::string s = n.String();
  if (!StringToJointType(s, &t) || (t != JointType::kSpherical && t != JointType::kUniversal))
    throw n.Error(n.path() + " '" + s + "' is not a strut end joint; use spherical or universal");
  return t;
}

void ReadHexapod(const Node& root, const Units& units, const Limits& defaults, LoadedMechanism& out) {
  const Node hex = root.Child("hexapod");
  hex.ExpectMap({"joints", "struts", "stroke", "home"});
  JointType base = JointType::kSpherical, top = JointType::kSpherical;
  if (hex.Has("joints")) {
    const Node j = hex.Child("joints");
    j.ExpectMap({"base", "top"});
    if (j.Has("base")) base = ReadEndJoint(j.Child("base"));
    if (j.Has("top")) top = ReadEndJoint(j.Child("top"));
  }
  std::optional<std::array<double, 2>> stroke;
  if (hex.Has("stroke")) stroke = ReadStroke(hex.Child("stroke"));

  HexapodSpec spec;
  const Node struts = hex.Get("struts", "list the struts as struts: [{name, base: [x, y, z], top: [x, y, z]}, …]");
  std::set<std::string> names;
  std::vector<Node> strut_nodes = struts.Items();
  if (strut_nodes.size() < 6)
    throw struts.Error("hexapod.struts has " + std::to_string(strut_nodes.size()) +
                       " strut(s); a Gough-Stewart platform needs six or more (use 'chains' for "
                       "other mechanisms)");
  for (const Node& n : strut_nodes) {
    n.ExpectMap({"name", "base", "top", "joints", "base_axis", "stroke", "limits"});
    StrutSpec s;
    const Node name = n.Get("name", "give each strut a name, e.g. name: strut1");
    s.name = name.Name();
    if (!names.insert(s.name).second) throw name.Error("strut name '" + s.name + "' is used twice; names must be unique");
    s.p_BB_B = n.Get("base", "give the base point in the base frame, base: [x, y, z]").Vector3();
    s.p_PT_P = n.Get("top", "give the payload point in the payload frame, top: [x, y, z]").Vector3();
    s.base_joint = base;
    s.top_joint = top;
    if (n.Has("joints")) {
      const Node j = n.Child("joints");
      j.ExpectMap({"base", "top"});
      if (j.Has("base")) s.base_joint = ReadEndJoint(j.Child("base"));
      if (j.Has("top")) s.top_joint = ReadEndJoint(j.Child("top"));
    }
    if (n.Has("base_axis")) s.base_axis_B = ReadAxis(n.Child("base_axis"), out.warnings);
    s.stroke = n.Has("stroke") ? ReadStroke(n.Child("stroke")) : stroke;
    const Limits limits = Merge(n.Has("limits") ? ReadLimits(n.Child("limits")) : Limits{}, defaults);
    s.force_limit = limits.force;
    s.velocity_limit = limits.velocity;  // a prismatic actuator: length unit/s
    spec.struts.push_back(s);
  }

  const bool has_pose = root.Has("pose"), has_home = hex.Has("home");
  if (!has_pose && !has_home)
    throw hex.Error("a hexapod needs 'pose: {position: [x, y, z], rpy: [r, p, y]}' at the top level "
                    "(or hexapod.home)");
  std::optional<Pose> home;
  if (has_home) home = ReadPose(hex.Child("home"), units, &out.warnings);
  const Pose pose = has_pose ? ReadPose(root.Child("pose"), units, &out.warnings) : *home;
  spec.home = home ? *home : pose;
  try {
    out.mechanism = BuildHexapod(spec, pose);
  } catch (const InputError& e) {
    // Locate the zero-length strut.
    for (size_t i = 0; i < spec.struts.size(); ++i)
      if (e.message().find("strut '" + spec.struts[i].name + "'") != std::string::npos)
        throw strut_nodes[i].Error(e.message());
    throw hex.Error(e.message());
  }
  out.is_hexapod = true;
  out.hexapod_spec = spec;
  out.pose = pose;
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

void ReadTask(const Node& root, const Units& units, LoadedMechanism& out) {
  Mechanism& m = out.mechanism;
  if (!root.Has("task")) return;
  const Node task = root.Child("task");
  task.ExpectMap({"required", "min_manipulability_ratio", "rates"});
  const Node required = task.Get("required", task.Has("rates")
                                                 ? "task.rates needs task.required: the coordinates the rates are for"
                                                 : "list the required task coordinates, e.g. required: [rx, ry]");
  std::vector<std::string> valid(kTaskCoordinateNames.begin(), kTaskCoordinateNames.end());
  for (const Node& c : required.Items()) {
    const std::string s = c.String();
    const int index = TaskCoordinateIndex(s);
    if (index < 0) throw c.Error("task coordinate '" + s + "' is unknown" + Suggest(s, valid, "coordinates"));
    if (std::find(m.task_required.begin(), m.task_required.end(), index) != m.task_required.end())
      throw c.Error("task coordinate '" + s + "' is listed twice");
    m.task_required.push_back(index);
  }
  if (m.task_required.empty()) throw required.Error("task.required is empty; list at least one of " + JoinNames(valid) + " or drop 'task'");
  out.task_in_file_order = m.task_required;
  if (task.Has("rates")) {
    // ± rates in the order of `required`; rotations from the file's angle unit to rad/s.
    const Node rates = task.Child("rates");
    const std::vector<Node> items = rates.Items();
    if (items.size() != m.task_required.size())
      throw rates.Error("task.rates lists " + std::to_string(items.size()) + " rate(s) for " +
                        std::to_string(m.task_required.size()) + " required coordinate(s); give one ± rate per coordinate, in the order of task.required");
    std::vector<std::pair<int, double>> by_row;
    for (size_t i = 0; i < items.size(); ++i) {
      const double r = items[i].Number();
      if (r < 0) throw items[i].Error(items[i].path() + " is " + items[i].String() + "; a ± rate is a half-width, so it must be ≥ 0");
      by_row.emplace_back(m.task_required[i], m.task_required[i] < 3 ? r * units.to_rad : r);
    }
    std::sort(by_row.begin(), by_row.end());
    m.task_rates.resize(static_cast<Eigen::Index>(by_row.size()));
    for (size_t i = 0; i < by_row.size(); ++i) m.task_rates[static_cast<Eigen::Index>(i)] = by_row[i].second;
  }
  std::sort(m.task_required.begin(), m.task_required.end());
  if (task.Has("min_manipulability_ratio")) {
    const Node r = task.Child("min_manipulability_ratio");
    m.min_manipulability_ratio = r.Number();
    if (!(m.min_manipulability_ratio > 0 && m.min_manipulability_ratio <= 1))
      throw r.Error("min_manipulability_ratio must be in (0, 1], not " + r.String());
  }
}

// The payload load (README "Capacity after faults"): mass in kg, gravity in m/s²,
// the rest in file units.
PayloadLoad ReadLoad(const Node& n, const Units& units) {
  n.ExpectMap({"mass", "com", "gravity", "wrench", "disturbance"});
  PayloadLoad l;
  l.force_per_newton = units.force_per_newton;
  if (n.Has("mass")) {
    const Node mass = n.Child("mass");
    l.mass = mass.Number();
    if (l.mass < 0) throw mass.Error("load.mass is " + mass.String() + "; a mass in kg must be ≥ 0");
  }
  if (n.Has("com")) l.p_PC_P = n.Child("com").Vector3();
  if (n.Has("gravity")) l.g_B = n.Child("gravity").Vector3();
  if (n.Has("wrench")) l.wrench_B = n.Child("wrench").Vector6();
  if (n.Has("disturbance")) {
    const Node d = n.Child("disturbance");
    l.disturbance = d.Vector6();
    const std::vector<Node> items = d.Items();
    for (int i = 0; i < 6; ++i)
      if (l.disturbance[i] < 0)
        throw items[i].Error(items[i].path() + " is " + items[i].String() + "; a ± half-width must be ≥ 0");
  }
  return l;
}

// What the capacity check needs: a force limit on every active joint for a load,
// a velocity limit on every one for rates; `where` locates the complaint.
void RequireLimits(const Mechanism& m, const Node& where, bool force, const std::string& what) {
  std::vector<std::string> missing;
  int actuators = 0;
  for (const Chain& c : m.chains)
    for (const Joint& j : c.joints)
      for (size_t a = 0; a < j.axes.size(); ++a) {
        if (!j.axes[a].active) continue;
        ++actuators;
        if (!(force ? j.axes[a].force_limit : j.axes[a].velocity_limit))
          missing.push_back(c.name + "-" + j.AxisName(static_cast<int>(a)));
      }
  if (!missing.empty())
    throw where.Error(what + " needs a " + (force ? "force" : "velocity") + " limit on every active joint; " +
                      JoinNames(missing) + (missing.size() == 1 ? " has" : " have") + " none (add limits: {" +
                      (force ? "force" : "velocity") + ": …} at the top level as a default, or per " +
                      (m.hexapod ? "strut" : "active joint") + ")");
  constexpr int kMaxActuators = 24;  // the exact capacity method enumerates facets
  if (actuators > kMaxActuators)
    throw where.Error(what + " is checked for at most " + std::to_string(kMaxActuators) + " active joints; this mechanism has " +
                      std::to_string(actuators));
}

void ReadScenarios(const Node& root, LoadedMechanism& out) {
  if (!root.Has("scenarios")) return;
  const Node scenarios = root.Child("scenarios");
  if (!scenarios.IsMap()) throw scenarios.Error("scenarios must be a mapping of NAME: [fault, …]");
  std::set<std::string> names;
  for (const auto& [key, value] : scenarios.Entries()) {
    const std::string name = key.String();
    if (name.empty() || name.find_first_of(" \t:,") != std::string::npos)
      throw key.Error("scenario name '" + name + "' must be one word (letters, digits, '_' or '-')");
    if (!names.insert(name).second) throw key.Error("scenario '" + name + "' is defined twice");
    FaultSet faults;
    std::vector<Node> items;
    if (value.IsScalar()) items.push_back(value); else items = value.Items();
    for (const Node& f : items) {
      try {
        for (const Fault& fault : ParseFaultList(out.mechanism, f.String())) faults.push_back(fault);
      } catch (const InputError& e) {
        throw f.Error("scenario '" + name + "': " + e.message());
      }
    }
    if (const std::string why = Contradiction(out.mechanism, faults); !why.empty())
      throw value.Error("scenario '" + name + "': " + why);
    out.scenarios.emplace_back(name, faults);
  }
}

LoadedMechanism Read(const YAML::Node& yaml, const std::string& file) {
  const Node root(yaml, file, "the file");
  if (!root.IsMap())
    throw InputError("a mechanism file is a mapping starting with 'ocmb: 1'; this one holds " +
                         std::string(yaml.IsNull() ? "nothing" : yaml.IsSequence() ? "a list" : "a single value"),
                     file, 1, 1);
  root.ExpectMap(kTopKeys);
  const Node version = root.Get("ocmb", "start the file with 'ocmb: 1' (the format version)");
  if (version.String() != "1") throw version.Error("format version " + version.String() + " is not supported; this ocmb reads 'ocmb: 1'");
  LoadedMechanism out;
  const Units units = ReadUnits(root);
  out.angle_unit = units.angle;
  const Limits defaults = root.Has("limits") ? ReadLimits(root.Child("limits")) : Limits{};
  const bool hex = root.Has("hexapod"), chains = root.Has("chains");
  if (hex && chains) throw root.Child("chains").Error("give either 'hexapod' or 'chains', not both");
  if (!hex && !chains) throw root.Error("missing the mechanism: add 'hexapod: {struts: […]}' or 'chains: […]'");
  if (hex) {
    if (root.Has("payload")) throw root.Child("payload").Error("'payload' is for general chains; a hexapod's payload frame is set by 'pose'");
    ReadHexapod(root, units, defaults, out);
  } else {
    if (root.Has("pose")) throw root.Child("pose").Error("'pose' is for hexapods; general chains are given at the analysed configuration, with payload.origin");
    ReadChains(root, units, defaults, out);
  }
  Mechanism& m = out.mechanism;
  m.name = root.Has("name") ? root.Child("name").String() : file;
  m.length_unit = units.length;
  if (root.Has("characteristic_length")) {
    const Node L = root.Child("characteristic_length");
    m.characteristic_length = L.Number();
    if (!(m.characteristic_length > 0)) throw L.Error("characteristic_length must be positive, not " + L.String());
  } else {
    m.characteristic_length = DefaultCharacteristicLength(m);
  }
  m.force_unit = units.force;
  ReadTask(root, units, out);
  if (root.Has("load")) {
    m.load = ReadLoad(root.Child("load"), units);
    RequireLimits(m, root.Child("load"), true, "load");
  }
  if (m.task_rates.size() > 0) RequireLimits(m, root.Child("task").Child("rates"), false, "task.rates");
  ReadScenarios(root, out);
  return out;
}


}  // namespace

namespace {

struct Source {
  std::string text, name;
  bool json = false;
};

Source ReadSource(const std::string& path) {
  Source s;
  s.name = DisplayName(path);
  s.text = ReadFileText(path);
  s.json = path.size() > 5 && path.substr(path.size() - 5) == ".json";
  if (path == "-") {
    const size_t first = s.text.find_first_not_of(" \t\r\n");
    s.json = first != std::string::npos && (s.text[first] == '{' || s.text[first] == '[');
  }
  return s;
}

// Syntax-checks (JSON strictly) and parses into a located yaml-cpp tree.
// Flow nesting ([ and {) deeper than any mechanism needs: yaml-cpp gives up
// near 500 levels with an unhelpful message, so stop earlier and say where.
void CheckNesting(const std::string& text, const std::string& display_name) {
  constexpr int kMaxDepth = 64;
  int depth = 0;
  char quote = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == '\\' && quote == '"') ++i;
      else if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\n')) {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) {
        const auto [line, column] = LineColumn(text, i);
        throw InputError("brackets are nested more than " + std::to_string(kMaxDepth) +
                             " deep here; a mechanism file needs a few levels (check for a runaway '[' or '{')",
                         display_name, line, column);
      }
    } else if (c == ']' || c == '}') {
      depth = std::max(0, depth - 1);
    }
  }
}

// The first tab in the indentation of a block-context line (1-based line and
// column), or {0, 0}. YAML indents with spaces only; yaml-cpp says "illegal map
// value" somewhere after such a tab. Lines inside flow brackets, inside a quoted
// scalar spanning lines or in a block scalar's body (`|`, `>`), and comment
// lines, may start with tabs and are skipped.
std::pair<int, int> IndentationTab(const std::string& text) {
  int depth = 0, line = 0;
  char quote = 0;
  int block_indent = -1;  // indentation of the line that opened a block scalar
  size_t start = 0;
  while (start < text.size()) {
    ++line;
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view row(text.data() + start, end - start);
    const size_t spaces = std::min(row.find_first_not_of(' '), row.size());
    const size_t content = std::min(row.find_first_not_of(" \t\r"), row.size());
    const size_t tab = row.substr(0, content).find('\t');
    start = end + 1;
    if (block_indent >= 0) {
      const bool blank = content == row.size() && tab == std::string_view::npos;
      if (blank || static_cast<int>(spaces) > block_indent) continue;
      block_indent = -1;
    }
    const bool block_context = depth == 0 && quote == 0;
    const bool comment = content < row.size() && row[content] == '#';
    if (block_context && tab != std::string_view::npos && !comment) return {line, static_cast<int>(tab) + 1};
    // The rest of the line: quotes, brackets, comments, a block scalar indicator at its end.
    char previous = ' ';
    size_t last = std::string_view::npos;  // last character outside a comment
    for (size_t i = content; i < row.size(); ++i) {
      const char c = row[i];
      if (quote) {
        if (c == '\\' && quote == '"') ++i;
        else if (c == quote) quote = 0;
        last = i;
        continue;
      }
      if (c == '#' && (previous == ' ' || previous == '\t' || i == content)) break;
      if ((c == '"' || c == '\'') && (i == content || std::string_view(" \t[{,:-?").find(previous) != std::string_view::npos))
        quote = c;
      else if (c == '[' || c == '{') ++depth;
      else if ((c == ']' || c == '}') && depth > 0) --depth;
      if (c != ' ' && c != '\t' && c != '\r') last = i;
      previous = c;
    }
    if (depth == 0 && quote == 0 && last != std::string_view::npos) {
      size_t indicator = last;
      while (indicator > content && (std::isdigit(static_cast<unsigned char>(row[indicator])) ||
                                     row[indicator] == '+' || row[indicator] == '-'))
        --indicator;
      const bool opens = (row[indicator] == '|' || row[indicator] == '>') &&
                         (indicator == content || row[indicator - 1] == ' ' || row[indicator - 1] == '\t');
      if (opens) block_indent = static_cast<int>(spaces);
    }
  }
  return {0, 0};
}

YAML::Node ParseTree(const std::string& text, const std::string& display_name, bool json) {
  constexpr size_t kMaxBytes = 64 << 20;
  if (text.size() > kMaxBytes)
    throw InputError("the file is " + std::to_string(text.size() >> 20) + " MiB; input files are limited to 64 MiB", display_name);
  CheckNesting(text, display_name);
  std::string yaml_text = text;
  if (json) {
    // Strict JSON syntax first (nlohmann), then the same text through yaml-cpp for
    // line and column of every node. JSON allows tabs only between tokens, so
    // turning them into spaces keeps every position.
    ParseJson(text, display_name);
    std::replace(yaml_text.begin(), yaml_text.end(), '\t', ' ');
  }
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    // A tab in the indentation at or before the place yaml-cpp gave up is the cause.
    if (const auto [line, column] = IndentationTab(text); line > 0 && line <= e.mark.line + 1)
      throw InputError("a tab in the indentation here; YAML indents with spaces only (replace the tab with spaces)",
                       display_name, line, column);
    throw InputError("invalid YAML: " + e.msg + " (check the brackets, quotes and indentation here)",
                     display_name, e.mark.line + 1, e.mark.column + 1);
  }
}

}  // namespace

LoadedMechanism LoadMechanismText(const std::string& text, const std::string& display_name, bool json) {
  return Read(ParseTree(text, display_name, json), display_name);
}

LoadedMechanism LoadMechanismFile(const std::string& path) {
  const Source s = ReadSource(path);
  return LoadMechanismText(s.text, s.name, s.json);
}

std::vector<Pose> LoadPoses(const std::string& path, const std::string& angle_unit) {
  const Source s = ReadSource(path);
  Node root(ParseTree(s.text, s.name, s.json), s.name, "the file");
  if (root.IsMap()) {
    root.ExpectMap({"poses"});
    root = root.Child("poses");
  }
  Units units;
  units.angle = angle_unit;
  units.to_rad = RadiansPer(angle_unit);
  std::vector<Pose> poses;
  for (const Node& p : root.Items()) poses.push_back(ReadPose(p, units, nullptr));
  if (poses.empty()) throw root.Error("the pose list is empty; give at least one {position: [x, y, z], rpy: [r, p, y]}");
  return poses;
}

const FaultSet& FindScenario(const LoadedMechanism& loaded, const std::string& name) {
  std::vector<std::string> names;
  for (const auto& [n, faults] : loaded.scenarios) {
    if (n == name) return faults;
    names.push_back(n);
  }
  throw InputError("no scenario '" + name + "'" +
                   (names.empty() ? std::string("; this file defines no scenarios")
                                  : "; valid scenarios: " + JoinNames(NearestNames(name, names))));
}

}  // namespace ocmb::io
