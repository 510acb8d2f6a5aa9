// ocmb.Controller over ocmb::Controller (the model stays, the pose moves: one
// call per control cycle) and CycleMaps, one cycle's maps.
#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "conversions.hpp"
#include "ocmb/control/controller.hpp"
#include "ocmb/error.hpp"
#include "ocmb/model/fault.hpp"

namespace ocmb::python {

namespace {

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

void BindCycleMaps(py::module_& m) {
  py::class_<CycleMaps> maps(m, "CycleMaps",
                             "One cycle's maps in file units (angles in rad): theta_a = T theta_bar, V = Jbar "
                             "theta_bar, command_map = T (S Jbar)^+ (actuator rates for task rates), M (hexapods).");
  maps.def_readonly("stable", &CycleMaps::stable, "No task motion with the actuators locked.");
  maps.def_readonly("dof", &CycleMaps::dof, "rank Jbar.");
  maps.def_readonly("task_rank", &CycleMaps::task_rank, "rank S Jbar.");
  maps.def_property_readonly("status", [](const CycleMaps& c) { return ToString(c.status); },
                             "The verdict at the current pose, as ocmb analyze decides it (the stroke, and the "
                             "file's load and rates when it gives them): 'tolerated', 'not_tolerated' or "
                             "'indeterminate'.");
  maps.def_property_readonly(
      "within_stroke",
      [](const CycleMaps& c) -> py::object { return c.within_stroke ? py::object(py::bool_(*c.within_stroke)) : py::object(py::none()); },
      "Every strut within its stroke at the pose; None when the file gives no stroke.");
  maps.def_readonly("load_utilization", &CycleMaps::load_utilization,
                    "Share of the actuator limits the worst load vertex needs (inf: unbounded); 0 when not judged.");
  maps.def_readonly("rate_utilization", &CycleMaps::rate_utilization,
                    "The same for the task rates (judged when the controller's task rows are the file's task).");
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
}

}  // namespace

void ExposeController(py::module_& m) {
  BindCycleMaps(m);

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

}  // namespace ocmb::python
