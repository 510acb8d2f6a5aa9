// Shards of one scan into the unsharded summary (include/ocmb/faults/scan_merge.hpp).
#include "ocmb/faults/scan_merge.hpp"

#include <algorithm>

#include "ocmb/error.hpp"

namespace ocmb {

namespace {

// The shards in index order; throws when one is missing, repeated or foreign.
std::vector<const FaultScan*> ByIndex(const std::vector<FaultScan>& shards) {
  if (shards.empty()) throw InputError("merge needs the reports of every shard");
  const FaultScan& first = shards[0];
  const int count = first.shard_count;
  std::vector<const FaultScan*> out(static_cast<size_t>(std::max(count, 0)), nullptr);
  for (const FaultScan& s : shards) {
    if (s.shard_count != count || s.mechanism != first.mechanism || s.universe != first.universe)
      throw InputError("the shards belong to different scans (mechanism, universe or shard count differ)");
    if (s.shard_index < 0 || s.shard_index >= count || out[static_cast<size_t>(s.shard_index)])
      throw InputError("shard " + std::to_string(s.shard_index) + " of " + std::to_string(count) +
                       " is given twice or is out of range");
    out[static_cast<size_t>(s.shard_index)] = &s;
  }
  for (int i = 0; i < count; ++i)
    if (!out[static_cast<size_t>(i)])
      throw InputError("shard " + std::to_string(i) + " of " + std::to_string(count) + " is missing");
  return out;
}

void Add(SizeResult& out, const SizeResult& in, bool load, bool rates) {
  out.sets += in.sets;
  out.tolerated += in.tolerated;
  out.indeterminate += in.indeterminate;
  out.failing += in.failing;
  out.skipped += in.skipped;
  out.ill_conditioned += in.ill_conditioned;
  out.worst.Merge(in.worst, false);
  out.worst_tolerated.Merge(in.worst_tolerated, false);
  if (load) out.worst_load.Merge(in.worst_load, true);
  if (rates) out.worst_rate.Merge(in.worst_rate, true);
  out.velocity_ratio.Add(in.velocity_ratio);
  out.force_ratio.Add(in.force_ratio);
  out.r2.Add(in.r2);
}

}  // namespace

FaultScan MergeShards(const std::vector<FaultScan>& shards) {
  const std::vector<const FaultScan*> parts = ByIndex(shards);
  FaultScan merged = *parts[0];
  merged.shard_index = 0;
  merged.shard_count = 1;
  for (size_t i = 1; i < parts.size(); ++i) {
    const FaultScan& s = *parts[i];
    if (s.by_size.size() != merged.by_size.size())
      throw InputError("the shards belong to different scans (their largest fault set sizes differ)");
    for (size_t z = 0; z < merged.by_size.size(); ++z) Add(merged.by_size[z], s.by_size[z], merged.load, merged.rates);
    merged.minimal_failing_sets.insert(merged.minimal_failing_sets.end(), s.minimal_failing_sets.begin(),
                                       s.minimal_failing_sets.end());
  }
  // Enumeration order: by size, then lexicographic in universe indices.
  std::sort(merged.minimal_failing_sets.begin(), merged.minimal_failing_sets.end(),
            [](const std::vector<int>& a, const std::vector<int>& b) {
              return a.size() != b.size() ? a.size() < b.size() : a < b;
            });
  merged.fault_tolerance_order = FaultToleranceOrder(merged.by_size, merged.nominal_tolerated);
  return merged;
}

}  // namespace ocmb
