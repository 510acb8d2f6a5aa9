#pragma once
/// Shards of one scan merged into the unsharded scan's summary (
/// docs/scan.md: --shard I/N and `ocmb merge`): counts and exact sums add, the worst
/// cases by the scan's own rule (Extreme::Merge), the minimal failing sets in
/// enumeration order, the order recomputed. Merged = unsharded, to the bit.
#include <vector>

#include "ocmb/faults/scan.hpp"

namespace ocmb {

/// The summaries of shards 0..N−1 of one scan (any order; the same mechanism,
/// universe and shard count) as the summary of the unsharded scan. Throws
/// InputError when a shard is missing or given twice, or they do not belong
/// together.
FaultScan MergeShards(const std::vector<FaultScan>& shards);

}  // namespace ocmb
