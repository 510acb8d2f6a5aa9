#include "ocmb/io/report/scan_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "common/number_text.hpp"
#include "io/report/workspace_fractions.hpp"
#include "ocmb/error.hpp"
#include "ocmb/kinematics/manipulability.hpp"
#include "ocmb/units.hpp"

namespace ocmb::io {

using nlohmann::ordered_json;

namespace {

// "sets of up to 3 faults", in words that fit K = 1 and K = 0.
std::string SetsOfUpTo(int K) {
  if (K == 0) return "the nominal set alone (K = 0)";
  if (K == 1) return "sets of 1 fault";
  return "sets of up to " + std::to_string(K) + " faults";
}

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

}  // namespace

ordered_json FaultScanTree(const FaultScan& s) {
  ordered_json t;
  if (s.partial) t["partial"] = true;  // interrupted (docs/scan.md); absent when complete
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
  for (const SizeResult& z : s.by_size) {
    ordered_json size = {{"k", z.k}, {"sets", z.sets}, {"tolerated", z.tolerated},
                         {"indeterminate", z.indeterminate}, {"failing", z.failing},
                         {"skipped", z.skipped}, {"ill_conditioned", z.ill_conditioned},
                         {"worst_manipulability_ratio", z.worst.found() ? Ratio(z.worst.value) : ordered_json(nullptr)},
                         {"worst_set", Names(z.worst.set, s.universe)},
                         {"worst_index", z.worst.index},
                         {"worst_tolerated_manipulability_ratio",
                          z.worst_tolerated.found() ? Ratio(z.worst_tolerated.value) : ordered_json(nullptr)},
                         {"worst_tolerated_set", Names(z.worst_tolerated.set, s.universe)},
                         {"worst_tolerated_index", z.worst_tolerated.index}};
    if (!z.complete) size["complete"] = false;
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

ordered_json KindsTree(const ScanOptions& o) {
  ordered_json kinds = ordered_json::array();
  if (o.stuck) kinds.push_back("stuck");
  if (o.torque) kinds.push_back("torque");
  if (o.lost) kinds.push_back("lost");
  return kinds;
}

ordered_json ScanOptionsTree(const ScanOptions& o) {
  return {{"max_faults", o.max_faults}, {"kinds", KindsTree(o)}, {"granularity", ToString(o.granularity)},
          {"only", o.only}, {"method", ToString(o.analysis.method)}, {"rank_tol", o.analysis.rank_tol}};
}

namespace {

std::string JoinItems(const ordered_json& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n.get<std::string>();
  return out;
}

}  // namespace

// "fault kinds stuck, torque (axis), only *-actuator; every set of 1 to K = 5 faults"
std::string DescribeScan(const ordered_json& report) {
  const ordered_json options = report.value("options", ordered_json::object());
  std::string s = "fault kinds " + (options.contains("kinds") ? JoinItems(options["kinds"]) : "?");
  if (options.contains("granularity")) s += " (" + options["granularity"].get<std::string>() + ")";
  if (options.contains("only") && !options["only"].empty()) s += ", only " + JoinItems(options["only"]);
  const std::string K = options.contains("max_faults") ? std::to_string(options["max_faults"].get<int>())
                                                       : std::to_string(report["by_size"].size());
  return s + "; every set of 1 to K = " + K + " faults";
}

std::string DescribeScan(const ScanOptions& options) {
  return DescribeScan(ordered_json{{"options", ScanOptionsTree(options)}});
}

double ToFileAngle(const ReportUnits& units) { return 1 / RadiansPer(units.angle); }

double ToFile(int axis, const ReportUnits& units) { return axis < 3 ? ToFileAngle(units) : 1.0; }

double PoseCoordinate(const Pose& pose, int axis, const ReportUnits& units) {
  return axis < 3 ? RoundToReported(pose.rpy[axis] * ToFileAngle(units)) : pose.p_BP_B[axis - 3];
}

ordered_json PoseTree(const Pose& pose, const ReportUnits& units) {
  return {{"position", {PoseCoordinate(pose, 3, units), PoseCoordinate(pose, 4, units), PoseCoordinate(pose, 5, units)}},
          {"rpy", {PoseCoordinate(pose, 0, units), PoseCoordinate(pose, 1, units), PoseCoordinate(pose, 2, units)}}};
}

ordered_json ScanReportTree(const FaultScan& at_pose, const ScanOptions& o, const ReportUnits& units,
                            const std::vector<Pose>& poses, const std::vector<FaultScan>& per_pose) {
  ordered_json r;
  r["format"] = "ocmb-scan";
  r["version"] = 1;
  r["mechanism"] = at_pose.mechanism;
  r["units"] = {{"length", units.length}, {"angle", units.angle}, {"force", units.force}};
  r["options"] = ScanOptionsTree(o);
  if (o.shard_count > 1) r["shard"] = {{"index", o.shard_index}, {"count", o.shard_count}};
  r["universe"] = at_pose.universe;
  const ordered_json summary = FaultScanTree(at_pose);
  for (const auto& [key, value] : summary.items()) r[key] = value;
  if (!poses.empty()) {
    ordered_json list = ordered_json::array();
    for (size_t i = 0; i < poses.size(); ++i) {
      ordered_json p = PoseTree(poses[i], units);
      const ordered_json pose_summary = FaultScanTree(per_pose[i]);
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
  return PercentText(value.get<double>());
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

// docs/optimize.md: the whole ellipsoids per k, and r² against Cauchy–Binet.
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
      << "), " << SetsOfUpTo(o["max_faults"].get<int>()) << "\n";
  if (r.contains("shard")) out << "  shard " << r["shard"]["index"] << " of " << r["shard"]["count"] << "\n";
  if (r.contains("partial"))
    out << "  INTERRUPTED: partial results, the sets analysed before Ctrl-C (a size marked * is incomplete)\n";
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
    out << line << "(" << SetText(z["worst_set"]) << ")" << (z.contains("complete") ? " *" : "") << "\n";
  }
  if (r["by_size"].size() > 0 && r["by_size"][0].contains("r2")) RelativeManipulability(r, out);
  if (r.contains("capacity")) {
    const auto& c = r["capacity"];
    if (c["load"].get<bool>()) WorstUtilization(r, "load", "force", c["nominal_load_utilization"], out);
    if (c["rates"].get<bool>()) WorstUtilization(r, "rate", "velocity", c["nominal_rate_utilization"], out);
  }
  const bool partial = r.contains("partial");
  out << "\nFault-tolerance order: ";
  int complete_sizes = 0;
  for (const auto& z : r["by_size"]) complete_sizes += z.contains("complete") ? 0 : 1;
  if (partial && !r["fault_tolerance_order"].is_null() && r["fault_tolerance_order"] == complete_sizes)
    out << "at least " << complete_sizes << " (interrupted before every set of size " << complete_sizes + 1
        << " was analysed)\n";
  else if (r["fault_tolerance_order"].is_null()) out << "none (the nominal mechanism is not tolerated)\n";
  else if (r["fault_tolerance_order"] == 0) out << "0 (some single fault is not tolerated)\n";
  else out << r["fault_tolerance_order"] << " (every set of up to that many faults is tolerated)\n";
  const auto& minimal = r["minimal_failing_sets"];
  out << "Minimal failing sets (not tolerated or indeterminate): " << minimal.size()
      << (partial ? " so far (the sets not analysed may add more)" : "") << "\n";
  for (size_t i = 0; i < minimal.size() && i < 40; ++i) {
    if (minimal[i].empty()) out << "  {} (no fault: the nominal mechanism already fails, so every set fails)\n";
    else out << "  {" << SetText(minimal[i]) << "}\n";
  }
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
  auto number = [](double x) { return Significant(x, kReportedDigits); };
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

}  // namespace ocmb::io
