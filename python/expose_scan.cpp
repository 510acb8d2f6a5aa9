// ocmb.scan: every fault set up to a size, at the file's pose or at the poses
// given (a list of (position, rpy) or {position, rpy}, or a number sampled);
// the scan report as a dict.
#include <string>
#include <vector>

#include "bindings.hpp"
#include "conversions.hpp"
#include "ocmb/error.hpp"
#include "ocmb/faults/scan.hpp"
#include "ocmb/io/report/scan_report.hpp"
#include "ocmb/model/hexapod.hpp"
#include "ocmb/workspace/workspace_map.hpp"

namespace ocmb::python {

namespace {

// The poses= argument in rad (none: the file's pose alone); errors located at `where`.
std::vector<Pose> ReadPoses(const io::LoadedMechanism& loaded, const py::object& poses, const std::string& where) {
  std::vector<Pose> out;
  if (poses.is_none()) return out;
  if (!loaded.hexapod_spec)
    throw InputError("poses need a hexapod file (the platform is rebuilt at each pose)", where);
  if (py::isinstance<py::int_>(poses)) {
    const long count = poses.cast<long>();
    if (count < 1 || count > kMaxWorkspacePoses)
      throw InputError("poses=" + std::to_string(count) + ": sample 1 to " + std::to_string(kMaxWorkspacePoses) +
                           " workspace poses", where);
    return SampleWorkspace(*loaded.hexapod_spec, static_cast<int>(count));
  }
  if (!py::isinstance<py::iterable>(poses) || py::isinstance<py::str>(poses))
    throw py::type_error("poses: expected None, a number of sampled poses, or a list of (position, rpy)");
  const double to_rad = ToRad(loaded);
  for (const py::handle p : poses) {
    Pose pose;
    if (py::isinstance<py::dict>(p)) {
      const py::dict d = py::reinterpret_borrow<py::dict>(p);
      for (const auto& [key, value] : d) {
        const std::string k = py::str(key);
        if (k != "position" && k != "rpy")
          throw InputError("poses: unknown key '" + k + "'; a pose has position and rpy", where);
      }
      if (!d.contains("position")) throw InputError("poses: a pose needs a position", where);
      pose.p_BP_B = ReadVector3(d["position"], "a pose's position", where.c_str());
      if (d.contains("rpy")) pose.rpy = ReadVector3(d["rpy"], "a pose's rpy", where.c_str()) * to_rad;
    } else {
      if (!py::isinstance<py::sequence>(p) || py::isinstance<py::str>(p) || py::len(p) != 2)
        throw InputError("poses: each pose is (position, rpy) or {'position': …, 'rpy': …}", where);
      const py::sequence pair = py::reinterpret_borrow<py::sequence>(p);
      pose.p_BP_B = ReadVector3(pair[0], "a pose's position", where.c_str());
      pose.rpy = ReadVector3(pair[1], "a pose's rpy", where.c_str()) * to_rad;
    }
    out.push_back(pose);
  }
  if (out.empty()) throw InputError("poses: the list is empty", where);
  return out;
}

py::object ScanMechanism(const PyMechanism& m, const py::object& kinds, int max_faults, const py::object& only,
                         const std::string& granularity, const py::object& poses, int threads,
                         const std::string& method, double rank_tol) {
  const std::string where = "ocmb.scan";
  const io::LoadedMechanism& loaded = m.loaded;
  ScanOptions o;
  o.max_faults = max_faults;
  SelectKinds(o, SplitItems(StringList(kinds, "kinds")), "kinds", where);
  if (!StringToGranularity(granularity, &o.granularity))
    throw InputError("granularity '" + granularity + "' is not one of: joint, axis", where);
  o.only = SplitItems(StringList(only, "only"));
  o.threads = threads;
  o.analysis = AnalysisOptions(rank_tol, method, where);
  RequireValid(o, where);
  const std::vector<Pose> at = ReadPoses(loaded, poses, where);
  nlohmann::ordered_json report;
  {
    py::gil_scoped_release release;
    const PoseScans scans = ScanPoses(loaded.mechanism, loaded.hexapod_spec ? &*loaded.hexapod_spec : nullptr, at, o);
    const io::ReportUnits units{loaded.mechanism.length_unit, loaded.angle_unit, loaded.mechanism.force_unit};
    report = io::ScanReportTree(scans.at_pose, o, units, at, scans.per_pose);
  }
  return ToPython(report);
}

}  // namespace

void ExposeScan(py::module_& m) {
  m.def("scan", &ScanMechanism, py::arg("mechanism"), py::kw_only(),
        py::arg("kinds") = py::make_tuple("stuck", "torque", "lost"), py::arg("max_faults") = ScanOptions{}.max_faults,
        py::arg("only") = py::tuple(), py::arg("granularity") = "joint", py::arg("poses") = py::none(),
        py::arg("threads") = 0, py::arg("method") = "fast", py::arg("rank_tol") = kDefaultRankTol,
        "Every combination of up to max_faults faults: the scan report (`ocmb scan … --format json`) as a dict. "
        "only: globs on fault names; granularity: 'joint' or 'axis'; poses (hexapods): a list of (position, rpy) "
        "in the file's units, or a number N of workspace poses sampled within the stroke; threads: 0 = all cores.");
}

}  // namespace ocmb::python
