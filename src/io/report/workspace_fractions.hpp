#pragma once
// What the scan report's writer and the shard merge share (internal to ocmb_io).
#include <nlohmann/json.hpp>

namespace ocmb::io {

/// Sets `workspace.failure_tolerant_fraction` of a scan report from its poses'
/// orders: per k = 0..K, the fraction of poses whose order reaches k.
void AddWorkspaceFractions(nlohmann::ordered_json& report);

}  // namespace ocmb::io
