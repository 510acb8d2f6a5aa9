#include "ocmb/workspace/workspace_map.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "ocmb/analysis/analysis.hpp"
#include "ocmb/error.hpp"

namespace ocmb {

namespace {

// The pose moved by `offset` along `axis` (a translation, or a change of roll, pitch or yaw).
void Move(Pose& pose, int axis, double offset) {
  if (axis >= 3) pose.p_BP_B[axis - 3] += offset;
  else pose.rpy[axis] += offset;
}

}  // namespace

double DefaultMapSpan(const HexapodSpec& spec, const Pose& pose, int axis) {
  const double stroke = LargestStroke(spec);
  if (!(stroke > 0))
    throw InputError("map needs --span or a strut stroke to choose it: add 'stroke' to the hexapod or give --span");
  // The smallest offset along `axis` alone, either way, that takes a strut out of its stroke.
  const auto inside = [&](double s) {
    Pose plus = pose, minus = pose;
    Move(plus, axis, s);
    Move(minus, axis, -s);
    return WithinStrokes(spec, plus) && WithinStrokes(spec, minus);
  };
  const double guess = axis >= 3 ? stroke : stroke / std::max(PayloadRadius(spec), 1e-12);
  double lo = 0, hi = guess;
  for (int i = 0; i < 40 && inside(hi); ++i) {
    lo = hi;
    hi *= 2;
  }
  if (inside(hi)) return 1.5 * guess;  // no strut length changes along this axis
  for (int i = 0; i < 50; ++i) (inside(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  return 1.25 * hi;
}

namespace {

void Check(const MapOptions& o) {
  for (int a : o.axes)
    if (a < 0 || a > 5) throw InputError("--axes: a slice axis must be one of rx, ry, rz, x, y, z");
  if (o.axes[0] == o.axes[1])
    throw InputError(std::string("--axes: the two axes must differ, not ") + kTaskCoordinateNames[o.axes[0]] + " twice");
  if (o.grid < 2 || o.grid > 401)
    throw InputError("--grid " + std::to_string(o.grid) + ": give 2 to 401 poses per axis, e.g. --grid 21");
  for (double d : o.span)
    if (!(d > 0) || !std::isfinite(d))
      throw InputError("--span must be positive (a half-width around the file's pose), e.g. --span 0.03");
}

double Largest(double now, double value) { return std::isnan(value) ? now : std::max(now, value); }

}  // namespace

namespace {

// Scans `cell` (its pose set) unless its pose puts a strut outside its stroke.
// Returns the scan's capacity criteria {load, rates} when it scanned.
std::array<bool, 2> ScanCell(const Mechanism& mechanism, const HexapodSpec& spec, const ScanOptions& options,
                             MapCell& cell) {
  const Mechanism at = RebuildHexapod(mechanism, spec, cell.pose);
  const Analysis nominal = Analyze(at, {}, options.analysis);
  cell.within_stroke = !nominal.hexapod || nominal.hexapod->within_stroke;
  if (!cell.within_stroke) return {false, false};
  const FaultScan s = Scan(at, options);
  cell.fault_tolerance_order = s.fault_tolerance_order;
  cell.status = ScanStatus(s);
  cell.worst_load_utilization = s.nominal_load_utilization;
  cell.worst_rate_utilization = s.nominal_rate_utilization;
  for (const SizeResult& z : s.by_size) {
    cell.worst_manipulability_ratio = std::min(cell.worst_manipulability_ratio, z.worst_manipulability_ratio());
    if (z.worst_load.found()) cell.worst_load_utilization = Largest(cell.worst_load_utilization, z.worst_load.value);
    if (z.worst_rate.found()) cell.worst_rate_utilization = Largest(cell.worst_rate_utilization, z.worst_rate.value);
  }
  return {s.load, s.rates};
}

}  // namespace

WorkspaceMap MapWorkspace(const Mechanism& mechanism, const HexapodSpec& spec, const Pose& pose,
                          const MapOptions& options, const std::function<void(int, int)>& progress) {
  Check(options);
  WorkspaceMap map;
  map.options = options;
  map.centre = pose;
  const int n = options.grid, cells = n * n;
  for (int row = 0; row < n; ++row) {
    for (int column = 0; column < n; ++column) {
      MapCell cell;
      cell.row = row;
      cell.column = column;
      const int index[2] = {column, row};
      cell.pose = pose;
      for (int k = 0; k < 2; ++k) {
        cell.offset[k] = options.span[k] * (2.0 * index[k] / (n - 1) - 1);
        Move(cell.pose, options.axes[k], cell.offset[k]);
      }
      map.cells.push_back(cell);
    }
  }
  // The threads take cells in turn, each cell scanned on one thread: a cell's
  // scan is small, and its own threads would cost more than they save. The
  // cells do not depend on the number of threads.
  ScanOptions one_thread = options.scan;
  one_thread.threads = 1;
  std::vector<std::array<bool, 2>> criteria(static_cast<size_t>(cells), {false, false});
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex lock;  // guards done, error and the progress callback
  int done = 0;
  std::exception_ptr error;
  const auto run = [&] {
    for (int i; !failed && (i = next++) < cells;) {
      try {
        criteria[static_cast<size_t>(i)] = ScanCell(mechanism, spec, one_thread, map.cells[static_cast<size_t>(i)]);
      } catch (...) {
        const std::lock_guard<std::mutex> guard(lock);
        if (!error) error = std::current_exception();
        failed = true;
      }
      const std::lock_guard<std::mutex> guard(lock);
      ++done;
      if (progress && !failed) progress(done, cells);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(ThreadCount(options.scan.threads), cells); ++t) pool.emplace_back(run);
  run();
  for (std::thread& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  for (const std::array<bool, 2>& c : criteria) {
    map.load = map.load || c[0];
    map.rates = map.rates || c[1];
  }
  if (!map.load && !map.rates) {  // no cell scanned: the file still says what it asks for
    map.load = mechanism.load.has_value();
    map.rates = mechanism.task_rates.size() > 0;
  }
  return map;
}

PoseScans ScanPoses(const Mechanism& m, const HexapodSpec* spec, const std::vector<Pose>& poses,
                    const ScanOptions& options, const RowSink& rows, const ProgressSink& progress) {
  if (!poses.empty() && !spec)
    throw InputError("poses need a hexapod file (the platform is rebuilt at each pose)");
  PoseScans out;
  out.at_pose = Scan(m, options, rows, progress);
  out.partial = out.at_pose.partial;
  for (const Pose& p : poses) {
    if (out.partial || (options.interrupt && options.interrupt->load())) {
      out.partial = true;  // the poses not reached are left out
      break;
    }
    out.per_pose.push_back(Scan(RebuildHexapod(m, *spec, p), options, nullptr, progress));
    out.partial = out.per_pose.back().partial;
  }
  return out;
}

}  // namespace ocmb
