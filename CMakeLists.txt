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

# --- core: the mathematics, Eigen only, no I/O ---------------------------------
add_library(ocmb_core
  src/core/error.cpp
  src/core/analysis.cpp
  # kinematics/: the mechanism, chain Jacobians, the dense and fast paths, small QR/SVD
  src/core/kinematics/linalg.cpp
  src/core/kinematics/manipulability.cpp
  src/core/kinematics/mechanism.cpp
  src/core/kinematics/hexapod.cpp
  src/core/kinematics/kinematics.cpp
  src/core/kinematics/fast.cpp
  src/core/kinematics/fast_evaluate.cpp
  src/core/kinematics/fast_chains.cpp
  src/core/kinematics/small_svd.cpp
  src/core/kinematics/strut_basis.cpp
  # faults/: faults, the task reference, the verdict, scans
  src/core/faults/exact_sum.cpp
  src/core/faults/fault.cpp
  src/core/faults/task.cpp
  src/core/faults/verdict.cpp
  src/core/faults/scan.cpp
  src/core/faults/scan_merge.cpp
  src/core/faults/reliability.cpp
  # capacity/: static forces, capacity after faults, its slices
  src/core/capacity/statics.cpp
  src/core/capacity/capacity.cpp
  src/core/capacity/gauge_lp.cpp
  src/core/capacity/capacity_slice.cpp
  # workspace/: maps over poses, certified boxes of poses
  src/core/workspace/workspace_map.cpp
  src/core/workspace/certify.cpp
  src/core/workspace/certify_bound.cpp
  # control/: the per-cycle controller, tracking
  src/core/control/controller.cpp
  src/core/control/track.cpp)
# The small files, whose compile time is mostly Eigen's headers, in one batch
# (a unity build, as ocmb_io below); the large ones, with the hot paths, alone.
set_source_files_properties(src/core/error.cpp src/core/faults/exact_sum.cpp src/core/kinematics/manipulability.cpp
  src/core/kinematics/mechanism.cpp src/core/kinematics/hexapod.cpp src/core/faults/fault.cpp
  src/core/kinematics/strut_basis.cpp src/core/capacity/capacity_slice.cpp src/core/capacity/statics.cpp
  src/core/faults/verdict.cpp src/core/faults/scan.cpp src/core/faults/scan_merge.cpp src/core/faults/task.cpp src/core/workspace/workspace_map.cpp
  PROPERTIES UNITY_GROUP core_small)
set_target_properties(ocmb_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
add_library(ocmb::core ALIAS ocmb_core)
set_target_properties(ocmb_core PROPERTIES EXPORT_NAME core OUTPUT_NAME ocmb_core)
target_include_directories(ocmb_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/core)  # internal headers across the core's folders
target_link_libraries(ocmb_core PUBLIC Eigen3::Eigen Threads::Threads
                      PRIVATE ${OCMB_CLP_LIBRARY} ${OCMB_COINUTILS_LIBRARY} ${OCMB_LAPACK_LIBRARY})
target_include_directories(ocmb_core SYSTEM PRIVATE ${OCMB_CLP_INCLUDE_DIR})
target_compile_options(ocmb_core PRIVATE ${OCMB_WARNINGS})
# One analysis with its report's figures, and the tracking of a path, run once a
# command, not per fault set: -O1, as io (the first build's time, docs/installation.md).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set_source_files_properties(src/core/analysis.cpp src/core/control/track.cpp PROPERTIES COMPILE_OPTIONS -O1)
endif()
target_compile_features(ocmb_core PUBLIC cxx_std_17)
# ocmb/version.hpp (ocmb::kVersion), generated from the project's version into the build tree.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/ocmb/version.hpp @ONLY)
target_include_directories(ocmb_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>)
if(OCMB_SANITIZE)
  # A sanitized static library needs the sanitizer runtimes wherever it is linked (tests/install).
  target_link_options(ocmb_core INTERFACE -fsanitize=address,undefined)
endif()

# --- io: mechanism files and reports -------------------------------------------
add_library(ocmb_io
  src/io/yaml_node.cpp
  src/io/capacity_svg.cpp
  src/io/certify_report.cpp
  src/io/certify_svg.cpp
  src/io/diff.cpp
  src/io/fault_sets.cpp
  src/io/html_report.cpp
  src/io/load.cpp
  src/io/load_chains.cpp
  src/io/load_hexapod.cpp
  src/io/load_reliability.cpp
  src/io/load_source.cpp
  src/io/map_report.cpp
  src/io/map_svg.cpp
  src/io/mechanism_svg.cpp
  src/io/report_json.cpp
  src/io/report_text.cpp
  src/io/report_yaml.cpp
  src/io/reliability_report.cpp
  src/io/reliability_svg.cpp
  src/io/scan_report.cpp
  src/io/scan_shards.cpp
  src/io/scan_svg.cpp
  src/io/svg.cpp
  src/io/mechanism_edit.cpp
  src/io/read.cpp
  src/io/track_report.cpp
  src/io/verdict_text.cpp)
add_library(ocmb::io ALIAS ocmb_io)
set_target_properties(ocmb_io PROPERTIES EXPORT_NAME io OUTPUT_NAME ocmb_io)
target_include_directories(ocmb_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/core)  # internal headers shared with the core (names.hpp)
target_link_libraries(ocmb_io PUBLIC ocmb_core nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
target_compile_options(ocmb_io PRIVATE ${OCMB_WARNINGS})
# The file readers and writers and the command line are off the hot path: -O1
# instead of Release's -O3 compiles them faster (the first run builds them).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(ocmb_io PRIVATE -O1)
endif()
# Compiled in batches of files (a unity build): the shared headers (Eigen,
# nlohmann-json, CLI11, about 5 s a file) are then compiled once per batch.
set_target_properties(ocmb_io PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)

# --- design and the executable: not in a library-only build (OCMB_BUILD_CLI=OFF) ---
if(OCMB_BUILD_CLI)
find_package(CLI11 REQUIRED)
# design: `ocmb optimize` (docs/optimize.md), NLopt.
# Debian's libnlopt-cxx-dev ships the config of NLopt::nlopt_cxx (libnlopt-dev: NLopt::nlopt).
find_package(NLopt CONFIG REQUIRED)
add_library(ocmb_design STATIC src/design/design_problem.cpp src/design/optimize.cpp)
target_include_directories(ocmb_design PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/design PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/core)
if(TARGET NLopt::nlopt_cxx)
  target_link_libraries(ocmb_design PUBLIC ocmb_core PRIVATE NLopt::nlopt_cxx)
else()
  target_link_libraries(ocmb_design PUBLIC ocmb_core PRIVATE NLopt::nlopt)
endif()
target_compile_options(ocmb_design PRIVATE ${OCMB_WARNINGS})

# The executable: one file per subcommand.
add_executable(ocmb
  src/cli/main.cpp
  src/cli/common.cpp
  src/cli/diff.cpp
  src/cli/draw.cpp
  src/cli/map.cpp
  src/cli/certify.cpp
  src/cli/analyze.cpp
  src/cli/validate.cpp
  src/cli/scan.cpp
  src/cli/reliability.cpp
  src/cli/scan_args.cpp
  src/cli/progress.cpp
  src/cli/interrupt.cpp
  src/cli/merge.cpp
  src/cli/plot.cpp
  src/cli/report.cpp
  src/cli/track.cpp
  src/cli/track_args.cpp
  src/cli/optimize.cpp
  src/cli/import.cpp
  src/cli/command_tree.cpp
  src/cli/cmd_completion.cpp
  src/cli/cmd_man.cpp)
target_link_libraries(ocmb PRIVATE ocmb_io ocmb_design CLI11::CLI11)
# import: SDFormat and MJCF models (docs/import.md), its own
# library, built when Debian's libsdformat-dev and libmujoco-dev are installed
# (OCMB_IMPORT=AUTO; ON requires them, OFF leaves it out). MuJoCo by
# find_path/find_library: its CMake config wants OpenGL and libqhull's headers,
# which reading a model does not need.
set(OCMB_IMPORT AUTO CACHE STRING "Build the SDFormat/MJCF importer: AUTO (when its libraries are found), ON, OFF")
set_property(CACHE OCMB_IMPORT PROPERTY STRINGS AUTO ON OFF)
set(OCMB_IMPORT_BUILT OFF CACHE INTERNAL "the importer is built (scripts/setup --import checks it)")
if(NOT OCMB_IMPORT STREQUAL "OFF")
  find_package(sdformat12 QUIET)
  find_path(OCMB_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(OCMB_MUJOCO_LIBRARY NAMES mujoco)
  if(sdformat12_FOUND AND OCMB_MUJOCO_INCLUDE_DIR AND OCMB_MUJOCO_LIBRARY)
    add_library(ocmb_import STATIC src/import/import.cpp src/import/chains.cpp src/import/sdf_reader.cpp
                src/import/mjcf_reader.cpp)
    target_include_directories(ocmb_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                               PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/import ${OCMB_MUJOCO_INCLUDE_DIR})
    target_link_libraries(ocmb_import PUBLIC ocmb_io PRIVATE sdformat12::sdformat12 ${OCMB_MUJOCO_LIBRARY})
    target_compile_options(ocmb_import PRIVATE ${OCMB_WARNINGS} $<$<CONFIG:Release>:-O1>)  # off the hot path, as ocmb_io
    target_link_libraries(ocmb PRIVATE ocmb_import)
    target_compile_definitions(ocmb PRIVATE OCMB_HAVE_IMPORT)
    set(OCMB_IMPORT_BUILT ON CACHE INTERNAL "the importer is built (scripts/setup --import checks it)")
    message(STATUS "SDFormat/MJCF importer: built (libsdformat12, ${OCMB_MUJOCO_LIBRARY})")
  endif()
  if(NOT OCMB_IMPORT_BUILT AND OCMB_IMPORT STREQUAL "ON")
    message(FATAL_ERROR "OCMB_IMPORT=ON needs libsdformat-dev (12) and libmujoco-dev: run scripts/setup --import")
  elseif(NOT OCMB_IMPORT_BUILT)
    message(STATUS "SDFormat/MJCF importer: not built (scripts/setup --import installs libsdformat-dev and libmujoco-dev)")
  endif()
endif()
target_include_directories(ocmb PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/core)  # names.hpp (did you mean)
target_compile_options(ocmb PRIVATE ${OCMB_WARNINGS})
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(ocmb PRIVATE -O0)  # the command line only parses and dispatches
endif()
set_target_properties(ocmb PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)  # as ocmb_io
endif()  # OCMB_BUILD_CLI

# --- python: the module `ocmb` (python/, docs/python.md), when pybind11 is found ---
option(OCMB_PYTHON "Build the Python module ocmb when pybind11 (Debian pybind11-dev, python3-dev) is found" ON)
# The interpreter of the module and of the tests' scripts: by default Debian's, where
# python3-numpy, python3-scipy and python3-pytest live (-DPython_EXECUTABLE=… for another).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
if(OCMB_PYTHON AND NOT OCMB_SANITIZE)  # an instrumented module would need an instrumented Python
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    find_package(pybind11 2.6 CONFIG)
  endif()
  if(pybind11_FOUND)
    add_subdirectory(python)
  elseif(OCMB_BUILD_TESTS)
    message(FATAL_ERROR "the tests need the Python module: pybind11 or the Python headers are missing "
                        "(scripts/setup --tests installs pybind11-dev python3-dev), or configure with -DOCMB_PYTHON=OFF")
  else()
    message(STATUS "pybind11 or the Python headers not found: the Python module is not built "
                   "(apt-get install pybind11-dev python3-dev)")
  endif()
endif()

# --- install: core library + headers + exported config ------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ocmb_core ocmb_io EXPORT ocmbTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ocmb DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/ocmb/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ocmb)
if(OCMB_BUILD_CLI)
  install(TARGETS ocmb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
include(cmake/manual.cmake)  # the man page and shell completion, from the command line's definitions
install(EXPORT ocmbTargets NAMESPACE ocmb:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ocmb)
configure_package_config_file(cmake/ocmbConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ocmbConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ocmb)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ocmbConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ocmbConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ocmbConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ocmb)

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
