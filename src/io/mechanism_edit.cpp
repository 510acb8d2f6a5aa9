#include "ocmb/io/mechanism_edit.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ocmb/error.hpp"

namespace ocmb::io {

bool IsJsonPath(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read the file", path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The shortest spelling that reads back as the same double (as the JSON reports write it).
std::string Shortest(double x) { return nlohmann::json(x).dump(); }

void WriteJson(const std::string& path, const std::string& text, const HexapodSpec& spec, std::ostream& out) {
  nlohmann::ordered_json root = nlohmann::ordered_json::parse(text);
  nlohmann::ordered_json& struts = root["hexapod"]["struts"];
  if (!struts.is_array() || struts.size() != spec.struts.size())
    throw InputError("not a hexapod file with " + std::to_string(spec.struts.size()) + " struts", path);
  for (size_t i = 0; i < spec.struts.size(); ++i) {
    const StrutSpec& s = spec.struts[i];
    struts[i]["base"] = {s.p_BB_B.x(), s.p_BB_B.y(), s.p_BB_B.z()};
    struts[i]["top"] = {s.p_PT_P.x(), s.p_PT_P.y(), s.p_PT_P.z()};
  }
  out << root.dump(2) << "\n";
}

YAML::Node Point(const Vector3d& p) {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) seq.push_back(Shortest(p[i]));  // plain scalars: read back as numbers
  seq.SetStyle(YAML::EmitterStyle::Flow);
  return seq;
}

void WriteYaml(const std::string& path, const std::string& text, const HexapodSpec& spec, const std::string& comment,
               std::ostream& out) {
  YAML::Node root = YAML::Load(text);
  YAML::Node struts = root["hexapod"]["struts"];
  if (!struts.IsSequence() || struts.size() != spec.struts.size())
    throw InputError("not a hexapod file with " + std::to_string(spec.struts.size()) + " struts", path);
  for (size_t i = 0; i < spec.struts.size(); ++i) {
    YAML::Node strut = struts[i];
    strut["base"] = Point(spec.struts[i].p_BB_B);
    strut["top"] = Point(spec.struts[i].p_PT_P);
  }
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  YAML::Emitter e;
  e << root;
  out << e.c_str() << "\n";
}

}  // namespace

void WriteWithStrutPoints(const std::string& source_path, const HexapodSpec& spec, const std::string& comment,
                          std::ostream& out) {
  const std::string text = ReadText(source_path);
  if (IsJsonPath(source_path)) WriteJson(source_path, text, spec, out);
  else WriteYaml(source_path, text, spec, comment, out);
}

}  // namespace ocmb::io
