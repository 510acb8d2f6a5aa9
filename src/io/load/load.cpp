// Mechanism files (docs/file-format.md): the located tree of
// load_source.cpp mapped onto a Mechanism, key by key (units, limits, the
// hexapod or the chains, task, load, scenarios), and the public entry points.
#include "ocmb/io/load/load.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/names.hpp"
#include "io/load/load_schema.hpp"
#include "io/load/load_source.hpp"
#include "io/load/yaml_node.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/load/file_text.hpp"
#include "ocmb/units.hpp"

namespace ocmb::io::loader {

namespace {

const std::vector<std::string> kTopKeys = {"ocmb", "name", "description", "units",
                                           "characteristic_length", "hexapod", "chains", "payload",
                                           "pose", "task", "limits", "load", "scenarios",
                                           "reliability"};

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

}  // namespace

// Shared with load_hexapod.cpp and load_chains.cpp (load_schema.hpp).

Limits ReadLimits(const Node& n) {
  n.ExpectMap({"force", "velocity"});
  Limits l;
  if (n.Has("force")) l.force = ReadLimit(n.Child("force"));
  if (n.Has("velocity")) l.velocity = ReadLimit(n.Child("velocity"));
  return l;
}

Limits Merge(const Limits& own, const Limits& defaults) {
  return Limits{own.force ? own.force : defaults.force, own.velocity ? own.velocity : defaults.velocity};
}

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

namespace {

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

// The payload load (docs/capacity.md): mass in kg, gravity in m/s²,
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
  for (const Chain& c : m.chains)
    for (const Joint& j : c.joints)
      for (size_t a = 0; a < j.axes.size(); ++a) {
        if (!j.axes[a].active) continue;
        if (!(force ? j.axes[a].force_limit : j.axes[a].velocity_limit))
          missing.push_back(c.name + "-" + j.AxisName(static_cast<int>(a)));
      }
  if (!missing.empty())
    throw where.Error(what + " needs a " + (force ? "force" : "velocity") + " limit on every active joint; " +
                      JoinNames(missing) + (missing.size() == 1 ? " has" : " have") + " none (add limits: {" +
                      (force ? "force" : "velocity") + ": …} at the top level as a default, or per " +
                      (m.hexapod ? "strut" : "active joint") + ")");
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
  ReadReliability(root, out);
  return out;
}

}  // namespace

}  // namespace ocmb::io::loader

namespace ocmb::io {

LoadedMechanism LoadMechanismText(const std::string& text, const std::string& display_name, bool json) {
  return loader::Read(loader::ParseTree(text, display_name, json), display_name);
}

namespace {
ModelImporter model_importer = nullptr;
bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

void SetModelImporter(ModelImporter importer) { model_importer = importer; }

LoadedMechanism LoadMechanismFile(const std::string& path) {
  if (EndsWith(path, ".sdf") || EndsWith(path, ".xml")) {
    if (!model_importer)
      throw InputError("reading SDFormat (.sdf) and MJCF (.xml) needs the importer, which this build lacks: run "
                       "scripts/setup --import (it installs libsdformat-dev and libmujoco-dev and rebuilds ocmb), or "
                       "load the YAML that 'ocmb import' writes",
                       DisplayName(path));
    std::vector<std::string> notes;
    const std::string yaml = model_importer(path, &notes);
    LoadedMechanism loaded = LoadMechanismText(yaml, DisplayName(path) + " (imported)", false);
    loaded.warnings.insert(loaded.warnings.begin(), notes.begin(), notes.end());
    return loaded;
  }
  const loader::Source s = loader::ReadSource(path);
  return LoadMechanismText(s.text, s.name, s.json);
}

std::vector<Pose> LoadPoses(const std::string& path, const std::string& angle_unit) {
  const loader::Source s = loader::ReadSource(path);
  Node root(loader::ParseTree(s.text, s.name, s.json), s.name, "the file");
  if (root.IsMap()) {
    root.ExpectMap({"poses"});
    root = root.Child("poses");
  }
  loader::Units units;
  units.angle = angle_unit;
  units.to_rad = RadiansPer(angle_unit);
  std::vector<Pose> poses;
  for (const Node& p : root.Items()) poses.push_back(loader::ReadPose(p, units, nullptr));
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
