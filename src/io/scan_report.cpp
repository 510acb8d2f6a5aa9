#include "ocmb/io/scan_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "number_text.hpp"
#include "ocmb/error.hpp"
#include "ocmb/kinematics/manipulability.hpp"
#include "ocmb/units.hpp"

namespace ocmb::io {

using nlohmann::ordered_json;

namespace {

ordered_json Ratio(double x) { return std::isfinite(x) ? ordered_json(RoundToReported(x)) : ordered_json(nullptr); }

ordered_json Names(const std::vector<int>& set, const std::vector<std::string>& universe) {
  ordered_json out = ordered_json::array();
  for (int i : set) out.push_back(universe[i]);
  return out;
}

ordered_json Order(int order) { return order < 0 ? ordered_json(nullptr) : ordered_json(order); }

// The largest utilization of a size and its set (null: unbounded, or none analysed).
void AddExtreme(ordered_json& out, const std::string& name, const Extreme& e, const std::vector<std::string>& universe) {
  out["worst_" + name + "_utilization"] = e.found() ? Ratio(e.value) : ordered_json(nullptr);
  out["worst_" + name + "_set"] = Names(e.set, universe);
  out["worst_" + name + "_index"] = e.index;
}

// max / min of the reported extremes (so that merged shards give the same); +inf when min is 0.
double Spread(const FigureStats& f) {
  const double lo = RoundToReported(f.min), hi = RoundToReported(f.max);
  return lo > 0 ? hi / lo : std::numeric_limits<double>::infinity();
}

// {min, mean, max, exact_sum} of a size's figure; the first three null when no set was analysed.
ordered_json Stats(const FigureStats& f) {
  const bool any = f.count > 0;
  return {{"min", any ? Ratio(f.min) : ordered_json(nullptr)},
          {"mean", any ? Ratio(f.Mean()) : ordered_json(nullptr)},
          {"max", any ? Ratio(f.max) : ordered_json(nullptr)},
          {"exact_sum", f.sum.ToHex()}};
}

// r² = force_ratio²: Stats with the spread and `expected`, the mean that Cauchy–Binet
// gives a lost- or free-strut universe of an n-strut platform (else null).
ordered_json R2Stats(const FigureStats& f, const ordered_json& expected) {
  ordered_json out = Stats(f);
  out["spread"] = f.count > 0 ? Ratio(Spread(f)) : ordered_json(nullptr);
  out["expected"] = expected;
  return out;
}

// The inverse of Stats for a shard's report (`count`: its analysed sets).
FigureStats StatsOf(const ordered_json& j, std::uint64_t count) {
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

}  // namespace

ordered_json ScanSummaryTree(const ScanSummary& s) {
  ordered_json t;
  t["nominal_tolerated"] = s.nominal_tolerated;
  t["fault_tolerance_order"] = Order(s.fault_tolerance_order);
  if (s.load || s.rates) {
    ordered_json c;
    c["load"] = s.load;
    c["rates"] = s.rates;
    if (s.load) c["nominal_load_utilization"] = Ratio(s.nominal_load_utilization);
    if (s.rates) c["nominal_rate_utilization"] = Ratio(s.nominal_rate_utilization);
    t["capacity"] = c;
  }
  ordered_json sizes = ordered_json::array();
  for (const SizeSummary& z : s.by_size) {
    ordered_json size = {{"k", z.k}, {"sets", z.sets}, {"tolerated", z.tolerated},
                         {"indeterminate", z.indeterminate}, {"failing", z.failing},
                         {"skipped", z.skipped}, {"ill_conditioned", z.ill_conditioned},
                         {"worst_manipulability_ratio", z.worst_set.empty() ? ordered_json(nullptr)
                                                                            : Ratio(z.worst_manipulability_ratio)},
                         {"worst_set", Names(z.worst_set, s.universe)},
                         {"worst_index", z.worst_index},
                         {"worst_tolerated_manipulability_ratio",
                          z.worst_tolerated.found() ? Ratio(z.worst_tolerated.value) : ordered_json(nullptr)},
                         {"worst_tolerated_set", Names(z.worst_tolerated.set, s.universe)},
                         {"worst_tolerated_index", z.worst_tolerated.index}};
    if (s.load) AddExtreme(size, "load", z.worst_load, s.universe);
    if (s.rates) AddExtreme(size, "rate", z.worst_rate, s.universe);
    size["velocity_ratio"] = Stats(z.velocity_ratio);
    size["force_ratio"] = Stats(z.force_ratio);
    size["r2"] = R2Stats(z.r2, s.cauchy_binet_struts > 0 ? Ratio(ExpectedMeanR2(s.cauchy_binet_struts, z.k))
                                                         : ordered_json(nullptr));
    sizes.push_back(size);
  }
  t["by_size"] = sizes;
  ordered_json minimal = ordered_json::array();
  for (const auto& set : s.minimal_failing_sets) minimal.push_back(Names(set, s.universe));
  t["minimal_failing_sets"] = minimal;
  return t;
}

namespace {

// Failure-tolerant workspace: the fraction of poses whose order reaches k.
void AddWorkspaceFractions(ordered_json& r) {
  if (!r.contains("workspace")) return;
  ordered_json& w = r["workspace"];
  const int K = r["options"]["max_faults"].get<int>();
  ordered_json fractions = ordered_json::array();
  const double n = static_cast<double>(w["poses"].size());
  for (int k = 0; k <= K; ++k) {
    int count = 0;
    for (const auto& p : w["poses"])
      if (!p["fault_tolerance_order"].is_null() && p["fault_tolerance_order"].get<int>() >= k) ++count;
    fractions.push_back({{"k", k}, {"fraction", Ratio(n > 0 ? count / n : 0)}});
  }
  w["failure_tolerant_fraction"] = fractions;
}

}  // namespace

ordered_json ScanOptionsTree(const ScanOptions& o) {
  ordered_json kinds = ordered_json::array();
  if (o.stuck) kinds.push_back("stuck");
  if (o.torque) kinds.push_back("torque");
  if (o.lost) kinds.push_back("lost");
  return {{"max_faults", o.max_faults}, {"kinds", kinds},
          {"granularity", o.granularity == Granularity::kJoint ? "joint" : "axis"},
          {"only", o.only}, {"method", ToString(o.analysis.method)}, {"rank_tol", o.analysis.rank_tol}};
}

double ToFileAngle(const ReportUnits& units) { return 1 / RadiansPer(units.angle); }

ordered_json PoseTree(const Pose& pose, const ReportUnits& units) {
  const double to_file_angle = ToFileAngle(units);
  return {{"position", {pose.p_BP_B.x(), pose.p_BP_B.y(), pose.p_BP_B.z()}},
          {"rpy", {RoundToReported(pose.rpy.x() * to_file_angle), RoundToReported(pose.rpy.y() * to_file_angle),
                   RoundToReported(pose.rpy.z() * to_file_angle)}}};
}

ordered_json ScanReportTree(const ScanSummary& at_pose, const ScanOptions& o, const ReportUnits& units,
                            const std::vector<Pose>& poses, const std::vector<ScanSummary>& per_pose) {
  ordered_json r;
  r["format"] = "ocmb-scan";
  r["version"] = 1;
  r["mechanism"] = at_pose.mechanism;
  r["units"] = {{"length", units.length}, {"angle", units.angle}, {"force", units.force}};
  r["options"] = ScanOptionsTree(o);
  if (o.shard_count > 1) r["shard"] = {{"index", o.shard_index}, {"count", o.shard_count}};
  r["universe"] = at_pose.universe;
  const ordered_json summary = ScanSummaryTree(at_pose);
  for (const auto& [key, value] : summary.items()) r[key] = value;
  if (!poses.empty()) {
    ordered_json list = ordered_json::array();
    for (size_t i = 0; i < poses.size(); ++i) {
      ordered_json p = PoseTree(poses[i], units);
      const ordered_json pose_summary = ScanSummaryTree(per_pose[i]);
      for (const auto& [key, value] : pose_summary.items()) p[key] = value;
      list.push_back(p);
    }
    r["workspace"] = {{"poses", list}};
    AddWorkspaceFractions(r);
  }
  return r;
}

namespace {

std::string SetText(const ordered_json& set) {
  std::string out;
  for (const auto& f : set) out += (out.empty() ? "" : ", ") + f.get<std::string>();
  return out;
}

// A utilization in words: "38.2 %", "unbounded" (null with a set), "-" (none).
std::string UtilizationText(const ordered_json& value, bool has_set) {
  if (value.is_null()) return has_set ? "unbounded" : "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.3g %%", 100 * value.get<double>());
  return b;
}

void WorstUtilization(const ordered_json& r, const std::string& name, const std::string& limits,
                      const ordered_json& nominal, std::ostream& out) {
  out << "\nWorst " << name << " utilization per k (of the " << limits << " limits; nominal "
      << UtilizationText(nominal, true) << "; above 100 % fails):\n";
  for (const auto& z : r["by_size"]) {
    const ordered_json& set = z["worst_" + name + "_set"];
    out << "  " << z["k"] << "  " << UtilizationText(z["worst_" + name + "_utilization"], !set.empty());
    if (!set.empty()) out << " (" << SetText(set) << ")";
    out << "\n";
  }
}

// A figure of the tables: "-" when null (none analysed, or no expectation), "inf" for an unbounded spread.
std::string FigureText(const ordered_json& x, bool unbounded = false) {
  return x.is_null() ? (unbounded ? "inf" : "-") : Significant(x.get<double>(), 4);
}

// README "Designing for fault tolerance": the whole ellipsoids per k, and r² against Cauchy–Binet.
void RelativeManipulability(const ordered_json& r, std::ostream& out) {
  out << "\n  Whole ellipsoids over nominal, per k (unstable sets and lost DOF count 0; r2 = force ratio squared):\n"
         "  k  velocity min / mean / max      force min / mean / max         r2 mean   expected     spread\n";
  for (const auto& z : r["by_size"]) {
    auto triple = [](const ordered_json& f) {
      return FigureText(f["min"]) + " / " + FigureText(f["mean"]) + " / " + FigureText(f["max"]);
    };
    const ordered_json& r2 = z["r2"];
    char line[200];
    const bool unbounded = !r2["max"].is_null() && r2["max"].get<double>() > 0;  // some r2 > 0, the least 0
    std::snprintf(line, sizeof line, "  %d  %-30s %-30s %8s %10s %10s\n", z["k"].get<int>(),
                  triple(z["velocity_ratio"]).c_str(), triple(z["force_ratio"]).c_str(), FigureText(r2["mean"]).c_str(),
                  FigureText(r2["expected"]).c_str(), FigureText(r2["spread"], unbounded).c_str());
    out << line;
  }
}

}  // namespace

void WriteScanText(const ordered_json& r, std::ostream& out) {
  out << "ocmb scan: " << r["mechanism"].get<std::string>() << "\n";
  const auto& o = r["options"];
  out << "  " << r["universe"].size() << " single faults (kinds " << o["kinds"].dump() << ", granularity "
      << o["granularity"].get<std::string>() << (o["only"].empty() ? "" : ", only " + o["only"].dump())
      << "), sets of up to " << o["max_faults"] << " faults\n";
  if (r.contains("shard")) out << "  shard " << r["shard"]["index"] << " of " << r["shard"]["count"] << "\n";
  out << "\n  k        sets   tolerated  indeterminate     failing     skipped  worst manipulability (set)\n";
  for (const auto& z : r["by_size"]) {
    char line[160];
    const std::string worst = z["worst_manipulability_ratio"].is_null()
                                  ? "-"
                                  : Significant(z["worst_manipulability_ratio"].get<double>(), 4);
    std::snprintf(line, sizeof line, "  %d %11llu %11llu %14llu %11llu %11llu  %s ", z["k"].get<int>(),
                  z["sets"].get<unsigned long long>(), z["tolerated"].get<unsigned long long>(),
                  z["indeterminate"].get<unsigned long long>(), z["failing"].get<unsigned long long>(),
                  z["skipped"].get<unsigned long long>(), worst.c_str());
    out << line << "(" << SetText(z["worst_set"]) << ")\n";
  }
  if (r["by_size"].size() > 0 && r["by_size"][0].contains("r2")) RelativeManipulability(r, out);
  if (r.contains("capacity")) {
    const auto& c = r["capacity"];
    if (c["load"].get<bool>()) WorstUtilization(r, "load", "force", c["nominal_load_utilization"], out);
    if (c["rates"].get<bool>()) WorstUtilization(r, "rate", "velocity", c["nominal_rate_utilization"], out);
  }
  out << "\nFault-tolerance order: ";
  if (r["fault_tolerance_order"].is_null()) out << "none (the nominal mechanism is not tolerated)\n";
  else if (r["fault_tolerance_order"] == 0) out << "0 (some single fault is not tolerated)\n";
  else out << r["fault_tolerance_order"] << " (every set of up to that many faults is tolerated)\n";
  const auto& minimal = r["minimal_failing_sets"];
  out << "Minimal failing sets (not tolerated or indeterminate): " << minimal.size() << "\n";
  for (size_t i = 0; i < minimal.size() && i < 40; ++i) out << "  {" << SetText(minimal[i]) << "}\n";
  if (minimal.size() > 40) out << "  … " << minimal.size() - 40 << " more (see --format json)\n";
  if (r.contains("workspace")) {
    const size_t poses = r["workspace"]["poses"].size();
    out << "\nWorkspace: " << poses << (poses == 1 ? " pose" : " poses") << "; failure-tolerant fraction:";
    for (const auto& f : r["workspace"]["failure_tolerant_fraction"])
      out << "  k=" << f["k"] << ": " << f["fraction"];
    out << "\n";
  }
}

void WriteScanCsv(const ordered_json& r, std::ostream& out) {
  const bool load = r.contains("capacity") && r["capacity"]["load"].get<bool>();
  const bool rates = r.contains("capacity") && r["capacity"]["rates"].get<bool>();
  const bool figures = !r["by_size"].empty() && r["by_size"][0].contains("r2");  // older reports lack them
  auto words = [](const ordered_json& set) {
    std::string s;
    for (const auto& f : set) s += (s.empty() ? "" : " ") + f.get<std::string>();
    return s;
  };
  auto number = [](const ordered_json& x, bool unbounded) { return x.is_null() ? (unbounded ? "inf" : "") : x.dump(); };
  out << "k,sets,tolerated,indeterminate,failing,skipped,ill_conditioned,worst_manipulability_ratio,worst_set"
      << (load ? ",worst_load_utilization,worst_load_set" : "") << (rates ? ",worst_rate_utilization,worst_rate_set" : "")
      << (figures ? ",velocity_ratio_min,velocity_ratio_mean,velocity_ratio_max,force_ratio_min,force_ratio_mean,"
                    "force_ratio_max,r2_min,r2_mean,r2_max,r2_spread,r2_expected"
                  : "")
      << "\n";
  for (const auto& z : r["by_size"]) {
    out << z["k"] << "," << z["sets"] << "," << z["tolerated"] << "," << z["indeterminate"] << "," << z["failing"]
        << "," << z["skipped"] << "," << z["ill_conditioned"] << "," << number(z["worst_manipulability_ratio"], false)
        << "," << words(z["worst_set"]);
    for (const char* name : {"load", "rate"}) {
      if (!(std::string(name) == "load" ? load : rates)) continue;
      const ordered_json& set = z["worst_" + std::string(name) + "_set"];
      out << "," << number(z["worst_" + std::string(name) + "_utilization"], !set.empty()) << "," << words(set);
    }
    if (figures) {
      for (const char* name : {"velocity_ratio", "force_ratio"})
        for (const char* key : {"min", "mean", "max"}) out << "," << number(z[name][key], false);
      for (const char* key : {"min", "mean", "max"}) out << "," << number(z["r2"][key], false);
      out << "," << number(z["r2"]["spread"], !z["r2"]["mean"].is_null()) << "," << number(z["r2"]["expected"], false);
    }
    out << "\n";
  }
}

void WriteRowHeader(std::ostream& out) {
  out << "index,k,faults,skipped,stable,dof,redundant_constraints,task_rank,manipulability_ratio,tolerated,"
         "ill_conditioned,status,load_utilization,rate_utilization,velocity_ratio,force_ratio,r2\n";
}

void WriteRow(const SetResult& row, const std::vector<std::string>& universe, bool load, bool rates,
              std::ostream& out) {
  std::string set;
  for (int i : row.faults) set += (set.empty() ? "" : " ") + universe[i];
  out << row.index << "," << row.faults.size() << "," << set << "," << (row.skipped ? 1 : 0) << ",";
  if (row.skipped) {
    out << ",,,,,,,,,,,,\n";
    return;
  }
  auto number = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.12g", x);
    return std::string(b);
  };
  out << (row.stable ? 1 : 0) << "," << row.dof << "," << row.redundant_constraints << "," << row.task_rank << ","
      << number(row.manipulability_ratio) << "," << (row.tolerated() ? 1 : 0) << "," << (row.ill_conditioned ? 1 : 0)
      << "," << ToString(row.status) << "," << (load ? number(row.load_utilization) : "") << ","
      << (rates ? number(row.rate_utilization) : "") << "," << number(row.velocity_ratio) << ","
      << number(row.force_ratio) << "," << number(row.force_ratio * row.force_ratio) << "\n";
}

void WriteRowJson(const SetResult& row, const std::vector<std::string>& universe, bool load, bool rates,
                  std::ostream& out) {
  ordered_json j;
  j["index"] = row.index;
  j["k"] = row.faults.size();
  j["faults"] = Names(row.faults, universe);
  j["skipped"] = row.skipped;
  if (!row.skipped) {
    j["stable"] = row.stable;
    j["dof"] = row.dof;
    j["redundant_constraints"] = row.redundant_constraints;
    j["task_rank"] = row.task_rank;
    j["manipulability_ratio"] = Ratio(row.manipulability_ratio);
    j["tolerated"] = row.tolerated();
    j["ill_conditioned"] = row.ill_conditioned;
    j["status"] = ToString(row.status);
    if (load) j["load_utilization"] = Ratio(row.load_utilization);
    if (rates) j["rate_utilization"] = Ratio(row.rate_utilization);
    j["velocity_ratio"] = Ratio(row.velocity_ratio);
    j["force_ratio"] = Ratio(row.force_ratio);
    j["r2"] = Ratio(row.force_ratio * row.force_ratio);
  }
  out << j.dump() << "\n";
}

namespace {

// The larger of two shards' worst utilizations (null with a set: unbounded), ties to the first index.
void MergeLargest(ordered_json& out, const ordered_json& in, const std::string& name) {
  const std::string value = "worst_" + name + "_utilization", set = "worst_" + name + "_set",
                    index = "worst_" + name + "_index";
  if (in[set].empty()) return;
  auto of = [&](const ordered_json& j) {
    return j[value].is_null() ? std::numeric_limits<double>::infinity() : j[value].get<double>();
  };
  const bool better = out[set].empty() || of(in) > of(out) ||
                      (of(in) == of(out) && in[index].get<std::uint64_t>() < out[index].get<std::uint64_t>());
  if (!better) return;
  for (const std::string& key : {value, set, index}) out[key] = in[key];
}

// The smaller of two shards' worst ratios (ties: the earlier set), as the scan picks it;
// The keys: worst_manipulability_ratio, worst_set, worst_index, or the worst_tolerated_* ones.
void MergeSmallest(ordered_json& out, const ordered_json& in, const std::string& value, const std::string& set,
                   const std::string& index) {
  if (!in.contains(set) || in[set].empty()) return;
  const bool better = out[set].empty() || in[value].get<double>() < out[value].get<double>() ||
                      (in[value].get<double>() == out[value].get<double>() &&
                       in[index].get<std::uint64_t>() < out[index].get<std::uint64_t>());
  if (!better) return;
  for (const std::string& key : {value, set, index}) out[key] = in[key];
}

// Size z's whole-ellipsoid figures of every shard into `out` (sums exact, so the mean is the unsharded one).
void MergeFigures(const std::vector<const ordered_json*>& parts, size_t z, ordered_json& out) {
  auto analysed = [](const ordered_json& size) {
    return size["sets"].get<std::uint64_t>() - size["skipped"].get<std::uint64_t>();
  };
  for (const char* name : {"velocity_ratio", "force_ratio", "r2"}) {
    if (!out.contains(name)) continue;
    FigureStats all;
    for (const ordered_json* p : parts) {
      const ordered_json& in = (*p)["by_size"][z];
      all.Add(StatsOf(in[name], analysed(in)));
    }
    out[name] = std::string(name) == "r2" ? R2Stats(all, out[name]["expected"]) : Stats(all);
  }
}

// Merges one pose's summaries (the same keys in every shard).
ordered_json MergeSummaries(const std::vector<const ordered_json*>& parts, const std::vector<std::string>& universe) {
  ordered_json merged = *parts[0];
  std::map<std::string, int> index;
  for (size_t i = 0; i < universe.size(); ++i) index[universe[i]] = static_cast<int>(i);
  auto key = [&](const ordered_json& set) {
    std::vector<int> v;
    for (const auto& f : set) v.push_back(index.at(f.get<std::string>()));
    return std::pair<size_t, std::vector<int>>(v.size(), v);
  };
  std::vector<SizeSummary> sizes;
  std::vector<std::pair<std::pair<size_t, std::vector<int>>, ordered_json>> minimal;
  for (size_t z = 0; z < merged["by_size"].size(); ++z) {
    ordered_json& out = merged["by_size"][z];
    SizeSummary s;
    s.k = out["k"].get<int>();
    for (size_t i = 1; i < parts.size(); ++i) {  // into the first shard's figures
      const ordered_json& in = (*parts[i])["by_size"][z];
      for (const char* field : {"sets", "tolerated", "indeterminate", "failing", "skipped", "ill_conditioned"})
        out[field] = out[field].get<std::uint64_t>() + in[field].get<std::uint64_t>();
      for (const char* name : {"load", "rate"})
        if (in.contains("worst_" + std::string(name) + "_set")) MergeLargest(out, in, name);
      MergeSmallest(out, in, "worst_manipulability_ratio", "worst_set", "worst_index");
      MergeSmallest(out, in, "worst_tolerated_manipulability_ratio", "worst_tolerated_set", "worst_tolerated_index");
    }
    MergeFigures(parts, z, out);
    s.failing = out["failing"].get<std::uint64_t>();
    s.indeterminate = out["indeterminate"].get<std::uint64_t>();
    sizes.push_back(s);
  }
  for (const ordered_json* p : parts)
    for (const auto& set : (*p)["minimal_failing_sets"]) minimal.emplace_back(key(set), set);
  std::sort(minimal.begin(), minimal.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  merged["minimal_failing_sets"] = ordered_json::array();
  for (const auto& m : minimal) merged["minimal_failing_sets"].push_back(m.second);
  merged["fault_tolerance_order"] = Order(FaultToleranceOrder(sizes, merged["nominal_tolerated"].get<bool>()));
  return merged;
}

}  // namespace

ordered_json MergeScanReports(const std::vector<ordered_json>& shards, const std::vector<std::string>& names) {
  if (shards.empty()) throw InputError("merge needs the reports of every shard");
  for (size_t i = 0; i < shards.size(); ++i) {
    const ordered_json& s = shards[i];
    if (!s.is_object() || s.value("format", "") != "ocmb-scan" || !s.contains("shard"))
      throw InputError("'" + names[i] + "' is not a shard of an ocmb scan (run ocmb scan … --shard I/N --format json)");
  }
  const int count = shards[0]["shard"]["count"].get<int>();
  std::vector<const ordered_json*> by_index(count, nullptr);
  for (size_t i = 0; i < shards.size(); ++i) {
    const ordered_json& s = shards[i];
    if (s["shard"]["count"] != count || s["options"] != shards[0]["options"] || s["universe"] != shards[0]["universe"] ||
        s["mechanism"] != shards[0]["mechanism"])
      throw InputError("'" + names[i] + "' belongs to another scan than '" + names[0] +
                       "' (mechanism, options, universe or shard count differ)");
    const int index = s["shard"]["index"].get<int>();
    if (index < 0 || index >= count || by_index[index])
      throw InputError("'" + names[i] + "': shard " + std::to_string(index) + " of " + std::to_string(count) +
                       " is given twice or is out of range");
    by_index[index] = &s;
  }
  for (int i = 0; i < count; ++i)
    if (!by_index[i]) throw InputError("shard " + std::to_string(i) + " of " + std::to_string(count) + " is missing");

  const std::vector<std::string> universe = shards[0]["universe"].get<std::vector<std::string>>();
  ordered_json merged = *by_index[0];
  merged.erase("shard");
  const ordered_json top = MergeSummaries(by_index, universe);
  for (const char* key : {"fault_tolerance_order", "by_size", "minimal_failing_sets"}) merged[key] = top[key];
  if (merged.contains("workspace")) {
    ordered_json& poses = merged["workspace"]["poses"];
    for (size_t p = 0; p < poses.size(); ++p) {
      std::vector<const ordered_json*> parts;
      for (const ordered_json* s : by_index) parts.push_back(&(*s)["workspace"]["poses"][p]);
      const ordered_json one = MergeSummaries(parts, universe);
      for (const char* key : {"fault_tolerance_order", "by_size", "minimal_failing_sets"}) poses[p][key] = one[key];
    }
    AddWorkspaceFractions(merged);
  }
  return merged;
}

}  // namespace ocmb::io
