#pragma once
/// Reliability reports (docs/reliability.md; schema `ocmb-reliability`, version 1):
/// JSON (and YAML from it), text, the FMEA table (CSV) and the Open-PSA Model
/// Exchange Format fault tree that SCRAM 0.16 reads.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "ocmb/faults/reliability.hpp"

namespace ocmb::io {

/// The report as a key tree (`max_faults` "all" when the options ask for every
/// state); a shard's (shard_count > 1) carries `shard`: its exact sums and model.
nlohmann::ordered_json ReliabilityReportTree(const Reliability& reliability, const ReliabilityOptions& options);

/// The JSON reports of shards 0..N−1 of one run combined into exactly the report
/// the unsharded run writes. Throws InputError when they do not belong together.
nlohmann::ordered_json MergeReliabilityReports(const std::vector<nlohmann::ordered_json>& shards,
                                               const std::vector<std::string>& names);

void WriteReliabilityText(const nlohmann::ordered_json& report, std::ostream& out);

/// The FMEA table: one row per component-mode with the single failure's effect
/// (Analyze of that one fault: verdict, DOF, task dimensions lost, utilizations).
void WriteReliabilityCsv(const Reliability& reliability, const Mechanism& mechanism, const Options& options,
                         std::ostream& out);


/// The name SCRAM accepts for a component-mode (`[^-.]+(-[^-.]+)*`): `strut4-top_stuck`.
std::string OpenPsaName(const ComponentMode& mode);

/// The fault tree: top event `mission_lost` = OR of the minimal failing sets
/// (AND of basic events), one basic event per component-mode with an
/// exponential rate and the system mission time (give it as --mission-time).
void WriteOpenPsa(const Reliability& reliability, std::ostream& out);

}  // namespace ocmb::io
