# The mathematics, Eigen only, no file format: what a controller embeds. One-way
# rooms, bottom to top: numerics < model < kinematics < capacity < analysis <
# faults < workspace < control (tests/layout/include_graph.py). Internal headers
# are included by their path from src/ ("core/numerics/small_qr.hpp").
add_library(ocmb_core
  error.cpp
  numerics/linalg.cpp
  numerics/small_svd.cpp
  numerics/exact_sum.cpp
  model/mechanism.cpp
  model/hexapod.cpp
  model/fault.cpp
  kinematics/kinematics.cpp
  kinematics/constraint_jacobian.cpp
  kinematics/reciprocal_wrench.cpp
  kinematics/reciprocal_wrench_stack.cpp
  kinematics/reciprocal_wrench_chains.cpp
  kinematics/strut_basis.cpp
  kinematics/manipulability.cpp
  capacity/statics.cpp
  capacity/capacity.cpp
  capacity/gauge_lp.cpp
  capacity/capacity_slice.cpp
  analysis/task.cpp
  analysis/verdict.cpp
  analysis/set_evaluator.cpp
  analysis/analysis.cpp
  faults/scan.cpp
  faults/scan_merge.cpp
  faults/reliability.cpp
  workspace/workspace_map.cpp
  workspace/certify.cpp
  workspace/certify_bound.cpp
  control/controller.cpp
  control/track.cpp)
add_library(ocmb::core ALIAS ocmb_core)
set_target_properties(ocmb_core PROPERTIES EXPORT_NAME core OUTPUT_NAME ocmb_core)
# The small files, whose compile time is mostly Eigen's headers, in one batch (a
# unity build); the large ones, with the hot paths, alone.
set_source_files_properties(error.cpp numerics/exact_sum.cpp model/mechanism.cpp model/hexapod.cpp model/fault.cpp
  kinematics/kinematics.cpp kinematics/manipulability.cpp kinematics/strut_basis.cpp capacity/capacity_slice.cpp
  capacity/statics.cpp analysis/verdict.cpp analysis/task.cpp analysis/set_evaluator.cpp faults/scan.cpp
  faults/scan_merge.cpp workspace/workspace_map.cpp
  PROPERTIES UNITY_GROUP core_small)
set_target_properties(ocmb_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
# One analysis with its report's figures, and the tracking of a path, run once a
# command, not per fault set: -O1, as io (the first build's time, docs/installation.md).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set_source_files_properties(analysis/analysis.cpp control/track.cpp PROPERTIES COMPILE_OPTIONS -O1)
endif()
target_include_directories(ocmb_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>  # ocmb/version.hpp
  $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)  # internal headers by their path from src/
target_include_directories(ocmb_core SYSTEM PRIVATE ${OCMB_CLP_INCLUDE_DIR})
target_link_libraries(ocmb_core PUBLIC Eigen3::Eigen Threads::Threads
                      PRIVATE $<BUILD_INTERFACE:ocmb_common> ${OCMB_CLP_LIBRARY} ${OCMB_COINUTILS_LIBRARY}
                              ${OCMB_LAPACK_LIBRARY})
target_compile_options(ocmb_core PRIVATE ${OCMB_WARNINGS})
target_compile_features(ocmb_core PUBLIC cxx_std_17)
# ocmb/version.hpp (ocmb::kVersion), generated from the project's version into the build tree.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/ocmb/version.hpp @ONLY)
if(OCMB_SANITIZE)
  # A sanitized static library needs the sanitizer runtimes wherever it is linked (tests/install).
  target_link_options(ocmb_core INTERFACE -fsanitize=address,undefined)
endif()
