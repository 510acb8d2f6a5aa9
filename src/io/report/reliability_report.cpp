// Reliability reports (include/ocmb/io/report/reliability_report.hpp; docs/reliability.md).
#include "ocmb/io/report/reliability_report.hpp"

#include <cmath>
#include <cstdio>

#include "common/number_text.hpp"
#include "common/xml_escape.hpp"
#include "ocmb/analysis/analysis.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/report/scan_report.hpp"

namespace ocmb::io {

using nlohmann::ordered_json;

namespace {

// A probability with the reported digits: no snapping to zero (1e-20 is a value here).
ordered_json Probability(double x) {
  if (!std::isfinite(x)) return nullptr;
  return RoundedToReported(x);
}

// "1.23e-04": probabilities in the text, four significant digits.
std::string P(double x) { return Scientific(x, 3); }

// XML comments may not hold "--".
std::string CommentText(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '-' && !out.empty() && out.back() == '-' ? ' ' : c;
  return out;
}

std::string ModeName(const ComponentMode& m) { return m.component + ":" + ToString(m.mode); }

// Exact: the digits that give the same double back.
std::string Exact(double x) { return Significant(x, 17); }

ordered_json Hex(const std::vector<ExactSum>& sums) {
  ordered_json out = ordered_json::array();
  for (const ExactSum& s : sums) out.push_back(s.ToHex());
  return out;
}

// What `ocmb merge` needs of a shard (docs/reliability.md, shards): the model
// with exact rates and the exact sums; the figures beside it are the shard's own.
ordered_json ShardTree(const Reliability& r) {
  ordered_json modes = ordered_json::array();
  for (const ComponentMode& cm : r.modes)
    modes.push_back({{"name", cm.name}, {"component", cm.component}, {"component_index", cm.component_index},
                     {"mode", ToString(cm.mode)}, {"rate", Exact(cm.rate)}});
  ordered_json minimal = ordered_json::array();
  for (const MinimalFailingSet& m : r.sums.minimal) minimal.push_back({{"modes", m.modes}, {"status", ToString(m.status)}});
  const ReliabilitySums& s = r.sums;
  return {{"index", r.shard_index}, {"count", r.shard_count}, {"mission_time", Exact(r.mission_time)},
          {"k", r.max_faults}, {"time_steps", r.time_steps}, {"modes", modes},
          {"sums", {{"lost", s.lost.ToHex()}, {"per_k", Hex(s.per_k)}, {"with_mode", Hex(s.with_mode)},
                    {"without", Hex(s.without)}, {"curve", Hex(s.curve)}, {"states", s.states},
                    {"non_coherent_states", s.non_coherent_states}}},
          {"minimal", minimal}};
}

}  // namespace

ordered_json ReliabilityReportTree(const Reliability& r, const ReliabilityOptions& o) {
  ordered_json t;
  t["format"] = "ocmb-reliability";
  t["version"] = 1;
  t["mechanism"] = r.mechanism;
  t["options"] = {{"kinds", KindsTree(o.scan)}, {"only", o.scan.only}, {"method", ToString(o.scan.analysis.method)},
                  {"rank_tol", o.scan.analysis.rank_tol}};
  t["mission_time"] = Probability(r.mission_time);
  if (o.max_faults >= kAllFaults) t["max_faults"] = "all";
  else t["max_faults"] = r.max_faults;
  t["components"] = r.components;
  t["states"] = r.states;
  t["fault_sets"] = r.fault_sets;
  t["p_mission_lost"] = {{"lower", Probability(r.p_lower)}, {"upper", Probability(r.p_upper)}};
  t["reliability"] = {{"lower", Probability(1 - r.p_upper)}, {"upper", Probability(1 - r.p_lower)}};
  t["exact"] = r.exact();
  ordered_json per_k = ordered_json::array();
  for (size_t k = 0; k < r.per_k.size(); ++k) per_k.push_back({{"k", k}, {"probability", Probability(r.per_k[k])}});
  t["per_k"] = per_k;
  ordered_json sets = ordered_json::array();
  for (const MinimalFailingSet& s : r.minimal_failing_sets) {
    ordered_json faults = ordered_json::array();
    for (int i : s.modes) faults.push_back(r.modes[i].name);
    sets.push_back({{"faults", faults}, {"status", ToString(s.status)}, {"probability", Probability(s.probability)},
                    {"share", Probability(s.share)}});
  }
  t["minimal_failing_sets"] = sets;
  ordered_json importance = ordered_json::array();
  for (int i : ImportanceRanking(r)) {
    const ComponentMode& cm = r.modes[i];
    importance.push_back({{"component", cm.component}, {"mode", ToString(cm.mode)}, {"rate", Probability(cm.rate)},
                          {"probability", Probability(cm.probability)}, {"birnbaum", Probability(cm.birnbaum)},
                          {"fussell_vesely", Probability(cm.fussell_vesely)}, {"raw", Probability(cm.raw)},
                          {"rrw", cm.rrw ? Probability(*cm.rrw) : ordered_json(nullptr)}});
  }
  t["importance"] = importance;
  t["non_coherent_states"] = r.non_coherent_states;
  if (!r.curve.empty()) {
    ordered_json curve = ordered_json::array();
    for (const CurvePoint& c : r.curve)
      curve.push_back({{"time", Probability(c.time)}, {"lower", Probability(c.lower)}, {"upper", Probability(c.upper)}});
    t["curve"] = curve;
  }
  if (r.shard_count > 1) t["shard"] = ShardTree(r);
  return t;
}

void WriteReliabilityText(const ordered_json& t, std::ostream& out) {
  const double lower = t["p_mission_lost"]["lower"].get<double>(), upper = t["p_mission_lost"]["upper"].get<double>();
  out << "ocmb reliability: " << t["mechanism"].get<std::string>() << "\n";
  out << "  mission " << Significant(t["mission_time"].get<double>(), 6) << " h; " << t["components"].size()
      << " components, " << t["importance"].size() << " failure modes (kinds " << t["options"]["kinds"].dump()
      << (t["options"]["only"].empty() ? "" : ", only " + t["options"]["only"].dump()) << ")\n";
  out << "  states with up to K = " << (t["max_faults"].is_string() ? "all" : t["max_faults"].dump())
      << " failed components: " << t["states"] << " states, " << t["fault_sets"]
      << " distinct fault sets (each decided once)\n";
  if (t.contains("shard"))
    out << "  shard " << t["shard"]["index"] << " of " << t["shard"]["count"]
        << ": the figures below are this shard's part; 'ocmb merge' adds the shards' JSON\n";
  out << "\n";
  if (t["exact"].get<bool>()) {
    out << "p(mission lost) = " << P(lower) << " (exact)\n";
    out << "reliability     = " << Significant(1 - lower, 9) << "\n";
  } else {
    out << "p(mission lost) in [" << P(lower) << ", " << P(upper) << "] (lower: the failing states enumerated; upper: "
        << "plus every state with more than K failed components)\n";
    out << "reliability     in [" << Significant(1 - upper, 9) << ", " << Significant(1 - lower, 9) << "]\n";
  }
  out << "  per k:";
  for (const auto& k : t["per_k"]) out << "  " << k["k"] << ": " << P(k["probability"].get<double>());
  out << "\n";
  const auto& sets = t["minimal_failing_sets"];
  // The empty set fails: the design fails with no fault (docs/scan.md), whatever the rates.
  const bool nominal_fails = !sets.empty() && sets[0]["faults"].empty();
  if (nominal_fails)
    out << "\nThe nominal mechanism is not tolerated: the mission is lost with no fault at all "
           "('ocmb analyze' says why); no part's reliability changes that.\n";
  out << "\nMinimal failing sets: " << sets.size() << " (probability that exactly these faults occur, share of p)\n";
  size_t shown = 0;
  for (const auto& s : sets) {
    if (++shown > 10) {
      out << "  … " << sets.size() - 10 << " more (--format json lists them all)\n";
      break;
    }
    std::string names;
    for (const auto& f : s["faults"]) names += (names.empty() ? "" : " + ") + f.get<std::string>();
    if (names.empty()) names = "{} (no fault: the nominal mechanism already fails)";
    out << "  " << P(s["probability"].get<double>()) << "  " << Fixed(100 * s["share"].get<double>(), 2) << " %  "
        << names << (s["status"] == "indeterminate" ? " (indeterminate)" : "") << "\n";
  }
  out << "\nImportance (ranked by Fussell-Vesely; RAW = P(lost | it occurred) / p, RRW = p / P(lost | never fails)"
      << (t["exact"].get<bool>() ? "" : "; from the states enumerated, so approximate: exact with --max-faults all")
      << "):\n";
  char line[200];
  std::snprintf(line, sizeof line, "  %-28s %10s %10s %10s %10s %10s %10s\n", "component:mode", "rate/h", "P(by T)",
                "Birnbaum", "F-V", "RAW", "RRW");
  out << line;
  shown = 0;
  for (const auto& i : t["importance"]) {
    if (++shown > 15) {
      out << "  … " << t["importance"].size() - 15 << " more\n";
      break;
    }
    const std::string name = i["component"].get<std::string>() + ":" + i["mode"].get<std::string>();
    const std::string rrw = i["rrw"].is_null() ? "inf" : Significant(i["rrw"].get<double>(), 4);
    // Birnbaum is a difference of probabilities: its rounding reads as 0.
    std::snprintf(line, sizeof line, "  %-28s %10s %10s %10s %10s %10s %10s\n", name.c_str(),
                  P(i["rate"].get<double>()).c_str(), P(i["probability"].get<double>()).c_str(),
                  P(SnapToZero(i["birnbaum"].get<double>())).c_str(), Significant(i["fussell_vesely"].get<double>(), 4).c_str(),
                  Significant(i["raw"].get<double>(), 4).c_str(), rrw.c_str());
    out << line;
  }
  // The component whose failures matter most: the largest RRW (p / P(lost | it never fails)).
  auto rrw = [](const ordered_json& i) { return i["rrw"].is_null() ? HUGE_VAL : i["rrw"].get<double>(); };
  const ordered_json* first = nullptr;
  for (const auto& i : t["importance"])
    if (!first || rrw(i) > rrw(*first)) first = &i;
  if (first && lower > 0 && !nominal_fails) {
    const bool never = (*first)["rrw"].is_null();
    out << "\nImprove first: " << (*first)["component"].get<std::string>() << ": if it never failed, p would be "
        << (never ? std::string("0") : P(lower / (*first)["rrw"].get<double>())) << " instead of " << P(lower)
        << (never ? "" : " (RRW " + Significant((*first)["rrw"].get<double>(), 4) + ")") << "\n";
  }
  const auto non_coherent = t["non_coherent_states"].get<unsigned long long>();
  out << "\nNon-coherent states: " << non_coherent
      << (non_coherent == 0 ? " (the fault tree is coherent)\n" : " (tolerated states that contain a failing set)\n");
  if (t.contains("curve")) {
    out << "\nCurve p(t):\n  " << "time/h        lower        upper\n";
    for (const auto& c : t["curve"]) {
      std::snprintf(line, sizeof line, "  %-10s %12s %12s\n", Significant(c["time"].get<double>(), 6).c_str(),
                    P(c["lower"].get<double>()).c_str(), P(c["upper"].get<double>()).c_str());
      out << line;
    }
  }
}

void WriteReliabilityCsv(const Reliability& r, const Mechanism& m, const Options& options, std::ostream& out) {
  const Analysis nominal = Analyze(m, {}, options);
  out << "component,mode,rate_per_hour,probability,effect,dof,task_dimensions_lost,load_utilization,rate_utilization,"
         "birnbaum,fussell_vesely\n";
  auto csv_number = [](double x) { return std::isfinite(x) ? Significant(x, kReportedDigits) : std::string("inf"); };
  for (int i : ImportanceRanking(r)) {
    const ComponentMode& cm = r.modes[i];
    const Analysis a = Analyze(m, {cm.fault}, options);
    out << cm.component << "," << ToString(cm.mode) << "," << csv_number(cm.rate) << "," << csv_number(cm.probability)
        << "," << ToString(a.verdict.status) << "," << a.dof() << "," << nominal.task.rank.rank - a.task.rank.rank << ",";
    if (a.capacity && a.capacity->load) out << csv_number(a.capacity->load_utilization);
    out << ",";
    if (a.capacity && a.capacity->rates) out << csv_number(a.capacity->rate_utilization);
    out << "," << csv_number(cm.birnbaum) << "," << csv_number(cm.fussell_vesely) << "\n";
  }
}

std::string OpenPsaName(const ComponentMode& cm) {
  std::string name = cm.component + "_" + ToString(cm.mode), out;
  for (char c : name) {
    if (c == '.' || c == ':' || c == ' ') c = '_';
    if (c == '-' && (out.empty() || out.back() == '-')) continue;  // no leading or doubled '-'
    out += c;
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

void WriteOpenPsa(const Reliability& r, std::ostream& out) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- ocmb reliability (see the manual, docs/reliability.md): " << CommentText(r.mechanism) << "; the mission time is "
      << Significant(r.mission_time, 12) << " h: give it to SCRAM as its mission time -->\n"
      << "<opsa-mef>\n  <define-fault-tree name=\"ocmb\">\n";
  auto event = [&](int i) { return "<basic-event name=\"" + OpenPsaName(r.modes[i]) + "\"/>"; };
  auto set_formula = [&](const MinimalFailingSet& s) {
    if (s.modes.size() == 1) return event(s.modes[0]);
    std::string f = "<and>";
    for (int i : s.modes) f += event(i);
    return f + "</and>";
  };
  out << "    <define-gate name=\"mission_lost\">\n      <label>the mission is lost: OR of the "
      << r.minimal_failing_sets.size() << " minimal failing sets</label>\n      ";
  const auto& sets = r.minimal_failing_sets;
  if (sets.empty()) out << "<constant value=\"false\"/>";
  else if (sets.size() == 1) out << set_formula(sets[0]);  // <or> needs two arguments
  else {
    out << "<or>\n";
    for (const MinimalFailingSet& s : sets) out << "        " << set_formula(s) << "\n";
    out << "      </or>";
  }
  out << "\n    </define-gate>\n  </define-fault-tree>\n  <model-data>\n";
  for (size_t i = 0; i < r.modes.size(); ++i) {
    const ComponentMode& cm = r.modes[i];
    out << "    <define-basic-event name=\"" << OpenPsaName(cm) << "\">\n      <label>" << XmlEscape(ModeName(cm))
        << "</label>\n      <exponential><float value=\"" << Significant(cm.rate, 17)
        << "\"/><system-mission-time/></exponential>\n    </define-basic-event>\n";
  }
  out << "  </model-data>\n</opsa-mef>\n";
}

namespace {

std::vector<ExactSum> SumsOf(const ordered_json& hex, const std::string& name) {
  std::vector<ExactSum> out(hex.size());
  for (size_t i = 0; i < hex.size(); ++i)
    if (!hex[i].is_string() || !ExactSum::FromHex(hex[i].get<std::string>(), &out[i]))
      throw InputError(name + ": a shard's sum is not a hexadecimal exact sum");
  return out;
}

}  // namespace

namespace {

ordered_json MergeShards(const std::vector<ordered_json>& shards, const std::vector<std::string>& names) {
  for (size_t i = 0; i < shards.size(); ++i)
    if (!shards[i].is_object() || !shards[i].contains("shard") || shards[i].value("format", "") != "ocmb-reliability")
      throw InputError(names[i] + ": not a reliability shard (write it with 'ocmb reliability FILE --shard I/N --format json')");
  const ordered_json& first = shards.at(0);
  const int shard_count = first.at("shard").at("count").get<int>();
  if (shard_count < 1) throw InputError(names[0] + ": shard.count must be at least 1");
  const auto count = static_cast<size_t>(shard_count);
  if (shards.size() != count)
    throw InputError("merge: " + std::to_string(shards.size()) + " reliability shard(s) given of " + std::to_string(count) +
                     "; give all of them, 0/" + std::to_string(count) + " to " + std::to_string(count - 1) + "/" +
                     std::to_string(count));
  std::vector<bool> seen(count, false);
  Reliability r;
  r.mechanism = first.at("mechanism").get<std::string>();
  const ordered_json& shard = first.at("shard");
  r.mission_time = std::strtod(shard.at("mission_time").get<std::string>().c_str(), nullptr);
  r.max_faults = shard.at("k").get<int>();
  r.time_steps = shard.at("time_steps").get<int>();
  r.components = first.at("components").get<std::vector<std::string>>();
  r.fault_sets = first.at("fault_sets").get<std::uint64_t>();
  for (const auto& m : shard.at("modes")) {
    ComponentMode cm;
    cm.name = m.at("name").get<std::string>();
    cm.component = m.at("component").get<std::string>();
    cm.component_index = m.at("component_index").get<int>();
    StringToFaultKind(m.at("mode").get<std::string>(), &cm.mode);
    cm.rate = std::strtod(m.at("rate").get<std::string>().c_str(), nullptr);
    if (cm.component_index < 0 || cm.component_index >= static_cast<int>(shard.at("modes").size()) || !(cm.rate > 0))
      throw InputError(names[0] + ": a mode of the shard's model is not one a run writes");
    r.modes.push_back(cm);
  }
  for (size_t i = 0; i < shards.size(); ++i) {
    const ordered_json& t = shards[i];
    const std::string& name = names[i];
    const ordered_json& s = t.at("shard");
    for (const char* key : {"count", "mission_time", "k", "time_steps", "modes"})
      if (s.at(key) != shard.at(key))
        throw InputError(name + ": its shard." + key + " differs from " + names[0] + "'s: shards of one run only");
    for (const char* key : {"mechanism", "options", "max_faults", "components", "fault_sets"})
      if (t.at(key) != first.at(key))
        throw InputError(name + ": its " + std::string(key) + " differs from " + names[0] + "'s: shards of one run only");
    const auto index = static_cast<size_t>(s.at("index").get<int>());
    if (index >= count || seen[index])
      throw InputError(name + ": shard " + std::to_string(index) + "/" + std::to_string(count) + " is given twice or out of range");
    seen[index] = true;
    ReliabilitySums part;
    const ordered_json& sums = s.at("sums");
    std::vector<ExactSum> lost = SumsOf(ordered_json::array({sums.at("lost")}), name);
    part.lost = lost[0];
    part.per_k = SumsOf(sums.at("per_k"), name);
    part.with_mode = SumsOf(sums.at("with_mode"), name);
    part.without = SumsOf(sums.at("without"), name);
    part.curve = SumsOf(sums.at("curve"), name);
    part.states = sums.at("states").get<std::uint64_t>();
    part.non_coherent_states = sums.at("non_coherent_states").get<std::uint64_t>();
    for (const auto& m : s.at("minimal")) {
      MinimalFailingSet mfs;
      mfs.modes = m.at("modes").get<std::vector<int>>();
      for (int mode : mfs.modes)
        if (mode < 0 || mode >= static_cast<int>(r.modes.size()))
          throw InputError(name + ": a minimal failing set names mode " + std::to_string(mode) + ", which the model lacks");
      StringToVerdictStatus(m.at("status").get<std::string>(), &mfs.status);
      part.minimal.push_back(mfs);
    }
    r.sums.Add(part);
  }
  FinishReliability(r);
  ordered_json merged = ReliabilityReportTree(r, ReliabilityOptions{});
  merged["options"] = first.at("options");  // as the run wrote them
  merged["max_faults"] = first.at("max_faults");
  return merged;
}

}  // namespace

ordered_json MergeReliabilityReports(const std::vector<ordered_json>& shards, const std::vector<std::string>& names) {
  try {
    return MergeShards(shards, names);
  } catch (const nlohmann::json::exception& e) {  // a key missing or of the wrong type
    throw InputError("merge: a reliability shard is incomplete or edited (" + std::string(e.what()) +
                     "); use the JSON that 'ocmb reliability FILE --shard I/N --format json' wrote");
  }
}

}  // namespace ocmb::io
