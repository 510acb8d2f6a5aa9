#pragma once
/// `ocmb scan --plot` (docs/scan.md): per fault count k, two bar charts.
#include <ostream>

#include "ocmb/faults/scan.hpp"

namespace ocmb::io {

/// Per k, the tolerated fraction of the analysed sets and the worst-case
/// manipulability ratio of the tolerated ones (n/a where none is); the title
/// names the fault kinds, granularity, globs and K (DescribeScan) (SVG).
void WriteScanSvg(const FaultScan& summary, const ScanOptions& options, std::ostream& out);

}  // namespace ocmb::io
