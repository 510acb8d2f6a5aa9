#include "ocmb/io/report/html_report.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <regex>

#include "common/number_text.hpp"
#include "common/xml_escape.hpp"
#include "ocmb/io/report/scan_report.hpp"

namespace ocmb::io {

using nlohmann::ordered_json;

namespace {

const char* const kStyle = R"(body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;margin:24px auto;max-width:1080px;color:#202020;line-height:1.4}
h1{font-size:22px;margin-bottom:4px}h2{font-size:17px;margin-top:28px;border-bottom:1px solid #ccc}
.sub{color:#555;margin-top:0}
.verdict{padding:12px 16px;border-radius:6px;border:2px solid;margin:16px 0}
.verdict h2{border:none;margin:0 0 6px 0;font-size:20px}
.tolerated{background:#e8f5e9;border-color:#1e8c3a}.not_tolerated{background:#fdecea;border-color:#c8281e}
.indeterminate{background:#fff4e0;border-color:#e08a00}
table{border-collapse:collapse;margin:8px 0}td,th{border:1px solid #ccc;padding:4px 10px;text-align:left}
th{background:#f2f2f2}td.n{text-align:right;font-variant-numeric:tabular-nums}
figure{margin:12px 0}figure svg{max-width:100%;height:auto;border:1px solid #e4e4e4}
figcaption{color:#555;font-size:13px}pre{background:#f7f7f7;padding:10px;overflow-x:auto;font-size:12px}
)";

std::string E(const std::string& text) { return XmlEscape(text); }

std::string Value(const ordered_json& v) {
  if (v.is_null()) return "—";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "no";
  if (v.is_number_float()) return Significant(v.get<double>(), 4);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + Value(x);
    return s.empty() ? "none" : s;
  }
  return v.dump();
}

// The SVG document without its XML declaration, every id (and reference to
// one) prefixed by `prefix`.
std::string Inline(const std::string& svg, const std::string& prefix) {
  std::string s = svg;
  if (s.rfind("<?xml", 0) == 0) s.erase(0, s.find("?>") + 2);
  s = std::regex_replace(s, std::regex("id=\""), "id=\"" + prefix + "-");
  s = std::regex_replace(s, std::regex("url\\(#"), "url(#" + prefix + "-");
  return s;
}

void Figure(std::ostream& out, const std::string& svg, const std::string& prefix, const std::string& caption) {
  out << "<figure>" << Inline(svg, prefix) << "<figcaption>" << E(caption) << "</figcaption></figure>\n";
}

void Row(std::ostream& out, const std::string& name, const std::string& value) {
  out << "<tr><th>" << E(name) << "</th><td>" << E(value) << "</td></tr>\n";
}

void FiguresTable(std::ostream& out, const ordered_json& a) {
  out << "<table>\n";
  Row(out, "faults", Value(a["faults"]));
  Row(out, "degrees of freedom", Value(a["dof"]) + " (nominal " + Value(a["nominal_dof"]) + ")");
  Row(out, "redundant constraints", Value(a["redundant_constraints"]));
  Row(out, "stable", Value(a["stable"]));
  const ordered_json& c = a["counts"];
  Row(out, "one-axis joints", Value(c["joints"]) + " (" + Value(c["active"]) + " active, " + Value(c["passive"]) +
                                  " passive), " + Value(c["constraints"]) + " constraint rows");
  const ordered_json& t = a["task"];
  if (t.value("given", false)) {
    Row(out, "task", Value(t["required"]) + ": rank " + Value(t["rank"]) + (t["available"].get<bool>() ? ", available" : ", not available"));
    if (t.contains("semi_axes_physical"))
      Row(out, "task semi-axes [" + t.value("physical_unit", std::string("1")) + "]",
          Value(t["semi_axes_physical"]) + " (nominal " + Value(t["nominal_semi_axes_physical"]) + ")");
    Row(out, "task manipulability ratio", Value(t["manipulability_ratio"]));
  }
  if (a.contains("hexapod") && a["hexapod"].contains("within_stroke"))
    Row(out, "struts within stroke", Value(a["hexapod"]["within_stroke"]));
  if (a.contains("capacity")) {
    // As the page's other figures: percentages of the limits, unbounded in words (null in the report).
    const ordered_json& cap = a["capacity"];
    const auto percent = [](const ordered_json& u) { return PercentText(u.is_null() ? std::numeric_limits<double>::infinity() : u.get<double>()); };
    if (cap.contains("load_utilization"))
      Row(out, "load utilization (of the force limits)",
          percent(cap["load_utilization"]) + " (nominal " + percent(cap["nominal_load_utilization"]) + "): " +
              (cap["load_holds"].get<bool>() ? "held" : "NOT held"));
    if (cap.contains("rate_utilization"))
      Row(out, "rate utilization (of the velocity limits)",
          percent(cap["rate_utilization"]) + " (nominal " + percent(cap["nominal_rate_utilization"]) + "): " +
              (cap["rates_reached"].get<bool>() ? "reached" : "NOT reached"));
  }
  Row(out, "ill-conditioned rank decision", Value(a["ill_conditioned"]));
  Row(out, "characteristic length L", Value(a["characteristic_length"]) + " " + a["units"]["length"].get<std::string>());
  out << "</table>\n";
}

void ScanTable(std::ostream& out, const ordered_json& s) {
  out << "<p>" << E(DescribeScan(s)) << ". Fault-tolerance order: <b>"
      << (s["fault_tolerance_order"].is_null() ? "none (nominal not tolerated)" : Value(s["fault_tolerance_order"]))
      << "</b>.</p>\n<table>\n<tr><th>k</th><th>sets</th><th>tolerated</th><th>indeterminate</th><th>failing</th>"
         "<th>skipped</th><th>worst manipulability</th></tr>\n";
  for (const auto& z : s["by_size"]) {
    out << "<tr>";
    for (const char* key : {"k", "sets", "tolerated", "indeterminate", "failing", "skipped", "worst_manipulability_ratio"})
      out << "<td class=\"n\">" << E(z.contains(key) ? Value(z[key]) : "—") << "</td>";
    out << "</tr>\n";
  }
  out << "</table>\n";
}

// docs/reliability.md: p with its bounds, the curve, the dominant minimal
// failing sets and the importance ranking (the first rows of each).
void ReliabilitySection(std::ostream& out, const HtmlReport& r) {
  const ordered_json& t = r.reliability;
  const double lower = t["p_mission_lost"]["lower"], upper = t["p_mission_lost"]["upper"];
  out << "<h2>Reliability</h2>\n<p>Probability that the mission is lost within " << E(Value(t["mission_time"]))
      << " h: <b>" << E(lower == upper ? Significant(lower, 4) + " (exact)"
                                       : "between " + Significant(lower, 4) + " and " + Significant(upper, 4))
      << "</b>, from the states with up to K = " << E(Value(t["max_faults"])) << " failed components ("
      << E(Value(t["states"])) << " states); non-coherent states: " << E(Value(t["non_coherent_states"]))
      << ".</p>\n";
  Figure(out, r.reliability_svg, "reliability", "R(t) with both bounds over the mission (ocmb reliability --plot).");
  out << "<table>\n<tr><th>minimal failing set</th><th>probability</th><th>share of p</th></tr>\n";
  size_t shown = 0;
  for (const auto& s : t["minimal_failing_sets"]) {
    if (++shown > 8) break;
    out << "<tr><td>" << E(Value(s["faults"])) << "</td><td class=\"n\">" << E(Value(s["probability"]))
        << "</td><td class=\"n\">" << E(Fixed(100 * s["share"].get<double>(), 2) + " %") << "</td></tr>\n";
  }
  out << "</table>\n<table>\n<tr><th>component:mode</th><th>rate/h</th><th>P(by T)</th><th>Birnbaum</th>"
         "<th>Fussell–Vesely</th><th>RAW</th><th>RRW</th></tr>\n";
  shown = 0;
  for (const auto& i : t["importance"]) {
    if (++shown > 10) break;
    out << "<tr><td>" << E(i["component"].get<std::string>() + ":" + i["mode"].get<std::string>()) << "</td>";
    for (const char* key : {"rate", "probability", "birnbaum", "fussell_vesely", "raw", "rrw"})
      out << "<td class=\"n\">" << E(i[key].is_null() ? std::string("∞") : Value(i[key])) << "</td>";
    out << "</tr>\n";
  }
  out << "</table>\n";
}

}  // namespace

void WriteHtmlReport(const HtmlReport& r, std::ostream& out) {
  const ordered_json& a = r.analysis;
  const std::string name = a["mechanism"];
  const std::string status = a["verdict"]["status"];
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>ocmb report: " << E(name)
      << "</title>\n<style>\n" << kStyle << "</style>\n</head>\n<body>\n";
  out << "<h1>" << E(name) << "</h1>\n<p class=\"sub\">ocmb report; faults: " << E(Value(a["faults"])) << "</p>\n";
  out << "<div class=\"verdict " << E(status) << "\" id=\"verdict\"><h2>Verdict: " << E(r.headline) << "</h2>\n<ul>\n";
  for (const auto& reason : a["verdict"]["reasons"]) out << "<li>" << E(reason.get<std::string>()) << "</li>\n";
  out << "</ul></div>\n";
  out << "<h2>Figures</h2>\n";
  FiguresTable(out, a);
  out << "<h2>The mechanism</h2>\n";
  Figure(out, r.drawing_svg, "draw", "The mechanism at its pose, the faults marked (ocmb draw).");
  out << "<h2>Task ellipses</h2>\n";
  Figure(out, r.ellipse_svg, "ellipse", "The velocity ellipse of the task rows, nominal and faulted (ocmb plot).");
  if (!r.capacity_svg.empty()) {
    out << "<h2>Capacity after faults</h2>\n";
    Figure(out, r.capacity_svg, "capacity",
           "Slices of the available wrench set and of the reachable task rates within the file's limits, nominal and "
           "faulted (ocmb plot --capacity)." + (r.capacity_note.empty() ? "" : " " + r.capacity_note));
  }
  out << "<h2>Fault scan</h2>\n";
  ScanTable(out, r.scan);
  Figure(out, r.scan_svg, "scan", "Tolerated fraction and worst manipulability per number of faults (ocmb scan --plot).");
  if (!r.reliability.is_null()) ReliabilitySection(out, r);
  out << "<h2>Workspace map</h2>\n";
  if (!r.map_svg.empty()) Figure(out, r.map_svg, "map", "The same scan at every pose of a slice (ocmb map).");
  else out << "<p>" << E(r.map_note) << "</p>\n";
  if (!r.certify_svg.empty()) {
    out << "<h2>Certified workspace</h2>\n";
    Figure(out, r.certify_svg, "certify", "Boxes proven tolerant, failing or undecided (ocmb certify --plot).");
    out << "<details><summary>ocmb certify</summary><pre>" << E(r.certify_text) << "</pre></details>\n";
  }
  out << "<h2>Full reports</h2>\n<details><summary>ocmb analyze</summary><pre>" << E(r.text_report)
      << "</pre></details>\n<details><summary>ocmb scan</summary><pre>" << E(r.scan_text) << "</pre></details>\n";
  if (!r.reliability.is_null())
    out << "<details><summary>ocmb reliability</summary><pre>" << E(r.reliability_text) << "</pre></details>\n";
  out << "</body>\n</html>\n";
}

}  // namespace ocmb::io
