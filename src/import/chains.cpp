// The importer's second step (docs/import.md): a model's
// bodies and joints grouped into rigid bodies (fixed joints and welds merged),
// the payload found where the chains from the ground meet, each chain walked
// from the ground to the payload through links of its own, and the result
// written in the general-chains format.
#include <fnmatch.h>

#include <algorithm>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "import/model_graph.hpp"
#include "ocmb/error.hpp"

namespace ocmb::import {

void Fail(const std::string& display_name, int line, const std::string& message) {
  throw InputError(message, display_name, line, 0);  // the libraries give lines, not columns
}

int LineAt(const std::string& text, size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

int LineOfName(const std::string& text, const std::string& tag, const std::string& name) {
  if (name.empty()) return 0;
  for (const char quote : {'"', '\''}) {
    const std::string key = std::string("name=") + quote + name + quote;
    for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
      const size_t open = text.rfind('<', at);
      if (open == std::string::npos || text.compare(open + 1, tag.size(), tag) != 0) continue;
      return LineAt(text, open);
    }
  }
  return 0;
}

namespace {

bool ValidName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// Rigid groups of bodies: union-find over fixed joints and welds.
class Groups {
 public:
  std::string Find(const std::string& b) {
    auto it = parent_.find(b);
    if (it == parent_.end() || it->second == b) return b;
    return it->second = Find(it->second);
  }
  void Join(const std::string& keep, const std::string& other) {
    const std::string a = Find(keep), b = Find(other);
    if (a != b) parent_[b] = a;
  }

 private:
  std::map<std::string, std::string> parent_;
};

std::string Number(double x) { return nlohmann::json(x == 0 ? 0.0 : x).dump(); }  // shortest round trip, no -0
std::string Vector(const Vector3d& v) { return "[" + Number(v.x()) + ", " + Number(v.y()) + ", " + Number(v.z()) + "]"; }

bool Matches(const std::string& pattern, const std::string& name) {
  return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

struct Found {
  std::string name;       // chain name: its first body below the ground
  std::vector<Joint> joints;
};

// What the phases of WriteMechanism share: the model, where its messages
// point, the options, and what the phases found so far.
struct Import {
  Import(const ModelGraph& graph, const std::string& display_name, const ImportOptions& import_options)
      : g(graph), file(display_name), options(import_options) {}
  const ModelGraph& g;
  const std::string& file;
  const ImportOptions& options;
  Imported out;
  Groups groups;               // rigid groups: fixed joints and welds merged
  std::string ground;          // the ground's group
  std::string payload_body, payload_how = " (--payload)";
  std::string payload;         // the payload's group
  std::vector<Found> chains;
  std::string active_how;

  int BodyLine(const std::string& b) const {
    const auto it = g.line.find(b);
    return it == g.line.end() ? 0 : it->second;
  }
  void RequireBody(const std::string& b, const std::string& option) const {
    if (std::find(g.bodies.begin(), g.bodies.end(), b) != g.bodies.end()) return;
    std::string valid;
    for (size_t i = 0; i < g.bodies.size() && i < 20; ++i) valid += (i ? ", " : "") + g.bodies[i];
    Fail(file, 0, option + " '" + b + "' names no " + (g.format == "MJCF" ? "body" : "link") + " of model '" + g.model +
                      "'; valid: " + valid);
  }
};

// Fixed joints and welds merge bodies into rigid groups; --ground joins its link to the world.
void GroupRigidBodies(Import& im) {
  for (const Edge& e : im.g.edges)
    if (e.kind == EdgeKind::kFixed) im.groups.Join(e.parent, e.child);
  if (!im.options.ground.empty()) {
    im.RequireBody(im.options.ground, "--ground");
    im.groups.Join(im.g.ground, im.options.ground);
  }
  im.ground = im.groups.Find(im.g.ground);
}

// A floating body that two or more joints (connects) hold is the payload (MJCF); "" when none is.
std::string HeldFloatingBody(Import& im) {
  std::vector<std::string> held;
  for (const Edge& f : im.g.edges) {
    if (f.kind != EdgeKind::kFree) continue;
    int holds = 0;
    for (const Edge& e : im.g.edges)
      if (e.kind == EdgeKind::kJoints && (im.groups.Find(e.parent) == im.groups.Find(f.child) ||
                                          im.groups.Find(e.child) == im.groups.Find(f.child)))
        ++holds;
    if (holds >= 2) held.push_back(f.child);
  }
  return held.size() == 1 ? held[0] : "";
}

// The body where the chains from the ground meet: the child of two or more joints.
std::string MeetingBody(Import& im) {
  const ModelGraph& g = im.g;
  std::map<std::string, int> arrivals;
  for (const Edge& e : g.edges)
    if (e.kind == EdgeKind::kJoints && im.groups.Find(e.child) != im.ground) ++arrivals[im.groups.Find(e.child)];
  std::vector<std::string> meeting;
  for (const std::string& b : g.bodies)
    if (im.groups.Find(b) == b && arrivals[b] >= 2) meeting.push_back(b);
  if (meeting.size() != 1) {
    std::string list;
    for (const std::string& b : meeting) list += (list.empty() ? "" : ", ") + b;
    Fail(im.file, 0, "model '" + g.model + "': " +
                         (meeting.empty() ? std::string("no link is where chains meet (the child of two joints): the model has no closed chain, or its joints point away from the payload")
                                          : "chains meet at several links (" + list + ")") +
                         "; name the payload with --payload LINK");
  }
  // The group's first link in file order names it (a weld's body1 may be listed later).
  for (const std::string& b : g.bodies)
    if (im.groups.Find(b) == meeting[0]) return b;
  return meeting[0];
}

// The payload: named, or the body a free joint floats (MJCF), or the one where the chains meet.
void FindPayload(Import& im) {
  if (!im.options.payload.empty()) {
    im.RequireBody(im.options.payload, "--payload");
    im.payload_body = im.options.payload;
  } else {
    im.payload_body = HeldFloatingBody(im);
    if (!im.payload_body.empty()) {
      im.payload_how = " (the body on a free joint that the chains hold; the free joint ignored)";
    } else {
      im.payload_how = " (where the chains from the ground meet)";
      im.payload_body = MeetingBody(im);
    }
  }
  im.payload = im.groups.Find(im.payload_body);
  if (im.payload == im.ground)
    Fail(im.file, im.BodyLine(im.payload_body),
         "the payload '" + im.payload_body + "' is fixed to the ground; name another with --payload");
  for (const Edge& e : im.g.edges)
    if (e.kind == EdgeKind::kFree && im.groups.Find(e.child) != im.payload)
      Fail(im.file, e.line, e.element + " lets body '" + e.child + "' float; only the payload ('" + im.payload_body +
                                "') may have a free joint (its chains hold it): remove it or make that body the payload");
}

// One chain from the ground through edge `i` to the payload, marking the edges `used`.
Found WalkChain(Import& im, size_t i, std::vector<bool>& used, std::map<std::string, std::string>& owner) {
  const ModelGraph& g = im.g;
  const auto other_end = [&](const Edge& e, const std::string& from) {
    return im.groups.Find(e.parent) == from ? e.child : e.parent;
  };
  Found chain;
  std::string at = im.ground;
  size_t edge = i;
  const std::string via = g.edges[i].element;
  while (true) {
    used[edge] = true;
    const Edge& e = g.edges[edge];
    for (const Joint& j : e.joints) chain.joints.push_back(j);
    const std::string next_body = other_end(e, at);
    at = im.groups.Find(next_body);
    if (chain.name.empty()) chain.name = at == im.payload ? e.joints.front().name : next_body;
    if (at == im.payload) return chain;
    if (at == im.ground)
      Fail(im.file, e.line, e.element + " returns to the ground: a loop that never reaches the payload '" + im.payload_body + "'");
    if (const auto o = owner.find(at); o != owner.end())
      Fail(im.file, im.BodyLine(next_body), "link '" + next_body + "' is in two chains (" + o->second + " and " + chain.name +
                                                "); each chain must run from the ground to the payload through links of its own");
    owner[at] = chain.name;
    std::vector<size_t> onward;
    for (size_t k = 0; k < g.edges.size(); ++k)
      if (k != edge && g.edges[k].kind == EdgeKind::kJoints &&
          (im.groups.Find(g.edges[k].parent) == at || im.groups.Find(g.edges[k].child) == at))
        onward.push_back(k);
    if (onward.empty())
      Fail(im.file, im.BodyLine(next_body), "link '" + next_body + "' ends the chain from the ground through " + via +
                                                " without reaching the payload '" + im.payload_body + "': no path to the payload");
    if (onward.size() > 1) {
      std::string list;
      for (size_t k : onward) list += (list.empty() ? "" : ", ") + g.edges[k].element;
      Fail(im.file, im.BodyLine(next_body), "link '" + next_body + "' is in two chains (" + g.edges[edge].element + ", " +
                                                list + " meet there); each chain must run from the ground to the payload through links of its own");
    }
    edge = onward[0];
    if (used[edge]) Fail(im.file, g.edges[edge].line, g.edges[edge].element + " is reached twice: link '" + next_body + "' is in two chains");
  }
}

// Every chain from the ground, in file order, to the payload; every joint on one.
void WalkChains(Import& im) {
  const ModelGraph& g = im.g;
  std::vector<bool> used(g.edges.size(), false);
  std::map<std::string, std::string> owner;  // group -> chain that passes through it
  for (size_t i = 0; i < g.edges.size(); ++i) {
    const Edge& first = g.edges[i];
    if (first.kind != EdgeKind::kJoints || used[i]) continue;
    const bool from_ground = im.groups.Find(first.parent) == im.ground, to_ground = im.groups.Find(first.child) == im.ground;
    if (!from_ground && !to_ground) continue;
    if (from_ground && to_ground) {
      if (im.options.ground.empty())
        Fail(im.file, first.line, first.element + " joins the ground to itself ('" + first.parent + "' and '" + first.child + "' are fixed to it)");
      used[i] = true;  // --ground holds that link still: its joints to the world are locked
      im.out.notes.push_back(im.file + ": note: " + first.element + " joins the world to the ground '" + im.options.ground +
                             "' and is held fixed (--ground)");
      continue;
    }
    im.chains.push_back(WalkChain(im, i, used, owner));
  }
  for (size_t k = 0; k < g.edges.size(); ++k)
    if (g.edges[k].kind == EdgeKind::kJoints && !used[k])
      Fail(im.file, g.edges[k].line, g.edges[k].element + " is on no chain from the ground to the payload '" + im.payload_body +
                                         "' (each joint must be; a branch or a dangling link cannot be analysed)");
  if (im.chains.empty())
    Fail(im.file, 0, "model '" + g.model + "' has no joint to the ground '" + g.ground +
                         "': no path to the payload (name the ground with --ground LINK)");
}

// A configuration the libraries could not resolve (NaN, inf) is no mechanism.
void RequireFinite(const Import& im) {
  for (const Found& c : im.chains)
    for (const Joint& j : c.joints) {
      bool finite = !j.p_BJ_B || j.p_BJ_B->allFinite();
      for (const Axis& a : j.axes) finite = finite && a.u_B.allFinite() && a.p_BQ_B.allFinite();
      if (!finite) Fail(im.file, 0, "joint '" + j.name + "': its position or axis is not a finite number; check the poses on its chain");
    }
  if (!im.g.origin.at(im.payload_body).allFinite())
    Fail(im.file, im.BodyLine(im.payload_body), "the payload '" + im.payload_body + "' has no finite position");
}

// Names: the file's, less a leading "CHAIN_" (files need them unique model-wide, ocmb per chain).
void NameJoints(Import& im) {
  for (Found& c : im.chains) {
    if (!ValidName(c.name))
      Fail(im.file, im.BodyLine(c.name), "chain name '" + c.name + "' (its first link) is not a valid ocmb name; rename the link with letters, digits and '_' only");
    std::set<std::string> seen;
    for (Joint& j : c.joints) {
      const std::string prefix = c.name + "_";
      if (j.name.size() > prefix.size() && j.name.compare(0, prefix.size(), prefix) == 0) j.name = j.name.substr(prefix.size());
      if (!ValidName(j.name))
        Fail(im.file, 0, "joint '" + j.name + "' in chain '" + c.name + "' is not a valid ocmb name; rename it with letters, digits and '_' only");
      if (!seen.insert(j.name).second) Fail(im.file, 0, "chain '" + c.name + "' has two joints named '" + j.name + "'; rename one");
    }
  }
}

// Active joints: --actuated, else the file's actuators (MJCF), else every prismatic joint.
void MarkActiveJoints(Import& im) {
  const ImportOptions& options = im.options;
  std::vector<std::string> active_names;
  std::vector<bool> pattern_used(options.actuated.size(), false);
  for (Found& c : im.chains)
    for (Joint& j : c.joints) {
      const std::string full = c.name + "-" + j.name;
      bool active = false;
      if (!options.actuated.empty()) {
        for (size_t p = 0; p < options.actuated.size(); ++p) {
          // A name matches as written in the file or as ocmb spells it (CHAIN-JOINT).
          if (Matches(options.actuated[p], j.name) || Matches(options.actuated[p], full) ||
              Matches(options.actuated[p], c.name + "_" + j.name)) {
            active = true;
            pattern_used[p] = true;
          }
        }
      } else if (im.g.actuated) {
        active = im.g.actuated->count(j.name) > 0 || im.g.actuated->count(c.name + "_" + j.name) > 0;
      } else {
        active = j.type == JointType::kPrismatic;
      }
      if (!active) continue;
      if (j.axes.size() != 1)
        Fail(im.file, 0, "joint '" + full + "' is " + ToString(j.type) + " and cannot be active; only one-axis joints (revolute, prismatic) are actuated");
      j.axes[0].active = true;
      active_names.push_back(full);
    }
  for (size_t p = 0; p < options.actuated.size(); ++p)
    if (!pattern_used[p]) Fail(im.file, 0, "--actuated '" + options.actuated[p] + "' names no joint on a chain");
  im.active_how = !options.actuated.empty() ? "named by --actuated"
                  : im.g.actuated           ? "driven by the file's actuators"
                                            : "every prismatic joint (SDFormat names no actuators; choose others with --actuated)";
  if (options.actuated.empty() && !im.g.actuated)
    im.out.notes.push_back(im.file + ": note: active joints: every prismatic joint, " + std::to_string(active_names.size()) +
                           " (SDFormat has no actuators; choose with --actuated NAMES)");
  if (active_names.empty())
    Fail(im.file, 0, std::string("no active joint: ") +
                         (im.g.actuated ? "the file's actuators drive no joint on a chain"
                                        : "SDFormat names no actuators and the model has no prismatic joint") +
                         "; name the active joints with --actuated NAMES (names or globs, e.g. --actuated '*_base')");
}

// One joint of the general-chains format, on one line.
void WriteJoint(const Joint& j, std::ostream& y) {
  y << "      - {name: " << j.name << ", type: " << ToString(j.type);
  switch (j.type) {
    case JointType::kRevolute:
      y << ", axis: " << Vector(j.axes[0].u_B) << ", point: " << Vector(j.axes[0].p_BQ_B);
      break;
    case JointType::kPrismatic:
      y << ", axis: " << Vector(j.axes[0].u_B);
      break;
    case JointType::kUniversal:
      y << ", point: " << Vector(*j.p_BJ_B) << ", axes: [" << Vector(j.axes[0].u_B) << ", " << Vector(j.axes[1].u_B) << "]";
      break;
    case JointType::kSpherical:
      y << ", point: " << Vector(*j.p_BJ_B);
      break;
    case JointType::kCylindrical:
      y << ", axis: " << Vector(j.axes[0].u_B) << ", point: " << Vector(j.axes[0].p_BQ_B);
      break;
  }
  if (j.axes.size() == 1 && j.axes[0].active) y << ", active: true";
  y << "}\n";
}

// The mechanism in the general-chains format, with comments saying where it came from.
std::string MechanismYaml(const Import& im) {
  const ModelGraph& g = im.g;
  std::ostringstream y;
  y << "# Imported by 'ocmb import' from " << im.file << " (" << g.format << ", model '" << g.model << "').\n"
    << "# Ground: " << (im.options.ground.empty() ? g.ground : im.options.ground) << "; payload: " << im.payload_body
    << im.payload_how << ".\n"
    << "# Active joints: " << im.active_how << ".\n"
    << "# Points and axes in the model frame at the file's configuration; fixed joints and welds merged.\n"
    << "ocmb: 1\n"
    << "name: " << nlohmann::json(g.model).dump() << "\n"
    << "units: {length: m, angle: rad}\n"
    << "payload: {origin: " << Vector(g.origin.at(im.payload_body)) << "}\n"
    << "chains:\n";
  for (const Found& c : im.chains) {
    y << "  - name: " << c.name << "\n    joints:\n";
    for (const Joint& j : c.joints) WriteJoint(j, y);
  }
  if (!im.options.task.empty()) {
    y << "task: {required: [";
    for (size_t i = 0; i < im.options.task.size(); ++i) y << (i ? ", " : "") << im.options.task[i];
    y << "]}\n";
  }
  return y.str();
}

}  // namespace

Imported WriteMechanism(const ModelGraph& g, const std::string& file, const ImportOptions& options) {
  Import im(g, file, options);
  GroupRigidBodies(im);
  FindPayload(im);
  WalkChains(im);
  RequireFinite(im);
  NameJoints(im);
  MarkActiveJoints(im);
  im.out.yaml = MechanismYaml(im);
  return im.out;
}

}  // namespace ocmb::import
