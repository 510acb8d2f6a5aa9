// The Python module `ocmb` (docs/python.md): load a mechanism file, analyse a
// fault set (matrices as numpy arrays, `to_dict()` equal to the JSON report),
// scan fault sets (the scan report as a dict) and a per-cycle Controller over
// ocmb::Controller. Bad input raises ocmb.InputError with the CLI's
// `file:line:column: error: …` message; any other C++ exception becomes a
// Python exception (RuntimeError), never a crash.
//
// One file per concept (as Pinocchio's bindings/python/**/expose-*.cpp): here
// the module, its docstring, __version__ and InputError with its translator;
// the classes and functions in expose_mechanism.cpp, expose_analysis.cpp,
// expose_scan.cpp and expose_controller.cpp (declared in bindings.hpp); the
// values they share in conversions.cpp.
#include <exception>

#include "bindings.hpp"
#include "ocmb/error.hpp"
#include "ocmb/version.hpp"

namespace ocmb::python {

namespace {

PyObject* input_error = nullptr;  // ocmb.InputError, alive as long as the module

}  // namespace

void DefineModule(py::module_& m) {
  m.doc() =
      "ocmb: over-constrained multibody analysis and fault tolerance (Yi, McInroy & Chen).\n\n"
      "load/loads a mechanism file, analyze a fault set (numpy arrays; to_dict() is the JSON report), scan every "
      "fault set up to a size (the scan report as a dict), Controller for per-cycle maps. Bad input raises "
      "InputError with the command line's 'file:line:column: error: …' message.";
  m.attr("__version__") = ocmb::kVersion;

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

  ExposeMechanism(m);
  ExposeAnalysis(m);
  ExposeScan(m);
  ExposeController(m);
}

}  // namespace ocmb::python

PYBIND11_MODULE(ocmb, m) { ocmb::python::DefineModule(m); }
