// `ocmb merge`: the JSON reports of a scan's shards read back as FaultScan
// (the inverse of FaultScanTree) and merged by the core's MergeShards, so the
// merged report is the unsharded one, byte for byte.
#include <cmath>
#include <limits>
#include <map>

#include "io/report/workspace_fractions.hpp"
#include "ocmb/error.hpp"
#include "ocmb/faults/scan_merge.hpp"
#include "ocmb/io/report/scan_report.hpp"
#include "ocmb/kinematics/manipulability.hpp"

namespace ocmb::io {

using nlohmann::ordered_json;

namespace {

// What reads a shard's summary: fault names back to universe indices.
class ShardReader {
 public:
  explicit ShardReader(const std::vector<std::string>& universe) {
    for (size_t i = 0; i < universe.size(); ++i) index_[universe[i]] = static_cast<int>(i);
  }

  std::vector<int> Set(const ordered_json& names) const {
    std::vector<int> out;
    for (const auto& f : names) {
      const auto it = index_.find(f.get<std::string>());
      if (it == index_.end()) throw InputError("a shard names the fault '" + f.get<std::string>() + "', not in its universe");
      out.push_back(it->second);
    }
    return out;
  }

  // A worst case: its value (null with a set: unbounded), set and index.
  Extreme Worst(const ordered_json& size, const std::string& value, const std::string& set,
                const std::string& index) const {
    Extreme e;
    if (!size.contains(set)) return e;
    e.set = Set(size[set]);
    e.index = size[index].get<std::uint64_t>();
    e.value = size[value].is_null() ? std::numeric_limits<double>::infinity() : size[value].get<double>();
    return e;
  }

  // The inverse of the writer's Stats (`count`: the size's analysed sets).
  static FigureStats Stats(const ordered_json& j, std::uint64_t count) {
    FigureStats f;
    f.count = count;
    if (count > 0) {
      f.min = j["min"].get<double>();
      f.max = j["max"].get<double>();
    }
    const std::string hex = j["exact_sum"].get<std::string>();
    if (!ExactSum::FromHex(hex, &f.sum)) throw InputError("a shard's exact_sum '" + hex + "' is not a hexadecimal sum");
    return f;
  }

  SizeResult Size(const ordered_json& z) const {
    SizeResult s;
    s.k = z["k"].get<int>();
    s.sets = z["sets"].get<std::uint64_t>();
    s.tolerated = z["tolerated"].get<std::uint64_t>();
    s.indeterminate = z["indeterminate"].get<std::uint64_t>();
    s.failing = z["failing"].get<std::uint64_t>();
    s.skipped = z["skipped"].get<std::uint64_t>();
    s.ill_conditioned = z["ill_conditioned"].get<std::uint64_t>();
    s.worst = Worst(z, "worst_manipulability_ratio", "worst_set", "worst_index");
    s.worst_tolerated =
        Worst(z, "worst_tolerated_manipulability_ratio", "worst_tolerated_set", "worst_tolerated_index");
    s.worst_load = Worst(z, "worst_load_utilization", "worst_load_set", "worst_load_index");
    s.worst_rate = Worst(z, "worst_rate_utilization", "worst_rate_set", "worst_rate_index");
    const std::uint64_t analysed = s.sets - s.skipped;
    s.velocity_ratio = Stats(z["velocity_ratio"], analysed);
    s.force_ratio = Stats(z["force_ratio"], analysed);
    s.r2 = Stats(z["r2"], analysed);
    return s;
  }

  // One pose's summary keys (FaultScanTree's), with the report's header.
  FaultScan Summary(const ordered_json& t, const ordered_json& report) const {
    FaultScan s;
    s.mechanism = report["mechanism"].get<std::string>();
    s.universe = report["universe"].get<std::vector<std::string>>();
    s.shard_index = report["shard"]["index"].get<int>();
    s.shard_count = report["shard"]["count"].get<int>();
    s.nominal_tolerated = t["nominal_tolerated"].get<bool>();
    s.fault_tolerance_order = t["fault_tolerance_order"].is_null() ? -1 : t["fault_tolerance_order"].get<int>();
    if (t.contains("capacity")) {
      const ordered_json& c = t["capacity"];
      s.load = c["load"].get<bool>();
      s.rates = c["rates"].get<bool>();
      auto utilization = [&](const char* key) {
        return c[key].is_null() ? std::numeric_limits<double>::infinity() : c[key].get<double>();
      };
      if (s.load) s.nominal_load_utilization = utilization("nominal_load_utilization");
      if (s.rates) s.nominal_rate_utilization = utilization("nominal_rate_utilization");
    }
    for (const auto& z : t["by_size"]) s.by_size.push_back(Size(z));
    for (const auto& set : t["minimal_failing_sets"]) s.minimal_failing_sets.push_back(Set(set));
    s.cauchy_binet_struts = CauchyBinetStruts(t);
    return s;
  }

 private:
  // The n behind r2.expected = C(n−k, 6)/C(n, 6) (0 when null): at k = 1 it is
  // (n − 6)/n, so n = 6/(1 − expected); checked against every k.
  static int CauchyBinetStruts(const ordered_json& t) {
    const ordered_json& sizes = t["by_size"];
    if (sizes.empty() || sizes[0]["r2"]["expected"].is_null()) return 0;
    const double e1 = sizes[0]["r2"]["expected"].get<double>();
    const int n = static_cast<int>(std::lround(6 / (1 - e1)));
    for (const auto& z : sizes) {
      const double expected = z["r2"]["expected"].get<double>();
      if (!(std::abs(RoundToReported(ExpectedMeanR2(n, z["k"].get<int>())) - expected) <= 1e-12 * (1 + expected)))
        throw InputError("a shard's r2.expected is not C(n-k,6)/C(n,6) of one n");
    }
    return n;
  }

  std::map<std::string, int> index_;
};

// Copies the summary keys of `summary` into `out`.
void SetSummary(ordered_json& out, const FaultScan& summary) {
  const ordered_json tree = FaultScanTree(summary);
  for (const auto& [key, value] : tree.items()) out[key] = value;
}

}  // namespace

ordered_json MergeScanReports(const std::vector<ordered_json>& shards, const std::vector<std::string>& names) {
  if (shards.empty()) throw InputError("merge needs the reports of every shard");
  for (size_t i = 0; i < shards.size(); ++i) {
    const ordered_json& s = shards[i];
    if (!s.is_object() || s.value("format", "") != "ocmb-scan" || !s.contains("shard"))
      throw InputError("'" + names[i] + "' is not a shard of an ocmb scan (run ocmb scan … --shard I/N --format json)");
    bool partial = s.contains("partial");
    if (s.contains("workspace"))
      for (const auto& p : s["workspace"]["poses"]) partial = partial || p.contains("partial");
    if (partial)
      throw InputError("'" + names[i] + "' is a partial shard (its scan was interrupted): run that shard again");
    if (s["shard"]["count"] != shards[0]["shard"]["count"] || s["options"] != shards[0]["options"] ||
        s["universe"] != shards[0]["universe"] || s["mechanism"] != shards[0]["mechanism"] ||
        s.contains("workspace") != shards[0].contains("workspace") ||
        (s.contains("workspace") && s["workspace"]["poses"].size() != shards[0]["workspace"]["poses"].size()))
      throw InputError("'" + names[i] + "' belongs to another scan than '" + names[0] +
                       "' (mechanism, options, universe, poses or shard count differ)");
  }
  const ShardReader read(shards[0]["universe"].get<std::vector<std::string>>());
  std::vector<FaultScan> at_pose;
  for (const ordered_json& s : shards) at_pose.push_back(read.Summary(s, s));
  const FaultScan merged_at_pose = MergeShards(at_pose);
  // The unsharded report: shard 0's header (the shards share it) with the merged summaries.
  const ordered_json* first = &shards[0];
  for (const ordered_json& s : shards)
    if (s["shard"]["index"] == 0) first = &s;
  ordered_json merged = *first;
  merged.erase("shard");
  SetSummary(merged, merged_at_pose);
  if (merged.contains("workspace")) {
    ordered_json& poses = merged["workspace"]["poses"];
    for (size_t p = 0; p < poses.size(); ++p) {
      std::vector<FaultScan> parts;
      for (const ordered_json& s : shards) parts.push_back(read.Summary(s["workspace"]["poses"][p], s));
      SetSummary(poses[p], MergeShards(parts));
    }
    AddWorkspaceFractions(merged);
  }
  return merged;
}

}  // namespace ocmb::io
