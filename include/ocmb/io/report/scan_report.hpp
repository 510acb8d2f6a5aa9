#pragma once
/// Scan reports (schema `ocmb-scan`, version 1): JSON, text, CSV rows, and the
/// merge of shard outputs into exactly the unsharded summary.
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "ocmb/faults/scan.hpp"
#include "ocmb/model/hexapod.hpp"

namespace ocmb::io {

/// One pose's summary as a key tree (fault names, not indices).
nlohmann::ordered_json FaultScanTree(const FaultScan& summary);

/// The file's units, for the report: poses are written in them (degrees in, degrees out).
struct ReportUnits {
  std::string length = "m", angle = "rad", force = "N";
};

/// The scan's options as the report writes them (`options`).
nlohmann::ordered_json ScanOptionsTree(const ScanOptions& options);
/// The fault kinds a scan (or a reliability run) takes, as the reports list them: ["stuck", "torque", "lost"].
nlohmann::ordered_json KindsTree(const ScanOptions& options);
/// Radians to the file's angle unit (1 or 180/π).
double ToFileAngle(const ReportUnits& units);
/// The factor from the core's units (rad, length unit) to the file's along task coordinate `axis`.
double ToFile(int axis, const ReportUnits& units);
/// The pose's coordinate along task coordinate `axis` (rx ry rz: its rpy; x y z: its
/// position) in the file's units, as PoseTree writes it.
double PoseCoordinate(const Pose& pose, int axis, const ReportUnits& units);
/// A pose as {position, rpy} in the file's units (angles rounded to 12 significant digits).
nlohmann::ordered_json PoseTree(const Pose& pose, const ReportUnits& units);
/// "fault kinds stuck, torque (joint), only *-actuator; every set of 1 to K = 2
/// faults", from a report's `options` (scan or map), or from the options themselves.
std::string DescribeScan(const nlohmann::ordered_json& report);
std::string DescribeScan(const ScanOptions& options);

/// The whole report: options, the summary at the file's pose and, when given,
/// the workspace poses with the failure-tolerant fraction per k.
nlohmann::ordered_json ScanReportTree(const FaultScan& at_pose, const ScanOptions& options, const ReportUnits& units,
                                      const std::vector<Pose>& poses, const std::vector<FaultScan>& per_pose);

void WriteScanText(const nlohmann::ordered_json& report, std::ostream& out);
/// The per-size table as CSV.
void WriteScanCsv(const nlohmann::ordered_json& report, std::ostream& out);
void WriteRowHeader(std::ostream& out);
/// One set as a JSON object on one line (`--rows --format json`: JSON Lines), the CSV row's fields.
void WriteRowJson(const SetResult& row, const std::vector<std::string>& universe, bool load, bool rates,
                  std::ostream& out);
/// One CSV row; the utilization columns are empty unless the file asks for a load (rates).
void WriteRow(const SetResult& row, const std::vector<std::string>& universe, bool load, bool rates,
              std::ostream& out);

/// Combines the JSON reports of shards 0..N−1 of one scan into the report the
/// unsharded scan writes. Throws InputError when they do not belong together.
nlohmann::ordered_json MergeScanReports(const std::vector<nlohmann::ordered_json>& shards,
                                        const std::vector<std::string>& names);

}  // namespace ocmb::io
