#pragma once
// Python values to and from ocmb's (internal to the module): a JSON tree as
// Python objects, lists of names, 3-vectors, new arrays, read-only matrix and
// vector properties, and the arguments analyze, scan and Controller share.
#include <nlohmann/json.hpp>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "ocmb/kinematics/kinematics.hpp"
#include "ocmb/model/fault.hpp"

namespace ocmb::python {

/// A JSON tree as Python objects: objects → dict (key order kept), arrays → list,
/// a non-finite number → None (as the JSON text writes it).
py::object ToPython(const nlohmann::ordered_json& j);

/// None → {}, a string → {it}, any other iterable → its items, each a string.
std::vector<std::string> StringList(const py::handle& value, const char* what);

/// The comma-separated items of every string (SplitList: the CLI's --kinds and --only).
std::vector<std::string> SplitItems(const std::vector<std::string>& values);

/// Three finite numbers from a tuple or list (the fast path of a control loop) or anything numpy reads.
Vector3d ReadVector3(const py::handle& value, const char* what, const char* where);

/// Radians per angle unit of the mechanism's file.
double ToRad(const io::LoadedMechanism& m);

/// A matrix as a new numpy array (C order): what Python code keeps after the next cycle.
py::array_t<double> NewArray(const Eigen::MatrixXd& M);

/// Task coordinate names (rx ry rz x y z) of row indices.
std::vector<std::string> CoordinateNames(const std::vector<int>& rows);

/// A read-only matrix property `name` of `member`, a view into its owner (no copy).
template <typename Class, typename Struct>
void Matrix(Class& c, const char* name, Eigen::MatrixXd Struct::*member, const char* doc) {
  c.def_property_readonly(
      name, [member](const Struct& s) -> const Eigen::MatrixXd& { return s.*member; },
      py::return_value_policy::reference_internal, doc);
}

/// The same for a vector.
template <typename Class, typename Struct>
void Vector(Class& c, const char* name, Eigen::VectorXd Struct::*member, const char* doc) {
  c.def_property_readonly(
      name, [member](const Struct& s) -> const Eigen::VectorXd& { return s.*member; },
      py::return_value_policy::reference_internal, doc);
}

// ------------------------------------------------------------------ arguments

/// The fault set of scenario names then fault items (io::AssembleFaultSet, as the
/// command line's), errors located at `where`.
FaultSet Faults(const io::LoadedMechanism& loaded, const py::handle& faults, const py::handle& scenarios,
                const std::string& where);

/// Options of rank_tol and method ('fast' or 'dense'); InputError at `where` when either is invalid.
Options AnalysisOptions(double rank_tol, const std::string& method, const std::string& where);

}  // namespace ocmb::python
