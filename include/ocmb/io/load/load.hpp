#pragma once
/// Mechanism files (docs/file-format.md): YAML or JSON, one schema. Every error is an
/// InputError with `file:line:column`, naming the key and the fix.
#include <string>
#include <utility>
#include <vector>

#include "ocmb/faults/reliability.hpp"
#include "ocmb/model/fault.hpp"
#include "ocmb/model/hexapod.hpp"
#include "ocmb/model/mechanism.hpp"

namespace ocmb::io {

struct LoadedMechanism {
  Mechanism mechanism;
  std::vector<std::pair<std::string, FaultSet>> scenarios;  ///< in file order
  std::vector<std::string> warnings;  ///< `file:line:column: warning: …`
  std::string angle_unit;             ///< as written in the file
  std::vector<int> task_in_file_order;  ///< task.required as written (Mechanism::task_required is sorted)
  bool is_hexapod = false;
  std::optional<HexapodSpec> hexapod_spec;  ///< to rebuild the platform at other poses
  Pose pose;                                ///< the analysed pose (hexapods)
  std::optional<FailureRates> reliability;  ///< docs/reliability.md, when the file gives it
};

/// Loads `path` ("-" reads standard input). JSON when the name ends in .json
/// or, on standard input, when the text starts with '{'. A model file (.sdf,
/// .xml) goes through the importer set by SetModelImporter.
LoadedMechanism LoadMechanismFile(const std::string& path);

/// A simulator's model file to ocmb YAML text (
/// docs/import.md), with notes for stderr; throws InputError.
using ModelImporter = std::string (*)(const std::string& path, std::vector<std::string>* notes);
/// The importer that LoadMechanismFile uses for .sdf and .xml files: the
/// executable links it in (library ocmb_import); the io library does not
/// depend on it. Without one, a model file is an InputError saying how to get it.
void SetModelImporter(ModelImporter importer);

/// Loads from text; `display_name` is what error messages call the file.
LoadedMechanism LoadMechanismText(const std::string& text, const std::string& display_name, bool json);

/// Poses for a workspace scan: a YAML/JSON list of {position, rpy} (or a
/// mapping with key `poses`), lengths in the mechanism's unit, angles in `angle_unit`.
std::vector<Pose> LoadPoses(const std::string& path, const std::string& angle_unit);

/// The scenario's fault set; throws InputError listing the valid scenarios.
const FaultSet& FindScenario(const LoadedMechanism& loaded, const std::string& name);

/// The one rule that assembles a fault set from what a user names (the command
/// line's --scenario and --fail, Python's scenarios= and faults=): the named
/// scenarios' faults, then the fault items' (each comma-separated,
/// docs/faults.md), duplicates dropped. An unknown scenario or fault, or a set that
/// contradicts itself, throws InputError at `where`; the message starts with
/// `scenario_option NAME: ` or `fault_option ITEM: ` when that is not empty.
FaultSet AssembleFaultSet(const LoadedMechanism& loaded, const std::vector<std::string>& scenarios,
                          const std::vector<std::string>& faults, const std::string& where,
                          const std::string& scenario_option = "", const std::string& fault_option = "");

}  // namespace ocmb::io
