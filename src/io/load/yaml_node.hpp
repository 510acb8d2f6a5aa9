#pragma once
// Typed, located reads from a yaml-cpp tree: each failure is an InputError at
// the offending node's line and column, saying what was expected and the fix.
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "ocmb/error.hpp"

namespace ocmb::io {

class Node {
 public:
  Node(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  const YAML::Node& yaml() const { return node_; }
  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }

  /// An error located at this node.
  InputError Error(const std::string& message) const;
  /// `file:line:column: warning: message`, located at this node.
  std::string Warning(const std::string& message) const;

  /// Requires a mapping whose keys are all in `allowed` (and none repeated).
  void ExpectMap(const std::vector<std::string>& allowed) const;
  void ExpectSequence() const;
  bool Has(const std::string& key) const;
  /// Child `key`; throws "missing key" with `hint` (how to add it) when absent.
  Node Get(const std::string& key, const std::string& hint) const;
  /// Child `key`, or an undefined node when absent (check with Has()).
  Node Child(const std::string& key) const;
  std::vector<Node> Items() const;                        ///< sequence elements
  std::vector<std::pair<Node, Node>> Entries() const;     ///< mapping (key, value), file order

  std::string String() const;
  /// A name of [A-Za-z0-9_]+.
  std::string Name() const;
  double Number() const;  ///< finite
  bool Bool() const;
  int Integer() const;
  Eigen::Vector3d Vector3() const;
  /// A spatial 6-vector [tx, ty, tz, fx, fy, fz].
  Eigen::Matrix<double, 6, 1> Vector6() const;

 private:
  std::string Describe() const;
  YAML::Node node_;
  std::string file_, path_;
};

}  // namespace ocmb::io
