#include <yaml-cpp/yaml.h>

#include "ocmb/io/report/report.hpp"

namespace ocmb::io {

namespace {

void Emit(YAML::Emitter& e, const nlohmann::ordered_json& j) {
  if (j.is_object()) {
    e << YAML::BeginMap;
    for (const auto& [key, value] : j.items()) {
      e << YAML::Key << key << YAML::Value;
      Emit(e, value);
    }
    e << YAML::EndMap;
  } else if (j.is_array()) {
    // Lists of numbers (vectors, matrix rows) read best on one line.
    const bool flat = std::all_of(j.begin(), j.end(), [](const auto& x) { return x.is_primitive(); });
    e << (flat ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const auto& x : j) Emit(e, x);
    e << YAML::EndSeq;
  } else if (j.is_null()) {
    e << YAML::Null;
  } else if (j.is_boolean()) {
    e << j.get<bool>();
  } else if (j.is_number_integer()) {
    e << j.get<long long>();
  } else if (j.is_number()) {
    e << j.dump();  // the same shortest round-trip spelling as the JSON report
  } else {
    e << j.get<std::string>();
  }
}

}  // namespace

void WriteYaml(const nlohmann::ordered_json& tree, std::ostream& out) {
  YAML::Emitter e;
  Emit(e, tree);
  out << e.c_str() << "\n";
}

void WriteYamlReport(const Analysis& analysis, std::ostream& out) { WriteYaml(ReportTree(analysis), out); }

}  // namespace ocmb::io
