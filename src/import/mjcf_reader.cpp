// MJCF through MuJoCo (docs/import.md): mj_loadXML compiles
// the text, and the compiled model's kinematics at qpos0 give every joint's
// anchor and axis in the world frame. Loops: <connect> a spherical joint at its
// anchor, <weld> rigid; actuators name the active joints.
#include <mujoco/mujoco.h>

#include <cctype>
#include <cstring>
#include <memory>
#include <mutex>
#include <regex>

#include "import/mjcf_reader.hpp"
#include "import/model_graph.hpp"

namespace ocmb::import {

namespace {

std::mutex mujoco_mutex;  // mju_user_warning is one global

void IgnoreWarning(const char*) {}

// MuJoCo's fatal errors end the process by default: here they become exceptions.
struct MujocoFatal {
  std::string message;
};
void ThrowError(const char* message) { throw MujocoFatal{message ? message : "fatal error"}; }

// MuJoCo's message, located: "… Element 'body', line 7" or "XML parse error at line 3".
[[noreturn]] void LibraryError(const std::string& message, const std::string& file) {
  std::smatch m;
  int line = 0;
  static const std::regex kLine("line ([0-9]+)");
  if (std::regex_search(message, m, kLine)) line = std::stoi(m[1]);
  std::string text;  // one line, single spaces
  for (const char c : message)
    if (!std::isspace(static_cast<unsigned char>(c))) text += c;
    else if (!text.empty() && text.back() != ' ') text += ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  Fail(file, line, "MJCF: " + text);
}

std::string Name(const mjModel* m, int address) { return address >= 0 ? std::string(m->names + address) : ""; }

Vector3d At(const mjtNum* v, int i) { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }

// The model compiled by MuJoCo from the text (through a virtual file: nothing
// else is read), and its kinematics at the file's configuration.
struct Compiled {
  std::unique_ptr<mjModel, void (*)(mjModel*)> m{nullptr, mj_deleteModel};
  std::unique_ptr<mjData, void (*)(mjData*)> d{nullptr, mj_deleteData};
};
Compiled Compile(const std::string& text, const std::string& file) {
  Compiled c;
  char error[1000] = "";
  {
    std::lock_guard<std::mutex> lock(mujoco_mutex);
    mju_user_warning = IgnoreWarning;
    mju_user_error = ThrowError;
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    try {
      const char* name = "model.xml";
      if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(text.size())) != 0)
        throw MujocoFatal{"the model text could not be held in memory"};
      std::memcpy(vfs->filedata[0], text.data(), text.size());
      c.m.reset(mj_loadXML(name, vfs.get(), error, sizeof error));
      if (c.m) {
        c.d.reset(mj_makeData(c.m.get()));
        if (!c.d) throw MujocoFatal{"could not allocate the model's data"};
        mj_kinematics(c.m.get(), c.d.get());
      }
    } catch (const MujocoFatal& fatal) {
      mj_deleteVFS(vfs.get());
      mju_user_error = nullptr;
      LibraryError(fatal.message, file);
    }
    mj_deleteVFS(vfs.get());
    mju_user_error = nullptr;
  }
  if (!c.m) LibraryError(error[0] ? error : "the model did not compile", file);
  return c;
}

// The bodies, named (an unnamed one bodyN), with their lines and origins; returns the names by index.
std::vector<std::string> ReadBodies(const mjModel* m, const mjData* d, const std::string& text, ModelGraph& g) {
  std::vector<std::string> body(static_cast<size_t>(m->nbody));
  for (int b = 0; b < m->nbody; ++b) {
    body[b] = b == 0 ? "world" : Name(m, m->name_bodyadr[b]);
    if (body[b].empty()) {
      body[b] = "body" + std::to_string(b);
      g.line[body[b]] = 0;
    } else {
      g.line[body[b]] = LineOfName(text, "body", body[b]);
    }
    g.bodies.push_back(body[b]);
    g.origin[body[b]] = At(d->xpos, b);
  }
  return body;
}

// The tree: a body's joints in series from its parent; none: welded to it.
void ReadTree(const mjModel* m, const mjData* d, const std::string& text, const std::string& file,
              const std::vector<std::string>& body, ModelGraph& g) {
  for (int b = 1; b < m->nbody; ++b) {
    Edge e;
    e.parent = body[m->body_parentid[b]];
    e.child = body[b];
    e.element = "body '" + body[b] + "'";
    e.line = g.line[body[b]];
    if (m->body_jntnum[b] == 0) e.kind = EdgeKind::kFixed;
    for (int k = 0; k < m->body_jntnum[b]; ++k) {
      const int j = m->body_jntadr[b] + k;
      const std::string name = Name(m, m->name_jntadr[j]);
      int line = name.empty() ? g.line[body[b]] : LineOfName(text, "joint", name);
      if (line == 0 && !name.empty()) line = LineOfName(text, "freejoint", name);
      if (name.empty()) Fail(file, line, "joint " + std::to_string(k + 1) + " of body '" + body[b] + "' has no name; name it (name=\"…\")");
      const Vector3d point = At(d->xanchor, j), axis = At(d->xaxis, j);
      switch (m->jnt_type[j]) {
        case mjJNT_HINGE:
          e.joints.push_back(MakeRevolute(name, axis.normalized(), point));
          break;
        case mjJNT_SLIDE:
          e.joints.push_back(MakePrismatic(name, axis.normalized()));
          break;
        case mjJNT_BALL:
          e.joints.push_back(MakeSpherical(name, point));
          break;
        case mjJNT_FREE:
          if (m->body_jntnum[b] > 1) Fail(file, line, "joint '" + name + "' is free beside other joints of body '" + body[b] + "'");
          e.kind = EdgeKind::kFree;
          e.element = "free joint '" + name + "'";
          break;
      }
      if (k == 0) {
        e.element = (e.kind == EdgeKind::kFree ? "free joint '" : "joint '") + name + "'";
        e.line = line;
      }
    }
    g.edges.push_back(std::move(e));
  }
}

// The loops: <connect> a spherical joint, <weld> a rigid join; other equalities refused.
void ReadLoops(const mjModel* m, const mjData* d, const std::string& text, const std::string& file,
               const std::vector<std::string>& body, ModelGraph& g) {
  for (int i = 0; i < m->neq; ++i) {
    const std::string name = Name(m, m->name_eqadr[i]);
    const int b1 = m->eq_obj1id[i], b2 = m->eq_obj2id[i];
    const std::string element = "equality " + (name.empty() ? "#" + std::to_string(i + 1) : "'" + name + "'");
    const char* const tags[] = {"connect", "weld", "joint", "tendon", "distance"};
    const int type = m->eq_type[i];
    const int line = name.empty() || type < 0 || type > 4 ? 0 : LineOfName(text, tags[type], name);
    if (!m->eq_active[i]) continue;  // an inactive constraint closes nothing
    Edge e;
    e.element = element;
    e.line = line;
    if (m->eq_type[i] == mjEQ_CONNECT) {
      e.parent = body[b1];
      e.child = body[b2];
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b1);
      const Vector3d anchor(m->eq_data[mjNEQDATA * i], m->eq_data[mjNEQDATA * i + 1], m->eq_data[mjNEQDATA * i + 2]);
      e.joints.push_back(MakeSpherical(name.empty() ? body[b1] + "_connect" : name, At(d->xpos, b1) + R * anchor));
    } else if (m->eq_type[i] == mjEQ_WELD) {
      e.parent = body[b1];
      e.child = body[b2];
      e.kind = EdgeKind::kFixed;
    } else {
      Fail(file, line, element + " couples " + (m->eq_type[i] == mjEQ_JOINT ? "joints" : "tendons") +
                           "; ocmb closes loops with <connect> (a spherical joint) and <weld> only");
    }
    g.edges.push_back(std::move(e));
  }
}

// Actuators name the active joints.
std::set<std::string> ReadActuated(const mjModel* m, const std::string& text, const std::string& file) {
  std::set<std::string> actuated;
  for (int a = 0; a < m->nu; ++a) {
    const std::string name = Name(m, m->name_actuatoradr[a]);
    const int type = m->actuator_trntype[a];
    if (type != mjTRN_JOINT && type != mjTRN_JOINTINPARENT)
      Fail(file, LineOfName(text, "", name), "actuator '" + name + "' drives a " +
                                                 (type == mjTRN_TENDON ? "tendon" : type == mjTRN_SITE ? "site" : "transmission") +
                                                 "; ocmb takes actuators on joints (joint=\"…\")");
    const int j = m->actuator_trnid[2 * a];
    actuated.insert(Name(m, m->name_jntadr[j]));
  }
  return actuated;
}

}  // namespace

ModelGraph ReadMjcf(const std::string& text, const std::string& file, const ImportOptions& options) {
  if (!options.model.empty()) Fail(file, 0, "--model is for SDFormat worlds; an MJCF file holds one model");
  const Compiled c = Compile(text, file);
  ModelGraph g;
  g.format = "MJCF";
  g.model = Name(c.m.get(), 0);  // the <mujoco model="…"> name comes first in names
  if (g.model.empty()) g.model = file;
  const std::vector<std::string> body = ReadBodies(c.m.get(), c.d.get(), text, g);
  ReadTree(c.m.get(), c.d.get(), text, file, body, g);
  ReadLoops(c.m.get(), c.d.get(), text, file, body, g);
  g.actuated = ReadActuated(c.m.get(), text, file);
  return g;
}

}  // namespace ocmb::import
