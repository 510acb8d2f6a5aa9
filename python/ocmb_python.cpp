// The Python module `ocmb` (README "Python"): load a mechanism file, analyse a
// fault set (matrices as numpy arrays, `to_dict()` equal to the JSON report),
// scan fault sets (the scan report as a dict) and a per-cycle Controller over
// ocmb::Controller. Bad input raises ocmb.InputError with the CLI's
// `file:line:column: error: …` message; any other C++ exception becomes a
// Python exception (RuntimeError), never a crash.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "ocmb/analysis.hpp"
#include "ocmb/control/controller.hpp"
#include "ocmb/error.hpp"
#include "ocmb/io/load.hpp"
#include "ocmb/io/report.hpp"
#include "ocmb/io/scan_report.hpp"
#include "ocmb/faults/scan.hpp"
#include "ocmb/workspace/workspace_map.hpp"
#include "ocmb/units.hpp"

namespace py = pybind11;

namespace ocmb::python {

namespace {


// ---------------------------------------------------------------- conversions

// A JSON tree as Python objects: objects → dict (key order kept), arrays → list,
// a non-finite number → None (as the JSON text writes it).
py::object ToPython(const nlohmann::ordered_json& j) {
  using Type = nlohmann::ordered_json::value_t;
  switch (j.type()) {
    case Type::null: return py::none();
    case Type::boolean: return py::bool_(j.get<bool>());
    case Type::number_integer: return py::int_(j.get<std::int64_t>());
    case Type::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case Type::number_float: {
      const double x = j.get<double>();
      return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none());
    }
    case Type::string: return py::str(j.get_ref<const std::string&>());
    case Type::array: {
      py::list list(j.size());
      size_t i = 0;
      for (const auto& item : j) list[i++] = ToPython(item);
      return std::move(list);
    }
    case Type::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = ToPython(value);
      return std::move(dict);
    }
    default: throw InternalError("a report tree holds a binary or discarded JSON value");
  }
}

// None → {}, a string → {it}, any other iterable → its items, each a string.
std::vector<std::string> StringList(const py::handle& value, const char* what) {
  std::vector<std::string> out;
  if (value.is_none()) return out;
  if (py::isinstance<py::str>(value)) return {value.cast<std::string>()};
  if (!py::isinstance<py::iterable>(value))
    throw py::type_error(std::string(what) + ": expected a string or a list of strings, not " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  for (const py::handle item : value) {
    if (!py::isinstance<py::str>(item))
      throw py::type_error(std::string(what) + ": expected strings, got " +
                           std::string(py::str(py::type::handle_of(item).attr("__name__"))));
    out.push_back(item.cast<std::string>());
  }
  return out;
}

// The comma-separated items of every string (SplitList: the CLI's --kinds and --only).
std::vector<std::string> SplitItems(const std::vector<std::string>& values) {
  std::vector<std::string> out;
  for (const std::string& text : values)
    for (std::string& item : SplitList(text)) out.push_back(std::move(item));
  return out;
}

// Three finite numbers from a tuple or list (the fast path of a control loop) or anything numpy reads.
Vector3d ReadVector3(const py::handle& value, const char* what, const char* where) {
  Vector3d v;
  PyObject* o = value.ptr();
  if (PyTuple_Check(o) || PyList_Check(o)) {
    if (PySequence_Fast_GET_SIZE(o) != 3)
      throw InputError(std::string(what) + " takes 3 numbers, not " + std::to_string(PySequence_Fast_GET_SIZE(o)),
                       where);
    for (Py_ssize_t i = 0; i < 3; ++i) {
      const double x = PyFloat_AsDouble(PySequence_Fast_GET_ITEM(o, i));
      if (x == -1.0 && PyErr_Occurred()) throw py::error_already_set();
      v[i] = x;
    }
  } else {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!a) {
      PyErr_Clear();
      throw py::type_error(std::string(what) + ": expected 3 numbers, not " +
                           std::string(py::str(py::type::handle_of(value).attr("__name__"))));
    }
    if (a.size() != 3) throw InputError(std::string(what) + " takes 3 numbers, not " + std::to_string(a.size()), where);
    for (py::ssize_t i = 0; i < 3; ++i) v[i] = a.data()[i];
  }
  if (!v.allFinite()) throw InputError(std::string(what) + " must be finite", where);
  return v;
}

double ToRad(const io::LoadedMechanism& m) { return RadiansPer(m.angle_unit); }

// A matrix as a new numpy array (C order): what Python code keeps after the next cycle.
py::array_t<double> NewArray(const Eigen::MatrixXd& M) {
  py::array_t<double> out({M.rows(), M.cols()});
  double* data = out.mutable_data();
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < M.cols(); ++c) *data++ = M(r, c);
  return out;
}

std::vector<std::string> CoordinateNames(const std::vector<int>& rows) {
  std::vector<std::string> out;
  for (int r : rows) out.push_back(kTaskCoordinateNames[static_cast<size_t>(r)]);
  return out;
}

// ------------------------------------------------------------------ mechanism

/// A loaded mechanism file (io::LoadedMechanism) and what error messages call it.
struct PyMechanism {
  io::LoadedMechanism loaded;
  std::string source;
};

void Warn(const io::LoadedMechanism& loaded) {
  for (const std::string& w : loaded.warnings)
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 2) < 0) throw py::error_already_set();
}

PyMechanism Load(const py::object& path) {
  const std::string file = py::str(py::module_::import("os").attr("fspath")(path));
  PyMechanism m{io::LoadMechanismFile(file), file};
  Warn(m.loaded);
  return m;
}

PyMechanism Loads(const std::string& text, bool json, const std::string& name) {
  PyMechanism m{io::LoadMechanismText(text, name, json), name};
  Warn(m.loaded);
  return m;
}

// The fault set of scenario names then fault items (io::AssembleFaultSet, as the
// command line's), errors located at `where`.
FaultSet Faults(const io::LoadedMechanism& loaded, const py::handle& faults, const py::handle& scenarios,
                const std::string& where) {
  return io::AssembleFaultSet(loaded, StringList(scenarios, "scenarios"), StringList(faults, "faults"), where);
}

Options AnalysisOptions(double rank_tol, const std::string& method, const std::string& where) {
  Options o;
  o.rank_tol = rank_tol;
  if (!StringToMethod(method, &o.method))
    throw InputError("method '" + method + "' is not one of: fast, dense", where);
  RequireValid(o, where);
  return o;
}

// ------------------------------------------------------------------- analysis

/// The verdict with its reasons in words (the report's).
struct PyVerdict {
  std::string status;
  bool tolerated = false;
  std::vector<std::string> reasons;
};

Analysis AnalyzeFaults(const PyMechanism& m, const py::object& faults, const py::object& scenarios, double rank_tol,
                       const std::string& method) {
  const std::string where = "ocmb.analyze";
  const FaultSet set = Faults(m.loaded, faults, scenarios, where);
  const Options options = AnalysisOptions(rank_tol, method, where);
  py::gil_scoped_release release;
  return Analyze(m.loaded.mechanism, set, options);
}

// ----------------------------------------------------------------------- scan

std::vector<Pose> ScanPoses(const io::LoadedMechanism& loaded, const py::object& poses, const std::string& where) {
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
  const std::vector<Pose> at = ScanPoses(loaded, poses, where);
  nlohmann::ordered_json report;
  {
    py::gil_scoped_release release;
    const PoseScans scans = ScanPoses(loaded.mechanism, loaded.hexapod_spec ? &*loaded.hexapod_spec : nullptr, at, o);
    const io::ReportUnits units{loaded.mechanism.length_unit, loaded.angle_unit, loaded.mechanism.force_unit};
    report = io::ScanReportTree(scans.at_pose, o, units, at, scans.per_pose);
  }
  return ToPython(report);
}

// ------------------------------------------------------------------ controller

/// ocmb::Controller with poses in the file's units and names for rows.
class PyController {
 public:
  PyController(const PyMechanism& m, const py::object& faults, const py::object& scenarios,
               const py::object& task_rows, double rank_tol)
      : to_rad_(ToRad(m.loaded)), length_unit_(m.loaded.mechanism.length_unit), angle_unit_(m.loaded.angle_unit) {
    const std::string where = "ocmb.Controller";
    const Mechanism& mechanism = m.loaded.mechanism;
    const FaultSet set = Faults(m.loaded, faults, scenarios, where);
    std::vector<int> rows;
    for (const std::string& name : SplitItems(StringList(task_rows, "task_rows"))) {
      const int r = TaskCoordinateIndex(name);
      if (r < 0) throw InputError("task_rows: '" + name + "' is not a task coordinate; valid: rx, ry, rz, x, y, z", where);
      if (std::find(rows.begin(), rows.end(), r) != rows.end())
        throw InputError("task_rows: '" + name + "' is given twice", where);
      rows.push_back(r);
    }
    controller_ = std::make_unique<Controller>(mechanism, set, rows, AnalysisOptions(rank_tol, "fast", where));
    const FaultedState state = ApplyFaults(mechanism, set);
    for (size_t c = 0; c < mechanism.chains.size(); ++c) {
      if (state.chain_lost[c]) continue;
      int axis = 0;
      for (const Joint& j : mechanism.chains[c].joints)
        for (int a = 0; a < static_cast<int>(j.axes.size()); ++a)
          if (state.active[c][static_cast<size_t>(axis++)])
            active_.push_back(mechanism.chains[c].name + "-" + j.AxisName(a));
    }
    for (const Fault& f : set) faults_.push_back(FaultName(mechanism, f));
  }

  void SetPose(const py::object& position, const py::object& rpy) {
    pose_.p_BP_B = ReadVector3(position, "position", "ocmb.Controller.set_pose");
    pose_.rpy = ReadVector3(rpy, "rpy", "ocmb.Controller.set_pose") * to_rad_;
    controller_->SetPose(pose_);
  }

  CycleMaps Evaluate() { return controller_->Evaluate(); }

  // One cycle, lean: set_pose + evaluate, the command map into a new array.
  py::array_t<double> Cycle(const py::object& position, const py::object& rpy) {
    SetPose(position, rpy);
    return NewArray(controller_->Evaluate().command_map);
  }

  // The same cycles in C++, for the overhead figure (scripts/bench-python): `count`
  // cycles through the poses (rows of positions and rpys, file units), mean µs.
  double TimeCycles(const py::object& positions, const py::object& rpys, int count) {
    const auto p = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(positions);
    const auto r = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(rpys);
    if (!p || !r || p.ndim() != 2 || p.shape(1) != 3 || r.ndim() != 2 || r.shape(1) != 3 || p.shape(0) != r.shape(0) ||
        p.shape(0) == 0 || count < 1)
      throw InputError("_time_cycles takes N x 3 positions and rpys (N > 0) and a count > 0", "ocmb.Controller");
    std::vector<Pose> poses(static_cast<size_t>(p.shape(0)));
    for (size_t i = 0; i < poses.size(); ++i) {
      const py::ssize_t k = static_cast<py::ssize_t>(i);
      poses[i].p_BP_B = Vector3d(p.at(k, 0), p.at(k, 1), p.at(k, 2));
      poses[i].rpy = Vector3d(r.at(k, 0), r.at(k, 1), r.at(k, 2)) * to_rad_;
    }
    volatile double sink = 0;  // keeps the loop from being optimised away
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) {
      controller_->SetPose(poses[static_cast<size_t>(i) % poses.size()]);
      sink = sink + controller_->Evaluate().command_map(0, 0);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return seconds / count * 1e6;
  }

  std::vector<std::string> TaskRows() const { return CoordinateNames(controller_->task_rows()); }
  const std::vector<std::string>& ActiveJoints() const { return active_; }
  const std::vector<std::string>& FaultNames() const { return faults_; }
  const std::string& length_unit() const { return length_unit_; }
  const std::string& angle_unit() const { return angle_unit_; }

 private:
  double to_rad_;
  std::string length_unit_, angle_unit_;
  std::unique_ptr<Controller> controller_;
  std::vector<std::string> active_, faults_;
  Pose pose_;
};

// ---------------------------------------------------------------- the module

PyObject* input_error = nullptr;  // ocmb.InputError, alive as long as the module

template <typename Class, typename Struct>
void Matrix(Class& c, const char* name, Eigen::MatrixXd Struct::*member, const char* doc) {
  c.def_property_readonly(
      name, [member](const Struct& s) -> const Eigen::MatrixXd& { return s.*member; },
      py::return_value_policy::reference_internal, doc);
}

template <typename Class, typename Struct>
void Vector(Class& c, const char* name, Eigen::VectorXd Struct::*member, const char* doc) {
  c.def_property_readonly(
      name, [member](const Struct& s) -> const Eigen::VectorXd& { return s.*member; },
      py::return_value_policy::reference_internal, doc);
}

void BindMechanism(py::module_& m) {
  py::class_<PyMechanism> c(m, "Mechanism",
                            "A mechanism loaded from a file (ocmb.load) or a string (ocmb.loads): its chains and "
                            "joints, units, task, named fault scenarios. Immutable; pass it to analyze, scan or "
                            "Controller.");
  c.def_property_readonly("name", [](const PyMechanism& p) { return p.loaded.mechanism.name; },
                          "The file's name: (or the file name when it has none).");
  c.def_readonly("source", &PyMechanism::source, "The path it was loaded from, or the name given to loads.");
  c.def_property_readonly("length_unit", [](const PyMechanism& p) { return p.loaded.mechanism.length_unit; },
                          "The file's length unit: m, mm or in.");
  c.def_property_readonly("angle_unit", [](const PyMechanism& p) { return p.loaded.angle_unit; },
                          "The file's angle unit: deg or rad (poses given to scan and Controller use it).");
  c.def_property_readonly("force_unit", [](const PyMechanism& p) { return p.loaded.mechanism.force_unit; },
                          "The file's force unit: N, kN or lbf.");
  c.def_property_readonly("is_hexapod", [](const PyMechanism& p) { return p.loaded.is_hexapod; },
                          "True for a file with a 'hexapod:' section (poses can be changed).");
  c.def_property_readonly("characteristic_length",
                          [](const PyMechanism& p) { return p.loaded.mechanism.characteristic_length; },
                          "L, in the length unit: lengths are divided by it for every rank decision.");
  c.def_property_readonly(
      "chains",
      [](const PyMechanism& p) {
        std::vector<std::string> out;
        for (const Chain& ch : p.loaded.mechanism.chains) out.push_back(ch.name);
        return out;
      },
      "Chain names in file order (the struts of a hexapod).");
  c.def_property_readonly(
      "joints",
      [](const PyMechanism& p) {
        py::dict out;
        for (const Chain& ch : p.loaded.mechanism.chains) {
          py::list joints;
          for (const Joint& j : ch.joints) joints.append(j.name);
          out[py::str(ch.name)] = joints;
        }
        return out;
      },
      "Joint names per chain, {chain: [joint, …]}; a fault names one as 'CHAIN-JOINT'.");
  c.def_property_readonly(
      "active_joints",
      [](const PyMechanism& p) {
        std::vector<std::string> out;
        for (const Chain& ch : p.loaded.mechanism.chains)
          for (const Joint& j : ch.joints)
            for (int a = 0; a < static_cast<int>(j.axes.size()); ++a)
              if (j.axes[static_cast<size_t>(a)].active) out.push_back(ch.name + "-" + j.AxisName(a));
        return out;
      },
      "The actuated one-axis joints, 'CHAIN-JOINT', in chain order (the rows of the nominal T).");
  c.def_property_readonly("task", [](const PyMechanism& p) { return CoordinateNames(p.loaded.mechanism.task_required); },
                          "The required task coordinates (rx ry rz x y z), empty when the file gives no task.");
  c.def_property_readonly(
      "scenarios",
      [](const PyMechanism& p) {
        py::dict out;
        for (const auto& [name, faults] : p.loaded.scenarios) {
          py::list names;
          for (const Fault& f : faults) names.append(FaultName(p.loaded.mechanism, f));
          out[py::str(name)] = names;
        }
        return out;
      },
      "The file's named fault sets, {name: [fault, …]} with canonical fault names, in file order.");
  c.def_property_readonly("warnings", [](const PyMechanism& p) { return p.loaded.warnings; },
                          "The loader's warnings, 'file:line:column: warning: …' (also issued as UserWarning).");
  c.def_property_readonly(
      "pose",
      [](const PyMechanism& p) -> py::object {
        if (!p.loaded.is_hexapod) return py::none();
        const double to_file = 1 / ToRad(p.loaded);
        const Vector3d position = p.loaded.pose.p_BP_B, rpy = p.loaded.pose.rpy * to_file;
        return py::make_tuple(position, rpy);
      },
      "Hexapods: the analysed payload pose (position, rpy) in the file's units; None for general chains.");
  c.def("__repr__", [](const PyMechanism& p) {
    return "<ocmb.Mechanism '" + p.loaded.mechanism.name + "': " + std::to_string(p.loaded.mechanism.chains.size()) +
           " chains, " + p.loaded.mechanism.length_unit + ">";
  });

  m.def("load", &Load, py::arg("path"),
        "Loads a mechanism file (YAML, or JSON when the name ends in .json; '-' reads standard input). "
        "Raises InputError with 'file:line:column: error: …' for bad input; warnings are issued as UserWarning.");
  m.def("loads", &Loads, py::arg("text"), py::kw_only(), py::arg("json") = false, py::arg("name") = "<string>",
        "Loads a mechanism from YAML text (JSON when json=True); error messages call it `name`.");
}

void BindAnalysis(py::module_& m) {
  py::class_<ManipulabilityRatios> mr(m, "Manipulability",
                                      "Products of the ellipsoids' semi-axes over nominal; 0 when unstable or the DOF drops.");
  mr.def_readonly("velocity_ratio", &ManipulabilityRatios::velocity_ratio, "Velocity ellipsoid over nominal.");
  mr.def_readonly("force_ratio", &ManipulabilityRatios::force_ratio,
                  "Force ellipsoid over nominal (1 / velocity_ratio); r of Ukidve, McInroy & Jafari for lost struts.");
  py::class_<Ellipsoid> e(m, "Ellipsoid",
                          "Semi-axes (descending) and principal directions (columns, dimensionless twists "
                          "[w; v/L]) of a velocity or force ellipsoid.");
  Vector(e, "semi_axes", &Ellipsoid::semi_axes, "Semi-axes, descending (dimensionless).");
  Matrix(e, "axes", &Ellipsoid::axes, "Principal directions, one column per semi-axis (6 x n).");
  Matrix(e, "unbounded_axes", &Ellipsoid::unbounded_axes,
         "Force ellipsoid: directions outside range(Jbar), held by the structure (6 x u).");

  py::class_<TaskResult> t(m, "Task", "The required task coordinates after the faults: rank of S Jbar, "
                                      "availability, semi-axes.");
  t.def_property_readonly("required", [](const TaskResult& r) { return CoordinateNames(r.required); },
                          "Required task coordinates (all six when the file gives no task).");
  t.def_readonly("given", &TaskResult::given, "True when the file names a task.");
  t.def_property_readonly("rank", [](const TaskResult& r) { return r.rank.rank; }, "rank S Jbar.");
  t.def_readonly("available", &TaskResult::available, "rank S Jbar = |required| (or the nominal DOF kept).");
  Vector(t, "semi_axes", &TaskResult::semi_axes, "Singular values of S Jbar (dimensionless).");
  Vector(t, "nominal_semi_axes", &TaskResult::nominal_semi_axes, "The same without faults.");
  Matrix(t, "axes", &TaskResult::axes, "Directions of the semi-axes in task coordinates (columns).");
  Vector(t, "semi_axes_physical", &TaskResult::semi_axes_physical,
         "Semi-axes in physical_unit (empty when rows or actuators mix units).");
  Vector(t, "nominal_semi_axes_physical", &TaskResult::nominal_semi_axes_physical, "The same without faults.");
  t.def_readonly("physical_unit", &TaskResult::physical_unit, "e.g. 'rad/in'; '' when not homogeneous.");
  t.def_readonly("manipulability", &TaskResult::manipulability, "Product of the semi-axes (dimensionless).");
  t.def_readonly("manipulability_ratio", &TaskResult::manipulability_ratio, "Over the nominal mechanism's.");

  py::class_<HexapodResult> h(m, "Hexapod", "Stewart-platform figures: inverse Jacobian M, ||M Jbar - T|| "
                                            "(paper eq. 32), strut lengths and stroke.");
  Matrix(h, "M", &HexapodResult::M, "Inverse Jacobian rows (eq. 29) of the still-actuated struts, file units.");
  h.def_readonly("residual_M_Jbar_minus_T", &HexapodResult::residual_M_Jbar_minus_T, "||M Jbar - T||_2 (eq. 32).");
  Vector(h, "strut_lengths", &HexapodResult::strut_lengths, "Strut lengths at the pose, length unit.");
  h.def_readonly("struts", &HexapodResult::strut_names, "Strut names, the entries of strut_lengths.");
  h.def_property_readonly(
      "within_stroke",
      [](const HexapodResult& r) -> py::object { return r.has_stroke ? py::object(py::bool_(r.within_stroke)) : py::object(py::none()); },
      "Every strut within its stroke at the pose; None when the file gives no stroke.");

  py::class_<CapacityResult> cap(m, "Capacity", "Capacity after faults (README 'Capacity after faults'), file "
                                                "units; a utilization no finite multiple reaches is inf.");
  cap.def_readonly("load", &CapacityResult::load, "The file gives a load (the load_* figures mean something).");
  cap.def_readonly("rates", &CapacityResult::rates, "The file gives task rates (the rate_* figures mean something).");
  cap.def_readonly("actuators", &CapacityResult::actuators, "Every nominal active joint: the forces' entries.");
  Vector(cap, "actuator_forces", &CapacityResult::actuator_forces,
         "tau = T Jbar^T f for the load (NaN: free or lost actuator, 0: stuck).");
  Vector(cap, "nominal_actuator_forces", &CapacityResult::nominal_actuator_forces, "The same without faults.");
  cap.def_readonly("load_utilization", &CapacityResult::load_utilization, "t* at the worst load vertex.");
  cap.def_readonly("nominal_load_utilization", &CapacityResult::nominal_load_utilization, "The same without faults.");
  cap.def_readonly("load_holds", &CapacityResult::load_holds, "t* <= 1 at every load vertex.");
  cap.def_readonly("load_along_unactuated_motion", &CapacityResult::load_along_unactuated_motion,
                   "Unstable and the load pushes along the free motion (eq. 13).");
  cap.def_property_readonly("worst_load_vertex", [](const CapacityResult& r) { return Eigen::VectorXd(r.worst_load_vertex); },
                            "The load w = [torque; force] at the worst vertex.");
  cap.def_readonly("limiting", &CapacityResult::limiting, "Actuators at their force limit there, 'NAME (max)'.");
  cap.def_readonly("rate_utilization", &CapacityResult::rate_utilization, "t* at the worst rate vertex.");
  cap.def_readonly("nominal_rate_utilization", &CapacityResult::nominal_rate_utilization, "The same without faults.");
  cap.def_readonly("rates_reached", &CapacityResult::rates_reached, "t* <= 1 at every rate vertex.");
  Vector(cap, "worst_rate_vertex", &CapacityResult::worst_rate_vertex, "Task rates at the worst vertex.");
  cap.def_readonly("rate_limiting", &CapacityResult::rate_limiting, "Actuators at their rate limit there.");

  py::class_<CountingEstimate> ce(m, "CountingEstimate", "The paper's section 3.3 counting estimate: stable when n >= m1 + m2.");
  ce.def_readonly("n", &CountingEstimate::n, "Redundant constraints with only the position failures applied.");
  ce.def_readonly("m1", &CountingEstimate::m1, "Active joints lost to torque failures and lost chains.");
  ce.def_readonly("m2", &CountingEstimate::m2, "Independent constraints the lost chains imposed.");
  ce.def_readonly("stable", &CountingEstimate::stable, "n >= m1 + m2.");

  py::class_<RankDecision> rd(m, "RankDecision", "One rank decision and its margin (relative singular values).");
  rd.def_readonly("what", &RankDecision::what, "What is decided, e.g. 'stability'.");
  rd.def_readonly("matrix", &RankDecision::matrix, "On which matrix, e.g. 'J_Tp*R(J_Cp)'.");
  rd.def_readonly("rank", &RankDecision::rank, "The decided rank.");
  rd.def_readonly("smallest_kept", &RankDecision::smallest_kept, "Relative; inf when the rank is 0.");
  rd.def_readonly("largest_dropped", &RankDecision::largest_dropped, "Relative; 0 at full rank.");
  static const std::string kBandDoc = "Within 1e" + std::to_string(static_cast<int>(std::lround(std::log10(kIllConditionedBand)))) + " x rank_tol of the threshold.";
  rd.def_readonly("ill_conditioned", &RankDecision::ill_conditioned, kBandDoc.c_str());
  rd.def("__repr__", [](const RankDecision& d) { return "<ocmb.RankDecision " + d.matrix + ": rank " + std::to_string(d.rank) + ">"; });

  py::class_<PyVerdict> v(m, "Verdict", "The fault-tolerance verdict with its reasons in words.");
  v.def_readonly("status", &PyVerdict::status, "'tolerated', 'not_tolerated' or 'indeterminate'.");
  v.def_readonly("tolerated", &PyVerdict::tolerated, "True only when status is 'tolerated'.");
  v.def_readonly("reasons", &PyVerdict::reasons, "One sentence per criterion checked, as the report lists them.");
  v.def("__repr__", [](const PyVerdict& x) { return "<ocmb.Verdict " + x.status + ">"; });

  py::class_<Analysis> a(m, "Analysis",
                         "One mechanism and fault set analysed (ocmb.analyze): DOF, T, Jbar, ellipsoids, internal "
                         "force, task, hexapod figures, rank margins, verdict. Matrices are read-only numpy arrays; "
                         "T and Jbar are in file units (angles in rad), ellipsoids dimensionless. to_dict() is the "
                         "JSON report.");
  a.def_readonly("mechanism", &Analysis::mechanism, "The mechanism's name.");
  a.def_readonly("length_unit", &Analysis::length_unit, "The file's length unit.");
  a.def_readonly("force_unit", &Analysis::force_unit, "The file's force unit.");
  a.def_readonly("faults", &Analysis::faults, "The fault set, canonical names.");
  a.def_readonly("characteristic_length", &Analysis::characteristic_length, "L, length unit.");
  a.def_readonly("rank_tol", &Analysis::rank_tol, "The relative tolerance of every rank decision.");
  a.def_readonly("method", &Analysis::method, "'fast' or 'dense'.");
  a.def_readonly("joints", &Analysis::joints, "One-axis joints of the present chains.");
  a.def_readonly("active", &Analysis::active, "Active one-axis joints (stuck actuators included).");
  a.def_readonly("passive", &Analysis::passive, "Passive one-axis joints.");
  a.def_readonly("constraints", &Analysis::constraints, "Rows of J_C.");
  a.def_readonly("stable", &Analysis::stable, "No task motion with the actuators locked.");
  a.def_readonly("dof", &Analysis::dof, "rank Jbar: the actuated degrees of freedom.");
  a.def_readonly("nominal_dof", &Analysis::nominal_dof, "The DOF without faults.");
  a.def_readonly("redundant_constraints", &Analysis::redundant_constraints, "Active joints minus columns of T.");
  a.def_readonly("case_number", &Analysis::case_number, "1: the actuators are unconstrained (T = I), 2: otherwise.");
  a.def_readonly("active_joints", &Analysis::active_names, "The rows of T.");
  Matrix(a, "T", &Analysis::T_file, "theta_a = T theta_bar (n_a x n_bar, orthonormal columns), file units.");
  Matrix(a, "T_projector", &Analysis::T_projector, "T T^T: basis-free.");
  Matrix(a, "Jbar", &Analysis::Jbar_file, "V = Jbar theta_bar (6 x n_bar; rows rx ry rz in rad, x y z in length).");
  a.def_readonly("velocity_ellipsoid", &Analysis::velocity, "Velocity ellipsoid {Jbar q : |q| = 1}, dimensionless.");
  a.def_readonly("force_ellipsoid", &Analysis::force, "Force ellipsoid, dimensionless.");
  a.def_readonly("manipulability", &Analysis::manipulability,
                 "The whole ellipsoids over nominal (Manipulability; README \"Designing for fault tolerance\").");
  a.def_property_readonly(
      "unactuated_task_motion", [](const Analysis& x) -> const Eigen::MatrixXd& { return x.dimensionless.unactuated_task_motion; },
      py::return_value_policy::reference_internal,
      "Orthonormal dimensionless twists that move with the actuators locked (6 x r; empty when stable).");
  Matrix(a, "lost_motion", &Analysis::lost_motion, "Nominal mobility the faults took away (dimensionless twists, columns).");
  a.def_readonly("internal_redundant_dimension", &Analysis::internal_redundant_dimension,
                 "Redundant internal force directions.");
  a.def_readonly("internal_dependent_dimension", &Analysis::internal_dependent_dimension, "dim N(J_C^T).");
  Matrix(a, "actuator_null_directions", &Analysis::actuator_null_directions,
         "tau_eta directions (n_a x redundant), file units: torques that only make the chains fight.");
  a.def_readonly("internal_force_resolvable", &Analysis::internal_force_resolvable, "N(J_C^T) = {0}.");
  a.def_readonly("task", &Analysis::task, "The task figures (Task).");
  a.def_property_readonly(
      "hexapod", [](const Analysis& x) -> const HexapodResult* { return x.hexapod ? &*x.hexapod : nullptr; },
      py::return_value_policy::reference_internal, "Hexapod figures (Hexapod), None for general chains.");
  a.def_property_readonly(
      "M", [](const Analysis& x) -> py::object {
        if (!x.hexapod) return py::none();
        return py::cast(x.hexapod->M);
      },
      "Hexapods: the inverse Jacobian (hexapod.M), None otherwise.");
  a.def_readonly("rank_margins", &Analysis::rank_margins, "Every rank decision with its margin (RankDecision).");
  a.def_readonly("ill_conditioned", &Analysis::ill_conditioned, "A decision behind the verdict is fragile.");
  a.def_property_readonly(
      "capacity", [](const Analysis& x) -> const CapacityResult* { return x.capacity ? &*x.capacity : nullptr; },
      py::return_value_policy::reference_internal,
      "Capacity figures (Capacity) when the file gives a load or task rates, else None.");
  a.def_readonly("counting_estimate", &Analysis::counting, "The paper's counting estimate (CountingEstimate).");
  a.def_property_readonly(
      "verdict",
      [](const Analysis& x) { return PyVerdict{ToString(x.verdict.status), x.verdict.tolerated(), io::VerdictReasons(x)}; },
      "The verdict (Verdict): status, tolerated, reasons in words.");
  a.def("to_dict", [](const Analysis& x) { return ToPython(io::ReportTree(x)); },
        "The JSON report (`ocmb analyze … --format json`) as a dict, equal to json.loads of it.");
  a.def("__repr__", [](const Analysis& x) {
    std::string faults;
    for (const std::string& f : x.faults) faults += (faults.empty() ? "" : ", ") + f;
    return "<ocmb.Analysis '" + x.mechanism + "' faults=[" + faults + "] dof=" + std::to_string(x.dof) +
           " verdict=" + ToString(x.verdict.status) + ">";
  });

  m.def("analyze", &AnalyzeFaults, py::arg("mechanism"), py::arg("faults") = py::none(), py::kw_only(),
        py::arg("scenarios") = py::none(), py::arg("rank_tol") = kDefaultRankTol, py::arg("method") = "fast",
        "Analyses the mechanism with the faults (a list of fault strings, e.g. ['strut4-top', 'strut2-actuator:torque'], "
        "or one comma-separated string) and the named scenarios of its file, as `ocmb analyze --fail … --scenario …`. "
        "method: 'fast' or 'dense'. Raises InputError for an unknown or contradictory fault.");
  m.def("scan", &ScanMechanism, py::arg("mechanism"), py::kw_only(),
        py::arg("kinds") = py::make_tuple("stuck", "torque", "lost"), py::arg("max_faults") = ScanOptions{}.max_faults,
        py::arg("only") = py::tuple(), py::arg("granularity") = "joint", py::arg("poses") = py::none(),
        py::arg("threads") = 0, py::arg("method") = "fast", py::arg("rank_tol") = kDefaultRankTol,
        "Every combination of up to max_faults faults: the scan report (`ocmb scan … --format json`) as a dict. "
        "only: globs on fault names; granularity: 'joint' or 'axis'; poses (hexapods): a list of (position, rpy) "
        "in the file's units, or a number N of workspace poses sampled within the stroke; threads: 0 = all cores.");
}

void BindController(py::module_& m) {
  py::class_<CycleMaps> maps(m, "CycleMaps",
                             "One cycle's maps in file units (angles in rad): theta_a = T theta_bar, V = Jbar "
                             "theta_bar, command_map = T (S Jbar)^+ (actuator rates for task rates), M (hexapods).");
  maps.def_readonly("stable", &CycleMaps::stable, "No task motion with the actuators locked.");
  maps.def_readonly("dof", &CycleMaps::dof, "rank Jbar.");
  maps.def_readonly("task_rank", &CycleMaps::task_rank, "rank S Jbar.");
  maps.def_property_readonly("status", [](const CycleMaps& c) { return ToString(c.status); },
                             "Kinematic verdict (without stroke, load or rates): 'tolerated', 'not_tolerated' or "
                             "'indeterminate'.");
  Matrix(maps, "T", &CycleMaps::T_file, "n_a x n_bar, orthonormal columns; rows: Controller.active_joints.");
  Matrix(maps, "Jbar", &CycleMaps::Jbar_file, "6 x n_bar; rows rx ry rz (rad) x y z (length unit).");
  Matrix(maps, "SJbar", &CycleMaps::SJbar_file, "The task rows of Jbar, in Controller.task_rows order.");
  Matrix(maps, "command_map", &CycleMaps::command_map,
         "T (S Jbar)^+: n_a x |task_rows|, theta_dot_a = command_map @ x_dot.");
  maps.def_property_readonly(
      "M", [](const CycleMaps& c) -> py::object {
        if (c.M.size() == 0) return py::none();
        return py::cast(c.M);
      },
      "Hexapods: inverse Jacobian rows (eq. 29) of the active struts, T's row order (M @ Jbar == T, eq. 32); None "
      "otherwise.");
  maps.def("__repr__", [](const CycleMaps& c) {
    return "<ocmb.CycleMaps dof=" + std::to_string(c.dof) + " task_rank=" + std::to_string(c.task_rank) + " " +
           ToString(c.status) + ">";
  });

  py::class_<PyController> c(m, "Controller",
                             "Per control cycle after faults (ocmb::Controller): the model stays, the pose moves. "
                             "c.set_pose(position, rpy) then c.evaluate(), or c.cycle(position, rpy) for the "
                             "command map alone. Poses are in the file's units (length unit; rpy in its angle unit).");
  c.def(py::init<const PyMechanism&, const py::object&, const py::object&, const py::object&, double>(),
        py::arg("mechanism"), py::arg("faults") = py::none(), py::kw_only(), py::arg("scenarios") = py::none(),
        py::arg("task_rows") = py::none(), py::arg("rank_tol") = kDefaultRankTol,
        "task_rows: task coordinates (e.g. ['rx', 'ry']) in the order the command map's columns take; None: the "
        "file's task, or all six. Raises InputError for bad faults or rows.");
  c.def("set_pose", &PyController::SetPose, py::arg("position"), py::arg("rpy"),
        "Hexapods: moves the payload to position (length unit) and rpy (fixed-axis roll, "
        "pitch, yaw in the file's angle unit), in place. Raises InputError for a general mechanism.");
  c.def("evaluate", &PyController::Evaluate,
        "The maps at the current pose (a copy: it stays valid after the next cycle).");
  c.def("cycle", &PyController::Cycle, py::arg("position"), py::arg("rpy"),
        "set_pose then evaluate, returning only the command map "
        "T (S Jbar)^+ (a new n_a x |task_rows| array): the lean call of a control loop.");
  c.def("_time_cycles", &PyController::TimeCycles, py::arg("positions"), py::arg("rpys"), py::arg("count"),
        "Mean microseconds of `count` set_pose + evaluate cycles through the poses (N x 3 positions and rpys, file "
        "units) run in C++: scripts/bench-python subtracts it from the same cycles called from Python.");
  c.def_property_readonly("task_rows", &PyController::TaskRows, "The command map's columns, task coordinate names.");
  c.def_property_readonly("active_joints", &PyController::ActiveJoints, "The rows of T and of the command map.");
  c.def_property_readonly("faults", &PyController::FaultNames, "The fault set, canonical names.");
  c.def_property_readonly("length_unit", &PyController::length_unit, "Unit of positions.");
  c.def_property_readonly("angle_unit", &PyController::angle_unit, "Unit of rpy.");
}

}  // namespace

void DefineModule(py::module_& m) {
  m.doc() =
      "ocmb: over-constrained multibody analysis and fault tolerance (Yi, McInroy & Chen).\n\n"
      "load/loads a mechanism file, analyze a fault set (numpy arrays; to_dict() is the JSON report), scan every "
      "fault set up to a size (the scan report as a dict), Controller for per-cycle maps. Bad input raises "
      "InputError with the command line's 'file:line:column: error: …' message.";
  m.attr("__version__") = OCMB_VERSION;

  input_error = PyErr_NewExceptionWithDoc(
      "ocmb.InputError",
      "Bad input (a mechanism file, a fault name, an option): str(e) is 'file:line:column: error: …', the "
      "message the command line prints. A subclass of ValueError.",
      PyExc_ValueError, nullptr);
  if (input_error == nullptr) throw py::error_already_set();
  m.add_object("InputError", py::handle(input_error));  // steals nothing: the module and the static keep a reference
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error, e.Formatted().c_str());
    }
  });

  BindMechanism(m);
  BindAnalysis(m);
  BindController(m);
}

}  // namespace ocmb::python

PYBIND11_MODULE(ocmb, m) { ocmb::python::DefineModule(m); }
