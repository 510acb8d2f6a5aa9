#include "ocmb/io/report/mechanism_edit.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ocmb/error.hpp"
#include "ocmb/io/load/file_text.hpp"
#include "ocmb/io/report/report.hpp"

namespace ocmb::io {

bool IsJsonPath(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

namespace {

// The shortest spelling that reads back as the same double (as the JSON reports write it).
std::string Shortest(double x) { return nlohmann::json(x).dump(); }

// The JSON file's tree with the new points.
nlohmann::ordered_json EditJson(const std::string& path, const std::string& text, const HexapodSpec& spec) {
  nlohmann::ordered_json root = nlohmann::ordered_json::parse(text);
  nlohmann::ordered_json& struts = root["hexapod"]["struts"];
  if (!struts.is_array() || struts.size() != spec.struts.size())
    throw InputError("not a hexapod file with " + std::to_string(spec.struts.size()) + " struts", path);
  for (size_t i = 0; i < spec.struts.size(); ++i) {
    const StrutSpec& s = spec.struts[i];
    struts[i]["base"] = {s.p_BB_B.x(), s.p_BB_B.y(), s.p_BB_B.z()};
    struts[i]["top"] = {s.p_PT_P.x(), s.p_PT_P.y(), s.p_PT_P.z()};
  }
  return root;
}

// A YAML tree as JSON: plain scalars that read as numbers, booleans or null become them.
nlohmann::ordered_json ToJson(const YAML::Node& n) {
  if (n.IsMap()) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const auto& kv : n) out[kv.first.as<std::string>()] = ToJson(kv.second);
    return out;
  }
  if (n.IsSequence()) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const auto& x : n) out.push_back(ToJson(x));
    return out;
  }
  if (!n.IsScalar()) return nullptr;
  const std::string text = n.Scalar();
  if (n.Tag() == "!") return text;  // quoted: a string
  if (text == "true" || text == "false") return text == "true";
  if (text == "null" || text == "~" || text.empty()) return nullptr;
  char* end = nullptr;
  const long long integer = std::strtoll(text.c_str(), &end, 10);
  if (*end == '\0') return integer;
  const double number = std::strtod(text.c_str(), &end);
  if (*end == '\0') return number;
  return text;
}

YAML::Node Point(const Vector3d& p) {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) seq.push_back(Shortest(p[i]));  // plain scalars: read back as numbers
  seq.SetStyle(YAML::EmitterStyle::Flow);
  return seq;
}

// The YAML file's tree with the new points.
YAML::Node EditYaml(const std::string& path, const std::string& text, const HexapodSpec& spec) {
  YAML::Node root = YAML::Load(text);
  YAML::Node struts = root["hexapod"]["struts"];
  if (!struts.IsSequence() || struts.size() != spec.struts.size())
    throw InputError("not a hexapod file with " + std::to_string(spec.struts.size()) + " struts", path);
  for (size_t i = 0; i < spec.struts.size(); ++i) {
    YAML::Node strut = struts[i];
    strut["base"] = Point(spec.struts[i].p_BB_B);
    strut["top"] = Point(spec.struts[i].p_PT_P);
  }
  return root;
}

void Comment(const std::string& comment, std::ostream& out) {
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
}

}  // namespace

void WriteWithStrutPoints(const std::string& source_path, const HexapodSpec& spec, const std::string& comment,
                          bool json, std::ostream& out) {
  if (source_path == "-")  // read already, and the edit keeps the file's own layout
    throw InputError("the design is written as an edit of the mechanism file: give it as a file, not '-'",
                     DisplayName(source_path));
  const std::string text = ReadFileText(source_path);
  if (IsJsonPath(source_path)) {
    const nlohmann::ordered_json root = EditJson(source_path, text, spec);
    if (json) {
      out << root.dump(2) << "\n";
    } else {
      Comment(comment, out);
      WriteYaml(root, out);
    }
    return;
  }
  const YAML::Node root = EditYaml(source_path, text, spec);
  if (json) {
    out << ToJson(root).dump(2) << "\n";
  } else {
    Comment(comment, out);
    YAML::Emitter e;
    e << root;
    out << e.c_str() << "\n";
  }
}

}  // namespace ocmb::io
