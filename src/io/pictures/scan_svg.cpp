// `ocmb scan --plot`: per fault count k, the tolerated fraction of the analysed
// sets and the worst-case relative task manipulability of the tolerated sets,
// as two bar charts.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/number_text.hpp"
#include "common/xml_escape.hpp"
#include "io/pictures/svg_text.hpp"
#include "ocmb/io/pictures/scan_svg.hpp"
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

}  // namespace

void WriteScanSvg(const FaultScan& summary, const ScanOptions& options, std::ostream& out) {
  // The worst ratio over the tolerated sets: a failing set's 0 says nothing
  // about how much a tolerable fault costs.
  std::vector<double> fraction, worst;
  std::vector<bool> analysed, has_worst;
  double top_worst = 1;
  for (const SizeResult& z : summary.by_size) {
    const double n = static_cast<double>(z.sets - z.skipped);
    analysed.push_back(n > 0);
    fraction.push_back(n > 0 ? static_cast<double>(z.tolerated) / n : 0);
    has_worst.push_back(z.worst_tolerated.found() && std::isfinite(z.worst_tolerated.value));
    worst.push_back(has_worst.back() ? z.worst_tolerated.value : 0);
    top_worst = std::max(top_worst, worst.back());
  }
  const double width = 880, height = 420;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
      << F(width) << "\" height=\"" << F(height) << "\" viewBox=\"0 0 " << F(width) << " " << F(height)
      << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const std::string order = summary.fault_tolerance_order < 0 ? "none (nominal not tolerated)"
                                                              : std::to_string(summary.fault_tolerance_order);
  const double room = width - 20;
  out << "<text x=\"" << F(width / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">"
      << XmlEscape(FitText(summary.mechanism, 16, false, room)) << "</text>\n";
  out << "<text x=\"" << F(width / 2) << "\" y=\"46\" text-anchor=\"middle\" font-size=\"13\">"
      << XmlEscape(FitText("fault-tolerance order " + order + "; " + DescribeScan(options), 13, false, room))
      << "</text>\n";
  BarPanel(out, 70, 104, 330, 250, "tolerated fraction of analysed sets", fraction, analysed, 1.0);
  BarPanel(out, 520, 104, 330, 250, "worst task velocity ratio, tolerated sets (over 1: faster)", worst, has_worst,
           top_worst);
  out << "</svg>\n";
}

}  // namespace ocmb::io
