# The Python module `ocmb` (docs/python.md), when pybind11 and the Python headers
# are found: one native module, built into <build>/python so that scripts/python
# (PYTHONPATH=<build>/python) imports it without installing. One file per
# concept (module.cpp, expose_*.cpp; bindings.hpp declares them).
find_package(Python 3 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(NOT pybind11_FOUND)
  if(OCMB_BUILD_TESTS)
    message(FATAL_ERROR "the tests need the Python module: pybind11 or the Python headers are missing "
                        "(scripts/setup --tests installs pybind11-dev python3-dev), or configure with -DOCMB_PYTHON=OFF")
  endif()
  message(STATUS "pybind11 or the Python headers not found: the Python module is not built "
                 "(apt-get install pybind11-dev python3-dev)")
  return()
endif()
pybind11_add_module(ocmb_python MODULE NO_EXTRAS  # no LTO: the libraries are not LTO objects
  module.cpp conversions.cpp expose_mechanism.cpp expose_analysis.cpp expose_scan.cpp expose_controller.cpp)
set_target_properties(ocmb_python PROPERTIES OUTPUT_NAME ocmb
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(ocmb_python PRIVATE ocmb_io ocmb_common)  # "common/number_text.hpp"
target_compile_options(ocmb_python PRIVATE ${OCMB_WARNINGS})
# One compilation for the six files (a unity build): pybind11's and Eigen's
# headers are most of each file's compile time. Private names stay unique across them.
set_target_properties(ocmb_python PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
# The static libraries go into a shared object.
set_target_properties(ocmb_core ocmb_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
