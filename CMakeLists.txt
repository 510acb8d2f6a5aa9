cmake_minimum_required(VERSION 3.20)
project(ocmb VERSION 0.4.0 LANGUAGES CXX)

set(CMAKE_CXX_EXTENSIONS OFF)  # -std=c++17, not gnu++17; the standard itself is ocmb_core's (below)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

include(CMakeDependentOption)
# A library-only build (the core and io libraries, their headers and CMake config):
# -DOCMB_BUILD_CLI=OFF, which needs neither CLI11 nor NLopt and turns the tests off.
option(OCMB_BUILD_CLI "Build the executable ocmb (needs CLI11 and NLopt) besides the libraries" ON)
cmake_dependent_option(OCMB_BUILD_TESTS "Build the tests (needs Catch2 and Google Benchmark: scripts/setup --tests)" ON
                       "OCMB_BUILD_CLI" OFF)
option(OCMB_CCACHE "Compile through ccache when it is installed (cache in the user's cache folder)" ON)
option(OCMB_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(OCMB_FUZZ "Build the libFuzzer targets in tests/fuzz (needs CMAKE_CXX_COMPILER=clang++)" OFF)
if(OCMB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
endif()

# A second build of the same sources (a clean clone in another folder, CI) is
# then mostly cache hits: paths under the source folder are hashed relative to
# it (CCACHE_BASEDIR) and the working directory is left out of the hash
# (CCACHE_NOHASHDIR; it only names the folder in debug information). Set before
# any target, whose launcher property it initialises.
if(OCMB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(OCMB_CCACHE_PROGRAM ccache)
  if(OCMB_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
        ${OCMB_CCACHE_PROGRAM})
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# COIN-OR CLP (Debian coinor-libclp-dev): the capacity gauges' linear programme
# beyond the facet enumeration's reach. No CMake config ships with it.
find_path(OCMB_CLP_INCLUDE_DIR ClpSimplex.hpp PATH_SUFFIXES coin REQUIRED)
find_library(OCMB_CLP_LIBRARY Clp REQUIRED)
find_library(OCMB_COINUTILS_LIBRARY CoinUtils REQUIRED)
# LAPACK (Debian liblapack-dev): the dense path's SVD, dgesvd (linalg.cpp says why).
find_library(OCMB_LAPACK_LIBRARY lapack REQUIRED)

set(OCMB_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# The rooms, bottom to top (tests/layout/include_graph.py keeps the order): shared
# internals, the mathematics (Eigen only), the file formats, then design, the
# importer and the command line, which only the executable needs.
add_subdirectory(src/common)
add_subdirectory(src/core)
add_subdirectory(src/io)
if(OCMB_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  # Debian's libnlopt-cxx-dev ships the config of NLopt::nlopt_cxx (libnlopt-dev: NLopt::nlopt).
  find_package(NLopt CONFIG REQUIRED)
  # The importer of SDFormat and MJCF models (src/import/CMakeLists.txt says when it is built).
  set(OCMB_IMPORT AUTO CACHE STRING "Build the SDFormat/MJCF importer: AUTO (when its libraries are found), ON, OFF")
  set_property(CACHE OCMB_IMPORT PROPERTY STRINGS AUTO ON OFF)
  if(NOT OCMB_IMPORT STREQUAL "OFF")
    find_package(sdformat12 QUIET)
    find_path(OCMB_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
    find_library(OCMB_MUJOCO_LIBRARY NAMES mujoco)
  endif()
  add_subdirectory(src/design)
  add_subdirectory(src/import)
  add_subdirectory(src/cli)
endif()

# --- python: the module `ocmb` (python/, docs/python.md), when pybind11 is found ---
option(OCMB_PYTHON "Build the Python module ocmb when pybind11 (Debian pybind11-dev, python3-dev) is found" ON)
# The interpreter of the module and of the tests' scripts: by default Debian's, where
# python3-numpy, python3-scipy and python3-pytest live (-DPython_EXECUTABLE=… for another).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
if(OCMB_PYTHON AND NOT OCMB_SANITIZE)  # an instrumented module would need an instrumented Python
  add_subdirectory(python)
endif()

# --- install: the libraries, their headers and the exported CMake config ------
include(cmake/install.cmake)
include(cmake/manual.cmake)  # the man page and shell completion, from the command line's definitions

if(OCMB_BUILD_TESTS)
  # Test-only packages: scripts/ocmb configures with the tests off and does not install them.
  find_package(Catch2 2 QUIET)
  find_package(benchmark QUIET)
  if(NOT Catch2_FOUND OR NOT benchmark_FOUND)
    message(FATAL_ERROR "the tests need Catch2 2 and Google Benchmark (Debian catch2, libbenchmark-dev): "
                        "run scripts/setup --tests, or configure with -DOCMB_BUILD_TESTS=OFF")
  endif()
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(examples)
  if(OCMB_SANITIZE AND TARGET ocmb_bench)
    # Google Benchmark is not part of the sanitized test run.
    set_target_properties(ocmb_bench PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endif()
if(OCMB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
