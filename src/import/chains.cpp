// The importer's second step (docs/import.md): a model's
// bodies and joints grouped into rigid bodies (fixed joints and welds merged),
// the payload found where the chains from the ground meet, each chain walked
// from the ground to the payload through links of its own, and the result
// written in the general-chains format.
#include <fnmatch.h>

#include <algorithm>
#include <functional>
#include <nlohmann/json.hpp>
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

}  // namespace

Imported WriteMechanism(const ModelGraph& g, const std::string& file, const ImportOptions& options) {
  Imported out;
  const auto body_line = [&](const std::string& b) {
    const auto it = g.line.find(b);
    return it == g.line.end() ? 0 : it->second;
  };
  const auto require_body = [&](const std::string& b, const std::string& option) {
    if (std::find(g.bodies.begin(), g.bodies.end(), b) == g.bodies.end())
      Fail(file, 0, option + " '" + b + "' names no " + (g.format == "MJCF" ? "body" : "link") + " of model '" + g.model +
                        "'; valid: " + [&] {
                          std::string s;
                          for (size_t i = 0; i < g.bodies.size() && i < 20; ++i) s += (i ? ", " : "") + g.bodies[i];
                          return s;
                        }());
  };
  Groups groups;
  for (const Edge& e : g.edges)
    if (e.kind == EdgeKind::kFixed) groups.Join(e.parent, e.child);
  std::string ground = g.ground;
  if (!options.ground.empty()) {
    require_body(options.ground, "--ground");
    groups.Join(g.ground, options.ground);
  }
  ground = groups.Find(ground);

  // The payload: named, or the body a free joint floats (MJCF), or the one
  // where the chains meet: the child of two or more joints.
  std::string payload_body, payload_how = " (--payload)";
  if (!options.payload.empty()) {
    require_body(options.payload, "--payload");
    payload_body = options.payload;
  } else {
    // A floating body that two or more joints (connects) hold is the payload.
    std::vector<std::string> held;
    for (const Edge& f : g.edges) {
      if (f.kind != EdgeKind::kFree) continue;
      int holds = 0;
      for (const Edge& e : g.edges)
        if (e.kind == EdgeKind::kJoints && (groups.Find(e.parent) == groups.Find(f.child) || groups.Find(e.child) == groups.Find(f.child)))
          ++holds;
      if (holds >= 2) held.push_back(f.child);
    }
    if (held.size() == 1) {
      payload_body = held[0];
      payload_how = " (the body on a free joint that the chains hold; the free joint ignored)";
    }
    if (payload_body.empty()) {
      payload_how = " (where the chains from the ground meet)";
      std::map<std::string, int> arrivals;
      for (const Edge& e : g.edges)
        if (e.kind == EdgeKind::kJoints && groups.Find(e.child) != ground) ++arrivals[groups.Find(e.child)];
      std::vector<std::string> meeting;
      for (const std::string& b : g.bodies)
        if (groups.Find(b) == b && arrivals[b] >= 2) meeting.push_back(b);
      if (meeting.size() != 1) {
        std::string list;
        for (const std::string& b : meeting) list += (list.empty() ? "" : ", ") + b;
        Fail(file, 0, "model '" + g.model + "': " +
                          (meeting.empty() ? std::string("no link is where chains meet (the child of two joints): the model has no closed chain, or its joints point away from the payload")
                                           : "chains meet at several links (" + list + ")") +
                          "; name the payload with --payload LINK");
      }
      // The group's first link in file order names it (a weld's body1 may be listed later).
      for (const std::string& b : g.bodies)
        if (groups.Find(b) == meeting[0]) {
          payload_body = b;
          break;
        }
    }
  }
  const std::string payload = groups.Find(payload_body);
  if (payload == ground) Fail(file, body_line(payload_body), "the payload '" + payload_body + "' is fixed to the ground; name another with --payload");
  for (const Edge& e : g.edges)
    if (e.kind == EdgeKind::kFree && groups.Find(e.child) != payload)
      Fail(file, e.line, e.element + " lets body '" + e.child + "' float; only the payload ('" + payload_body +
                             "') may have a free joint (its chains hold it): remove it or make that body the payload");

  // Walk every chain from the ground, in file order, to the payload.
  std::vector<bool> used(g.edges.size(), false);
  std::map<std::string, std::string> owner;  // group -> chain that passes through it
  std::vector<Found> chains;
  const auto other_end = [&](const Edge& e, const std::string& from) {
    return groups.Find(e.parent) == from ? e.child : e.parent;
  };
  for (size_t i = 0; i < g.edges.size(); ++i) {
    const Edge& first = g.edges[i];
    if (first.kind != EdgeKind::kJoints || used[i]) continue;
    if (groups.Find(first.parent) != ground && groups.Find(first.child) != ground) continue;
    if (groups.Find(first.parent) == ground && groups.Find(first.child) == ground) {
      if (options.ground.empty())
        Fail(file, first.line, first.element + " joins the ground to itself ('" + first.parent + "' and '" + first.child + "' are fixed to it)");
      used[i] = true;  // --ground holds that link still: its joints to the world are locked
      out.notes.push_back(file + ": note: " + first.element + " joins the world to the ground '" + options.ground +
                          "' and is held fixed (--ground)");
      continue;
    }
    Found chain;
    std::string at = ground;
    size_t edge = i;
    std::string via = first.element;
    while (true) {
      used[edge] = true;
      const Edge& e = g.edges[edge];
      for (const Joint& j : e.joints) chain.joints.push_back(j);
      const std::string next_body = other_end(e, at);
      at = groups.Find(next_body);
      if (chain.name.empty()) chain.name = at == payload ? e.joints.front().name : next_body;
      if (at == payload) break;
      if (at == ground) Fail(file, e.line, e.element + " returns to the ground: a loop that never reaches the payload '" + payload_body + "'");
      if (const auto o = owner.find(at); o != owner.end())
        Fail(file, body_line(next_body), "link '" + next_body + "' is in two chains (" + o->second + " and " + chain.name +
                                             "); each chain must run from the ground to the payload through links of its own");
      owner[at] = chain.name;
      std::vector<size_t> onward;
      for (size_t k = 0; k < g.edges.size(); ++k)
        if (k != edge && g.edges[k].kind == EdgeKind::kJoints &&
            (groups.Find(g.edges[k].parent) == at || groups.Find(g.edges[k].child) == at))
          onward.push_back(k);
      if (onward.empty())
        Fail(file, body_line(next_body), "link '" + next_body + "' ends the chain from the ground through " + via +
                                             " without reaching the payload '" + payload_body + "': no path to the payload");
      if (onward.size() > 1) {
        std::string list;
        for (size_t k : onward) list += (list.empty() ? "" : ", ") + g.edges[k].element;
        Fail(file, body_line(next_body), "link '" + next_body + "' is in two chains (" + g.edges[edge].element + ", " + list +
                                             " meet there); each chain must run from the ground to the payload through links of its own");
      }
      edge = onward[0];
      if (used[edge]) Fail(file, g.edges[edge].line, g.edges[edge].element + " is reached twice: link '" + next_body + "' is in two chains");
    }
    chains.push_back(std::move(chain));
  }
  for (size_t k = 0; k < g.edges.size(); ++k)
    if (g.edges[k].kind == EdgeKind::kJoints && !used[k])
      Fail(file, g.edges[k].line, g.edges[k].element + " is on no chain from the ground to the payload '" + payload_body +
                                      "' (each joint must be; a branch or a dangling link cannot be analysed)");
  if (chains.empty()) Fail(file, 0, "model '" + g.model + "' has no joint to the ground '" + g.ground + "': no path to the payload (name the ground with --ground LINK)");

  // A configuration the libraries could not resolve (NaN, inf) is no mechanism.
  for (const Found& c : chains)
    for (const Joint& j : c.joints) {
      bool finite = !j.p_BJ_B || j.p_BJ_B->allFinite();
      for (const Axis& a : j.axes) finite = finite && a.u_B.allFinite() && a.p_BQ_B.allFinite();
      if (!finite) Fail(file, 0, "joint '" + j.name + "': its position or axis is not a finite number; check the poses on its chain");
    }
  if (!g.origin.at(payload_body).allFinite()) Fail(file, body_line(payload_body), "the payload '" + payload_body + "' has no finite position");

  // Names: the file's, less a leading "CHAIN_" (files need them unique model-wide, ocmb per chain).
  for (Found& c : chains) {
    if (!ValidName(c.name))
      Fail(file, body_line(c.name), "chain name '" + c.name + "' (its first link) is not a valid ocmb name; rename the link with letters, digits and '_' only");
    std::set<std::string> seen;
    for (Joint& j : c.joints) {
      const std::string prefix = c.name + "_";
      if (j.name.size() > prefix.size() && j.name.compare(0, prefix.size(), prefix) == 0) j.name = j.name.substr(prefix.size());
      if (!ValidName(j.name))
        Fail(file, 0, "joint '" + j.name + "' in chain '" + c.name + "' is not a valid ocmb name; rename it with letters, digits and '_' only");
      if (!seen.insert(j.name).second) Fail(file, 0, "chain '" + c.name + "' has two joints named '" + j.name + "'; rename one");
    }
  }
  // Active joints: --actuated, else the file's actuators (MJCF), else every prismatic joint.
  std::vector<std::string> active_names;
  std::vector<bool> pattern_used(options.actuated.size(), false);
  for (Found& c : chains)
    for (size_t k = 0; k < c.joints.size(); ++k) {
      Joint& j = c.joints[k];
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
      } else if (g.actuated) {
        active = g.actuated->count(j.name) > 0 || g.actuated->count(c.name + "_" + j.name) > 0;
      } else {
        active = j.type == JointType::kPrismatic;
      }
      if (!active) continue;
      if (j.axes.size() != 1)
        Fail(file, 0, "joint '" + full + "' is " + ToString(j.type) + " and cannot be active; only one-axis joints (revolute, prismatic) are actuated");
      j.axes[0].active = true;
      active_names.push_back(full);
    }
  for (size_t p = 0; p < options.actuated.size(); ++p)
    if (!pattern_used[p]) Fail(file, 0, "--actuated '" + options.actuated[p] + "' names no joint on a chain");
  std::string active_how = !options.actuated.empty() ? "named by --actuated"
                           : g.actuated            ? "driven by the file's actuators"
                                                   : "every prismatic joint (SDFormat names no actuators; choose others with --actuated)";
  if (options.actuated.empty() && !g.actuated)
    out.notes.push_back(file + ": note: active joints: every prismatic joint, " + std::to_string(active_names.size()) +
                        " (SDFormat has no actuators; choose with --actuated NAMES)");
  if (active_names.empty())
    Fail(file, 0, std::string("no active joint: ") +
                      (g.actuated ? "the file's actuators drive no joint on a chain"
                                  : "SDFormat names no actuators and the model has no prismatic joint") +
                      "; name the active joints with --actuated NAMES (names or globs, e.g. --actuated '*_base')");

  std::ostringstream y;
  y << "# Imported by 'ocmb import' from " << file << " (" << g.format << ", model '" << g.model << "').\n"
    << "# Ground: " << (options.ground.empty() ? g.ground : options.ground) << "; payload: " << payload_body
    << payload_how << ".\n"
    << "# Active joints: " << active_how << ".\n"
    << "# Points and axes in the model frame at the file's configuration; fixed joints and welds merged.\n"
    << "ocmb: 1\n"
    << "name: " << nlohmann::json(g.model).dump() << "\n"
    << "units: {length: m, angle: rad}\n"
    << "payload: {origin: " << Vector(g.origin.at(payload_body)) << "}\n"
    << "chains:\n";
  for (const Found& c : chains) {
    y << "  - name: " << c.name << "\n    joints:\n";
    for (const Joint& j : c.joints) {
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
  }
  if (!options.task.empty()) {
    y << "task: {required: [";
    for (size_t i = 0; i < options.task.size(); ++i) y << (i ? ", " : "") << options.task[i];
    y << "]}\n";
  }
  out.yaml = y.str();
  return out;
}

}  // namespace ocmb::import
