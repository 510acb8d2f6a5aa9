#pragma once
/// Workspace maps (docs/map.md): a fault scan at every pose of an
/// N×N grid on a 2-D slice through a hexapod's pose, for `ocmb map`.
#include <array>
#include <functional>
#include <vector>

#include "ocmb/faults/scan.hpp"
#include "ocmb/model/hexapod.hpp"

namespace ocmb {

struct MapOptions {
  /// The two pose coordinates of the slice, task coordinate indices 0..5
  /// (rx ry rz: the pose's roll, pitch, yaw; x y z: its position), distinct.
  std::array<int, 2> axes{3, 4};
  /// ± half-width of the slice around the pose, per axis: length unit for x y z, rad for rx ry rz.
  std::array<double, 2> span{1, 1};
  int grid = 21;  ///< poses per axis (≥ 2); an odd grid has the file's pose at its centre
  ScanOptions scan;
};

/// One pose of the grid and what the scan found there.
struct MapCell {
  int row = 0, column = 0;          ///< row along axes[1], column along axes[0]
  std::array<double, 2> offset{};   ///< from the file's pose, along axes[0] and axes[1]
  Pose pose;
  bool within_stroke = true;        ///< false: not scanned (the cell is blank)
  int fault_tolerance_order = -1;   ///< FaultScan::fault_tolerance_order (−1: nominal not tolerated)
  /// ScanStatus of the cell's scan: the nominal set and every set of size ≤ K
  /// judged (the verdict, capacity included); what every figure's picture shows first.
  VerdictStatus status = VerdictStatus::kNotTolerated;
  bool tolerated() const { return status == VerdictStatus::kTolerated; }
  double worst_manipulability_ratio = 1;  ///< over every analysed set of size ≤ K
  /// The largest load (rate) utilization over the nominal set and every set of
  /// size ≤ K (+inf when one is unbounded); capacity files only.
  double worst_load_utilization = 0, worst_rate_utilization = 0;
};

struct WorkspaceMap {
  MapOptions options;
  Pose centre;                  ///< the file's pose
  bool load = false, rates = false;  ///< the capacity criteria the file asks for
  std::vector<MapCell> cells;   ///< row by row, columns ascending
};

/// The most poses a workspace scan samples (`scan --workspace N`, Python's poses=N).
inline constexpr int kMaxWorkspacePoses = 100000;

/// A scan at the mechanism's own pose and one at each of `poses`, the platform
/// rebuilt from `spec` at each (docs/scan.md: --poses, --workspace).
struct PoseScans {
  FaultScan at_pose;
  std::vector<FaultScan> per_pose;
  bool partial = false;  ///< interrupted (ScanOptions::interrupt): a summary partial or poses left out
};
/// `rows` get the sets at the mechanism's own pose; `progress` every scan's.
/// Throws InputError when poses are given without a hexapod spec.
PoseScans ScanPoses(const Mechanism& mechanism, const HexapodSpec* spec, const std::vector<Pose>& poses,
                    const ScanOptions& options, const RowSink& rows = nullptr, const ProgressSink& progress = nullptr);

/// The default half-width along `axis` (length unit, or rad): 1.25 × the
/// smallest offset from `pose` along that axis alone, either way, that takes a
/// strut out of its stroke, so that the slice shows where the stroke ends.
/// Throws InputError when no strut has a stroke.
double DefaultMapSpan(const HexapodSpec& spec, const Pose& pose, int axis);

/// Scans `mechanism` (a hexapod built from `spec`) at every pose of the grid,
/// as `ocmb scan --workspace` does at each of its poses; cells whose pose puts
/// a strut outside its stroke are left unscanned. `options.scan.threads`
/// threads take the cells in turn (each cell's scan on one thread); the map
/// does not depend on their number. `progress` gets (cells done, cells), one
/// call at a time. Throws InputError for bad options (axes, grid, span).
WorkspaceMap MapWorkspace(const Mechanism& mechanism, const HexapodSpec& spec, const Pose& pose,
                          const MapOptions& options, const std::function<void(int, int)>& progress = nullptr);

}  // namespace ocmb
