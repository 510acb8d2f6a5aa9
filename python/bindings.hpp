#pragma once
// Internal to the Python module `ocmb` (python/*.cpp): the pybind11 headers
// every file includes (the type casters must be the same in each), the loaded
// mechanism they share, and one Expose function per concept, called by
// module.cpp in this order (a signature names only classes exposed before it).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "ocmb/io/load/load.hpp"

namespace ocmb::python {

namespace py = pybind11;

/// A loaded mechanism file (io::LoadedMechanism) and what error messages call it.
struct PyMechanism {
  io::LoadedMechanism loaded;
  std::string source;
};

/// Mechanism, load, loads (expose_mechanism.cpp).
void ExposeMechanism(py::module_& m);
/// The result classes and analyze (expose_analysis.cpp).
void ExposeAnalysis(py::module_& m);
/// scan (expose_scan.cpp).
void ExposeScan(py::module_& m);
/// CycleMaps and Controller (expose_controller.cpp).
void ExposeController(py::module_& m);

}  // namespace ocmb::python
