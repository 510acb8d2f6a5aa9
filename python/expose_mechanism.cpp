// The Python class Mechanism (a loaded file: names, units, task, scenarios,
// pose) and ocmb.load / ocmb.loads, the loader's warnings issued as UserWarning.
#include <string>
#include <vector>

#include "bindings.hpp"
#include "conversions.hpp"
#include "ocmb/model/fault.hpp"

namespace ocmb::python {

namespace {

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

// The file's name, the units and the scale of rank decisions.
void BindMechanismUnits(py::class_<PyMechanism>& c) {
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
}

// The chains and joints as faults name them.
void BindMechanismNames(py::class_<PyMechanism>& c) {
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
}

// What the file adds to the structure: task, scenarios, warnings, the analysed pose.
void BindMechanismFileData(py::class_<PyMechanism>& c) {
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
           " chains, lengths in " + p.loaded.mechanism.length_unit + ">";
  });
}

}  // namespace

void ExposeMechanism(py::module_& m) {
  py::class_<PyMechanism> c(m, "Mechanism",
                            "A mechanism loaded from a file (ocmb.load) or a string (ocmb.loads): its chains and "
                            "joints, units, task, named fault scenarios. Immutable; pass it to analyze, scan or "
                            "Controller.");
  BindMechanismUnits(c);
  BindMechanismNames(c);
  BindMechanismFileData(c);

  m.def("load", &Load, py::arg("path"),
        "Loads a mechanism file (YAML, or JSON when the name ends in .json; '-' reads standard input). "
        "Raises InputError with 'file:line:column: error: …' for bad input; warnings are issued as UserWarning.");
  m.def("loads", &Loads, py::arg("text"), py::kw_only(), py::arg("json") = false, py::arg("name") = "<string>",
        "Loads a mechanism from YAML text (JSON when json=True); error messages call it `name`.");
}

}  // namespace ocmb::python
