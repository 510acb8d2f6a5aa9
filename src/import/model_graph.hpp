#pragma once
// Internal to the importer: a model file read into bodies and the joints
// between them (sdf_reader.cpp, mjcf_reader.cpp), all in the base frame at the
// file's configuration, before the chains are found (chains.cpp).
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ocmb/import/import.hpp"
#include "ocmb/model/mechanism.hpp"

namespace ocmb::import {

/// How two bodies are joined: a one- or more-axis joint (in series), rigidly
/// (merged), or not at all (a free joint: only the payload may float).
enum class EdgeKind { kJoints, kFixed, kFree };

struct Edge {
  std::string parent, child;    ///< body names
  EdgeKind kind = EdgeKind::kJoints;
  std::vector<Joint> joints;    ///< kJoints: parent to child, base frame
  std::string element;          ///< for messages: "joint 'a'", "equality 'c1'"
  int line = 0;                 ///< the file's line, 0 when unknown
};

struct ModelGraph {
  std::string format;           ///< "SDFormat 1.8", "MJCF"
  std::string model;            ///< the model's name
  std::string ground = "world"; ///< the ground body
  std::vector<std::string> bodies;  ///< in file order, ground first
  std::map<std::string, Vector3d> origin;  ///< each body frame's origin, base frame
  std::map<std::string, int> line;         ///< each body's line, where known
  std::vector<Edge> edges;
  /// MJCF: the joints its actuators drive; nullopt for SDFormat (no actuators).
  std::optional<std::set<std::string>> actuated;
};

/// Chooses ground, payload and active joints, finds the chains (each from the
/// ground to the payload through links of its own) and writes the ocmb file.
Imported WriteMechanism(const ModelGraph& graph, const std::string& display_name, const ImportOptions& options);

/// An InputError at `line` of `display_name` (0: no line).
[[noreturn]] void Fail(const std::string& display_name, int line, const std::string& message);

/// The 1-based line of byte `at` of `text`.
int LineAt(const std::string& text, size_t at);

/// The 1-based line of the first `name="NAME"` in `text` inside an element
/// `<TAG`, or 0: MuJoCo's compiled model keeps no lines.
int LineOfName(const std::string& text, const std::string& tag, const std::string& name);

}  // namespace ocmb::import
