#pragma once
/// Mechanism files (SPEC §3): YAML or JSON, one schema. Every error is an
/// InputError with `file:line:column`, naming the key and the fix.
#include <string>
#include <utility>
#include <vector>

#include "ocmb/fault.hpp"
#include "ocmb/mechanism.hpp"

namespace ocmb::io {

struct LoadedMechanism {
  Mechanism mechanism;
  std::vector<std::pair<std::string, FaultSet>> scenarios;  ///< in file order
  std::vector<std::string> warnings;  ///< `file:line:column: warning: …`
  std::string angle_unit;             ///< as written in the file
  bool is_hexapod = false;
};

/// Loads `path` ("-" reads standard input). JSON when the name ends in .json
/// or, on standard input, when the text starts with '{'.
LoadedMechanism LoadMechanismFile(const std::string& path);

/// Loads from text; `display_name` is what error messages call the file.
LoadedMechanism LoadMechanismText(const std::string& text, const std::string& display_name, bool json);

/// The scenario's fault set; throws InputError listing the valid scenarios.
const FaultSet& FindScenario(const LoadedMechanism& loaded, const std::string& name);

}  // namespace ocmb::io
