// Mechanism files: the `hexapod:` section (docs/file-format.md), a
// Gough-Stewart platform of six or more struts, built at the file's pose.
#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/number_text.hpp"
#include "io/load/load_schema.hpp"
#include "ocmb/model/hexapod.hpp"

namespace ocmb::io::loader {

namespace {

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

// Input that loads but is physically absurd (a unit slip, a typo): a warning
// with the number and why it looks wrong, never an error.
void PlausibilityWarnings(const Mechanism& m, const HexapodSpec& spec, const std::vector<Node>& struts,
                          const Node& pose_node, const std::string& unit, std::vector<std::string>& warnings) {
  // The yardstick: the base's size, the largest distance of a base point from their centre.
  Vector3d centre = Vector3d::Zero();
  for (const StrutSpec& s : spec.struts) centre += s.p_BB_B / static_cast<double>(spec.struts.size());
  double size = 0;
  for (const StrutSpec& s : spec.struts) size = std::max(size, (s.p_BB_B - centre).norm());
  if (!(size > 0)) return;
  const auto length = [&](double x) { return Significant(x, 4) + " " + unit; };
  for (size_t i = 0; i < spec.struts.size(); ++i) {
    const std::string& name = spec.struts[i].name;
    const double home = m.hexapod->struts[i].home_length;
    if (home < 1e-3 * size)
      warnings.push_back(struts[i].Warning("strut '" + name + "' is " + length(home) + " long at home, under 1/1000 of "
                                           "the base's size (" + length(size) + "): check its points and the length unit"));
    const auto& stroke = spec.struts[i].stroke;
    if (stroke && std::max(-(*stroke)[0], (*stroke)[1]) > home)
      warnings.push_back(struts[i].Warning("strut '" + name + "' has a stroke of " +
                                           length(std::max(-(*stroke)[0], (*stroke)[1])) + " on a strut " +
                                           length(home) + " long: a stroke longer than its strut"));
  }
  const double away = (m.p_BO_B - centre).norm();
  if (away > 100 * size)
    warnings.push_back(pose_node.Warning("the pose is " + length(away) + " from the base's centre, over 100 × the "
                                         "base's size (" + length(size) + "): check the position and the length unit"));
}

}  // namespace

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
  PlausibilityWarnings(out.mechanism, spec, strut_nodes, has_pose ? root.Child("pose") : hex.Child("home"),
                       units.length, out.warnings);
  out.is_hexapod = true;
  out.hexapod_spec = spec;
  out.pose = pose;
}

}  // namespace ocmb::io::loader
