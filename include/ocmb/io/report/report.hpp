#pragma once
/// Report writers (docs/report-keys.md): one Analysis, three formats. JSON and YAML share
/// one key tree (schema `ocmb-report`, version 1); text is for people.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "ocmb/analysis/analysis.hpp"

namespace ocmb::io {

/// The report as an ordered key tree. Numbers are rounded to 12 significant
/// digits and values below 1e-13 in magnitude written as 0, so reports are
/// deterministic; an unbounded or undefined number is written as null.
nlohmann::ordered_json ReportTree(const Analysis& analysis);

void WriteJsonReport(const Analysis& analysis, std::ostream& out);
void WriteYamlReport(const Analysis& analysis, std::ostream& out);
void WriteTextReport(const Analysis& analysis, std::ostream& out);

/// The verdict's reasons in words, one sentence per reason code.
std::vector<std::string> VerdictReasons(const Analysis& analysis);
/// "TOLERATED", "NOT TOLERATED", "INDETERMINATE".
std::string VerdictHeadline(VerdictStatus status);

/// YAML rendering of any JSON tree (used by the YAML report).
void WriteYaml(const nlohmann::ordered_json& tree, std::ostream& out);

}  // namespace ocmb::io
