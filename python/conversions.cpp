#include "conversions.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "ocmb/error.hpp"
#include "ocmb/model/mechanism.hpp"
#include "ocmb/units.hpp"

namespace ocmb::python {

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

std::vector<std::string> SplitItems(const std::vector<std::string>& values) {
  std::vector<std::string> out;
  for (const std::string& text : values)
    for (std::string& item : SplitList(text)) out.push_back(std::move(item));
  return out;
}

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

}  // namespace ocmb::python
