#pragma once
/// `ocmb report` (docs/report.md): one self-contained HTML page —
/// inline SVG and CSS, no script, nothing fetched — with the verdict, the
/// tables, the pictures, the scan and, when the file has failure rates, the reliability.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

namespace ocmb::io {

struct HtmlReport {
  nlohmann::ordered_json analysis;  ///< ReportTree of the faulted analysis
  std::string headline;             ///< VerdictHeadline of its status
  std::string text_report;          ///< WriteTextReport of it
  nlohmann::ordered_json scan;      ///< ScanReportTree at the pose
  std::string scan_text;            ///< WriteScanText of it
  /// Whole SVG documents, as the writers make them; an empty map gets `map_note` instead.
  std::string drawing_svg, ellipse_svg, scan_svg, map_svg, map_note;
  /// WriteCapacitySvg of the sets the file's limits give (CapacitySetsFor); empty: none.
  std::string capacity_svg, capacity_note;
  /// ReliabilityReportTree with a curve when the file has `reliability` (
  /// docs/reliability.md), else null; its R(t) picture and text report.
  nlohmann::ordered_json reliability;
  std::string reliability_svg, reliability_text;
  /// `--certify-box` (docs/certify.md): its slice and text report; empty: not asked.
  std::string certify_svg, certify_text;
};

/// Writes the page. Each SVG goes inline (its XML declaration dropped, its ids
/// prefixed so that two pictures never share one); text is escaped.
void WriteHtmlReport(const HtmlReport& report, std::ostream& out);

}  // namespace ocmb::io
