// `ocmb scan --plot`: per fault count k, the tolerated fraction of the analysed
// sets and the worst-case relative task manipulability of the tolerated sets,
// as two bar charts.
#include <cstdio>
#include <string>

#include "common/number_text.hpp"
#include "common/xml_escape.hpp"
#include "io/pictures/svg_text.hpp"
#include "ocmb/io/report/scan_report.hpp"

namespace ocmb::io {

namespace {

std::string F(double x) { return Fixed(x, 2); }


// One panel: bars of values[k] in [0, top], labelled, at (x0, y0) of size w×h.
void BarPanel(std::ostream& out, double x0, double y0, double w, double h, const std::string& title,
           const std::vector<double>& values, const std::vector<bool>& defined, double top) {
  out << "<text x=\"" << F(x0 + w / 2) << "\" y=\"" << F(y0 - 24) << "\" text-anchor=\"middle\" font-size=\"14\">"
      << XmlEscape(title) << "</text>\n";
  out << "<rect x=\"" << F(x0) << "\" y=\"" << F(y0) << "\" width=\"" << F(w) << "\" height=\"" << F(h)
      << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (int t = 0; t <= 4; ++t) {
    const double y = y0 + h - h * t / 4.0;
    out << "<line x1=\"" << F(x0 - 4) << "\" y1=\"" << F(y) << "\" x2=\"" << F(x0 + w) << "\" y2=\"" << F(y)
        << "\" stroke=\"#ddd\"/>\n<text x=\"" << F(x0 - 8) << "\" y=\"" << F(y + 4)
        << "\" text-anchor=\"end\" font-size=\"11\">" << F(top * t / 4.0) << "</text>\n";
  }
  const double slot = w / static_cast<double>(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    const double cx = x0 + slot * (static_cast<double>(i) + 0.5);
    out << "<text x=\"" << F(cx) << "\" y=\"" << F(y0 + h + 16) << "\" text-anchor=\"middle\" font-size=\"12\">"
        << i + 1 << "</text>\n";
    if (!defined[i]) {
      out << "<text x=\"" << F(cx) << "\" y=\"" << F(y0 + h - 6) << "\" text-anchor=\"middle\" font-size=\"11\">n/a</text>\n";
      continue;
    }
    const double v = std::min(std::max(values[i], 0.0), top), bh = h * v / top;
    out << "<rect x=\"" << F(cx - slot * 0.3) << "\" y=\"" << F(y0 + h - bh) << "\" width=\"" << F(slot * 0.6)
        << "\" height=\"" << F(bh) << "\" fill=\"#4a7ab5\"/>\n<text x=\"" << F(cx) << "\" y=\""
        << F(y0 + h - bh - 4) << "\" text-anchor=\"middle\" font-size=\"11\">" << F(values[i]) << "</text>\n";
  }
  out << "<text x=\"" << F(x0 + w / 2) << "\" y=\"" << F(y0 + h + 34)
      << "\" text-anchor=\"middle\" font-size=\"12\">faults per set (k)</text>\n";
}

std::string Join(const nlohmann::ordered_json& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n.get<std::string>();
  return out;
}

}  // namespace

// "fault kinds stuck, torque (axis), only *-actuator; every set of 1 to K = 5 faults"
std::string DescribeScan(const nlohmann::ordered_json& report) {
  const nlohmann::ordered_json options = report.value("options", nlohmann::ordered_json::object());
  std::string s = "fault kinds " + (options.contains("kinds") ? Join(options["kinds"]) : "?");
  if (options.contains("granularity")) s += " (" + options["granularity"].get<std::string>() + ")";
  if (options.contains("only") && !options["only"].empty()) s += ", only " + Join(options["only"]);
  const std::string K = options.contains("max_faults") ? std::to_string(options["max_faults"].get<int>())
                                                       : std::to_string(report["by_size"].size());
  return s + "; every set of 1 to K = " + K + " faults";
}

void WriteScanSvg(const nlohmann::ordered_json& report, std::ostream& out) {
  // The worst ratio over the tolerated sets: a failing set's 0 says nothing
  // about how much a tolerable fault costs. Reports that predate the key give
  // the worst over every analysed set, and the panel says so.
  const char* const kTolerated = "worst_tolerated_manipulability_ratio";
  bool tolerated_only = true;
  for (const auto& z : report["by_size"]) tolerated_only = tolerated_only && z.contains(kTolerated);
  const char* const worst_key = tolerated_only ? kTolerated : "worst_manipulability_ratio";
  std::vector<double> fraction, worst;
  std::vector<bool> analysed, has_worst;
  double top_worst = 1;
  for (const auto& z : report["by_size"]) {
    const double n = static_cast<double>(z["sets"].get<std::uint64_t>() - z["skipped"].get<std::uint64_t>());
    analysed.push_back(n > 0);
    fraction.push_back(n > 0 ? static_cast<double>(z["tolerated"].get<std::uint64_t>()) / n : 0);
    has_worst.push_back(z.contains(worst_key) && !z[worst_key].is_null());
    worst.push_back(has_worst.back() ? z[worst_key].get<double>() : 0);
    top_worst = std::max(top_worst, worst.back());
  }
  const double width = 880, height = 420;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
      << F(width) << "\" height=\"" << F(height) << "\" viewBox=\"0 0 " << F(width) << " " << F(height)
      << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const std::string order = report["fault_tolerance_order"].is_null()
                                ? "none (nominal not tolerated)"
                                : std::to_string(report["fault_tolerance_order"].get<int>());
  const double room = width - 20;
  out << "<text x=\"" << F(width / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">"
      << XmlEscape(FitText(report["mechanism"].get<std::string>(), 16, false, room)) << "</text>\n";
  out << "<text x=\"" << F(width / 2) << "\" y=\"46\" text-anchor=\"middle\" font-size=\"13\">"
      << XmlEscape(FitText("fault-tolerance order " + order + "; " + DescribeScan(report), 13, false, room))
      << "</text>\n";
  BarPanel(out, 70, 104, 330, 250, "tolerated fraction of analysed sets", fraction, analysed, 1.0);
  BarPanel(out, 520, 104, 330, 250,
        tolerated_only ? "worst task velocity ratio, tolerated sets (over 1: faster)" : "worst task velocity ratio (all sets)",
        worst, has_worst, top_worst);
  out << "</svg>\n";
}

}  // namespace ocmb::io
