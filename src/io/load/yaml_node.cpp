#include "io/load/yaml_node.hpp"

#include "common/names.hpp"

#include <cmath>
#include <set>

#include "ocmb/model/fault.hpp"

namespace ocmb::io {

InputError Node::Error(const std::string& message) const {
  const YAML::Mark mark = node_.IsDefined() ? node_.Mark() : YAML::Mark::null_mark();
  const bool known = mark.line >= 0 && !(mark.line == -1);
  return InputError(message, file_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0);
}

std::string Node::Warning(const std::string& message) const {
  const InputError located = Error(message);
  std::string where = located.file();
  if (located.line() > 0) where += ":" + std::to_string(located.line());
  if (located.column() > 0) where += ":" + std::to_string(located.column());
  return (where.empty() ? "" : where + ": ") + "warning: " + message;
}

std::string Node::Describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a mapping";
  if (node_.IsSequence()) return "a list of " + std::to_string(node_.size());
  return "'" + node_.Scalar() + "'";
}

void Node::ExpectMap(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap())
    throw Error(path_ + " must be a mapping of " + JoinNames(allowed) + ", not " + Describe());
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    const Node key(entry.first, file_, path_);
    const std::string k = key.IsScalar() ? entry.first.Scalar() : "";
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      throw key.Error("unknown key '" + k + "' in " + path_ + Suggest(k, allowed, "keys"));
    }
    if (!seen.insert(k).second) throw key.Error("key '" + k + "' appears twice in " + path_ + "; keep one");
  }
}

void Node::ExpectSequence() const {
  if (!node_.IsSequence()) throw Error(path_ + " must be a list, not " + Describe());
}

bool Node::Has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

Node Node::Get(const std::string& key, const std::string& hint) const {
  if (!Has(key)) throw Error("missing key '" + key + "' in " + path_ + "; " + hint);
  return Child(key);
}

Node Node::Child(const std::string& key) const {
  const std::string child_path = path_ == "the file" ? key : path_ + "." + key;
  return Node(node_.IsMap() ? node_[key] : YAML::Node(), file_, child_path);
}

std::vector<Node> Node::Items() const {
  ExpectSequence();
  std::vector<Node> items;
  for (size_t i = 0; i < node_.size(); ++i)
    items.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  return items;
}

std::vector<std::pair<Node, Node>> Node::Entries() const {
  std::vector<std::pair<Node, Node>> out;
  for (const auto& entry : node_) {
    const std::string k = entry.first.IsScalar() ? entry.first.Scalar() : "?";
    out.emplace_back(Node(entry.first, file_, path_), Node(entry.second, file_, path_ + "." + k));
  }
  return out;
}

std::string Node::String() const {
  if (!node_.IsScalar()) throw Error(path_ + " must be text, not " + Describe());
  return node_.Scalar();
}

std::string Node::Name() const {
  const std::string s = String();
  const bool ok = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
  if (!ok)
    throw Error(path_ + " '" + s + "' is not a valid name; names use only letters, digits and '_' "
                "(e.g. 'strut_4')");
  return s;
}

double Node::Number() const {
  if (!node_.IsScalar()) throw Error(path_ + " must be a number, not " + Describe());
  const std::string& s = node_.Scalar();
  if (node_.Tag() == "!")  // quoted: YAML's and JSON's text, even when it reads as a number
    throw Error(path_ + " must be a number, not the text \"" + s + "\"; write it without quotes");
  double value = 0;
  size_t used = 0;
  try {
    value = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string lower = s;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  if (lower.find("inf") != std::string::npos || lower.find("nan") != std::string::npos)
    throw Error(path_ + " is '" + s + "'; it must be a finite number");
  if (used == 0 || used != s.size() || s.find_first_of("xXpP") != std::string::npos)
    throw Error(path_ + " must be a number, not '" + s + "'");
  if (!std::isfinite(value))
    throw Error(path_ + " is '" + s + "'; it must be a finite number");
  return value;
}

bool Node::Bool() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  throw Error(path_ + " must be true or false, not " + Describe());
}

int Node::Integer() const {
  const double v = Number();
  if (v != std::floor(v) || std::abs(v) > 1e9) throw Error(path_ + " must be a whole number, not '" + String() + "'");
  return static_cast<int>(v);
}

Eigen::Vector3d Node::Vector3() const {
  if (!node_.IsSequence() || node_.size() != 3)
    throw Error(path_ + " must be a list of 3 numbers [x, y, z], not " + Describe());
  const std::vector<Node> items = Items();
  return Eigen::Vector3d(items[0].Number(), items[1].Number(), items[2].Number());
}

Eigen::Matrix<double, 6, 1> Node::Vector6() const {
  if (!node_.IsSequence() || node_.size() != 6)
    throw Error(path_ + " must be a list of 6 numbers [tx, ty, tz, fx, fy, fz], not " + Describe());
  const std::vector<Node> items = Items();
  Eigen::Matrix<double, 6, 1> v;
  for (int i = 0; i < 6; ++i) v[i] = items[i].Number();
  return v;
}

}  // namespace ocmb::io
