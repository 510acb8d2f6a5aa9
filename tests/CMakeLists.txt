find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Python 3 REQUIRED COMPONENTS Interpreter)  # the scripts below (Python_EXECUTABLE)
include(Catch)
# Every test below is one Catch2 test case run by name (catch_discover_tests,
# each with EXTRA_ARGS --warn NoTests): a name that CMake cuts (at a ';') then
# matches nothing and fails instead of passing without running.
# test_main.cpp, and the paths the tests need (tests/test_paths.hpp) in one
# generated file: no test source carries the tree's location, so ccache serves
# another clone's objects (CI in a fresh folder).
set(OCMB_TEST_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${OCMB_TEST_TMP})
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp CONTENT
"#include \"test_paths.hpp\"
namespace ocmb::test {
const char* const kSourceDir = \"${PROJECT_SOURCE_DIR}\";
const char* const kExe = \"$<TARGET_FILE:ocmb>\";
const char* const kTestTmp = \"${OCMB_TEST_TMP}\";
const char* const kPython = \"${Python_EXECUTABLE}\";
}  // namespace ocmb::test
")
add_library(ocmb_test_main OBJECT test_main.cpp ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp)
target_include_directories(ocmb_test_main PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ocmb_test_main PUBLIC Catch2::Catch2)

set(OCMB_CORE_TESTS linalg_test mechanism_test fault_test kinematics_test analysis_test hexapod_test grasp_test
    fast_test scan_test manipulability_test edge_test alloc_test small_qr_test statics_test capacity_test controller_test
    strut_basis_test reliability_test certify_bound_test capacity_route_test dense_large_test scale_test)
foreach(t ${OCMB_CORE_TESTS})
  add_executable(${t} ${t}.cpp $<TARGET_OBJECTS:ocmb_test_main>)
  target_link_libraries(${t} PRIVATE ocmb_core Catch2::Catch2)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  catch_discover_tests(${t} EXTRA_ARGS --warn NoTests)
endforeach()
foreach(t small_qr_test strut_basis_test)  # internal headers
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
endforeach()
# ocmb optimize's problem (src/design, not installed).
add_executable(design_test design_test.cpp $<TARGET_OBJECTS:ocmb_test_main>)
target_link_libraries(design_test PRIVATE ocmb_design Catch2::Catch2)
target_include_directories(design_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
catch_discover_tests(design_test EXTRA_ARGS --warn NoTests)
target_link_libraries(edge_test PRIVATE ocmb_io)  # ReportTree: no NaN/inf in a report
target_compile_options(edge_test PRIVATE ${OCMB_WARNINGS})

# Capacity against a real linear-programming solver (scipy's linprog, HiGHS) on
# seeded random mechanisms and fault sets: tests/capacity_lp_test.py.
add_executable(capacity_cases capacity_cases.cpp)
target_link_libraries(capacity_cases PRIVATE ocmb_core nlohmann_json::nlohmann_json)
target_include_directories(capacity_cases PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME capacity_matches_linear_programmes
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/capacity_lp_test.py $<TARGET_FILE:capacity_cases> 320 8)
# The rate-set picture of plot --capacity read back from the SVG against linprog
# from the analyze report's T and J̄ (the mirror platform, four fault sets).
add_test(NAME capacity_rate_picture_matches_linear_programmes
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/capacity_picture_lp.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR}
          ${OCMB_TEST_TMP})

# CLI tests: the real executable on the shipped files.
foreach(t cli_test invalid_input_test scan_cli_test report_cli_test optimize_cli_test edges_cli_test
        reliability_cli_test)
  add_executable(${t} ${t}.cpp $<TARGET_OBJECTS:ocmb_test_main>)
  target_link_libraries(${t} PRIVATE Catch2::Catch2 nlohmann_json::nlohmann_json)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(${t} ocmb)
  catch_discover_tests(${t} EXTRA_ARGS --warn NoTests)
endforeach()
target_link_libraries(report_cli_test PRIVATE Eigen3::Eigen)
target_link_libraries(optimize_cli_test PRIVATE Eigen3::Eigen)
target_link_libraries(edges_cli_test PRIVATE Eigen3::Eigen)

# The importer (docs/import.md), when it is built: its bad
# models, and the models of tests/data/import/ against the YAML mechanisms.
if(TARGET ocmb_import)
  add_executable(import_cli_test import_cli_test.cpp $<TARGET_OBJECTS:ocmb_test_main>)
  target_link_libraries(import_cli_test PRIVATE Catch2::Catch2 nlohmann_json::nlohmann_json)
  target_include_directories(import_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(import_cli_test ocmb)
  catch_discover_tests(import_cli_test EXTRA_ARGS --warn NoTests)
  add_test(NAME import_models_match_the_yaml_mechanisms
    COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/import_models.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR}
            ${OCMB_TEST_TMP}/import_models)
endif()

# Every sample output in README.md and the manual's pages (docs/*.md) is what the tool prints
# (tests/readme_samples.py; `tests/readme_samples.py build/ocmb . --update` rewrites them for review).
add_test(NAME readme_samples_are_current
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/readme_samples.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR})

# Ctrl-C during a scan: exit 130, the sets so far marked partial, merge refuses them (docs/scan.md).
add_test(NAME scan_interrupt_writes_partial_results
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/scan_interrupt.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR}
          ${OCMB_TEST_TMP}/scan_interrupt)

# ocmb reliability's open-psa export read by Debian's SCRAM: the same probability
# and importance (docs/reliability.md).
add_test(NAME reliability_matches_scram
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/reliability_scram.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR}
          ${OCMB_TEST_TMP}/reliability_scram)

# The public headers include only public headers, without cycles.
add_test(NAME public_headers_include_graph
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/include_graph.py ${PROJECT_SOURCE_DIR})
# The libraries alone configure without CLI11, NLopt, Catch2 or Google Benchmark.
add_test(NAME library_only_build_configures
  COMMAND ${PROJECT_SOURCE_DIR}/tests/library_only.sh ${PROJECT_SOURCE_DIR} ${OCMB_TEST_TMP}/library_only)
set_tests_properties(library_only_build_configures PROPERTIES PASS_REGULAR_EXPRESSION "library-only build configured")
# Every page of the manual (docs/PAGE.md "Heading") and README section a comment or message cites exists.
add_test(NAME readme_sections_cited_exist
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/readme_sections.py ${PROJECT_SOURCE_DIR})

# Every shipped mechanism file validates against the JSON Schema of the format.
add_test(NAME schema_validates_mechanisms
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/validate_schema.py
          ${PROJECT_SOURCE_DIR}/schema/ocmb-mechanism.schema.json ${PROJECT_SOURCE_DIR})

# docs/library.md: an outside project can find_package(ocmb), link ocmb::core and ocmb::io, load a file.
# Not in the sanitized build: the outside project is not instrumented, and
# mixing instrumented and plain Eigen code is not what this test is about.
if(NOT OCMB_SANITIZE)
  add_test(NAME install_find_package
    COMMAND ${PROJECT_SOURCE_DIR}/tests/install/run.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/install_check)
  set_tests_properties(install_find_package PROPERTIES PASS_REGULAR_EXPRESSION "dof 4 redundant 2 cycle dof 4")
endif()

# ocmb diff (the library and the command) and the golden reports' independent figures;
# the wrench-set slice of plot --capacity against the analysis' load utilization;
# certify_test: the certified boxes against the dense and fast paths at poses inside them.
foreach(t diff_test golden_test capacity_slice_test certify_test)
  add_executable(${t} ${t}.cpp $<TARGET_OBJECTS:ocmb_test_main>)
  target_link_libraries(${t} PRIVATE ocmb_io Catch2::Catch2)
  target_compile_options(${t} PRIVATE ${OCMB_WARNINGS})
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(${t} ocmb)
  catch_discover_tests(${t} EXTRA_ARGS --warn NoTests)
endforeach()

# Golden reports: one test per line of tests/golden/goldens.txt, each running the
# line's command and `ocmb diff` against tests/golden/NAME.json (tests/golden/check).
set(OCMB_GOLDENS ${PROJECT_SOURCE_DIR}/tests/golden/goldens.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${OCMB_GOLDENS})
file(STRINGS ${OCMB_GOLDENS} ocmb_golden_lines REGEX "^[A-Za-z0-9_]")
foreach(line ${ocmb_golden_lines})
  string(REGEX MATCH "^[^ \t]+" name "${line}")
  add_test(NAME golden.${name} COMMAND ${PROJECT_SOURCE_DIR}/tests/golden/check ${name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(golden.${name} PROPERTIES ENVIRONMENT "OCMB_EXE=$<TARGET_FILE:ocmb>")
endforeach()

# ocmb plot / track / --export-controller: the core math (track_test) and the
# commands (plot_test); every SVG they write is parsed and rendered by
# tests/svg_check.py (rsvg-convert), and so are the pictures committed in docs/images/.
# The progress line (src/cli/progress.cpp) and a scan on a terminal (script(1)).
add_executable(progress_test progress_test.cpp ${PROJECT_SOURCE_DIR}/src/cli/progress.cpp $<TARGET_OBJECTS:ocmb_test_main>)
target_link_libraries(progress_test PRIVATE Catch2::Catch2)
target_include_directories(progress_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src/cli ${PROJECT_SOURCE_DIR}/src/core)
target_compile_options(progress_test PRIVATE ${OCMB_WARNINGS})
add_dependencies(progress_test ocmb)
catch_discover_tests(progress_test EXTRA_ARGS --warn NoTests)
add_executable(track_test track_test.cpp ${PROJECT_SOURCE_DIR}/src/cli/track_args.cpp $<TARGET_OBJECTS:ocmb_test_main>)
target_link_libraries(track_test PRIVATE ocmb_io Catch2::Catch2)
target_include_directories(track_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src/cli ${PROJECT_SOURCE_DIR}/src/core)
target_compile_options(track_test PRIVATE ${OCMB_WARNINGS})
catch_discover_tests(track_test EXTRA_ARGS --warn NoTests)
# draw_test: `ocmb draw` against an independent projection of the files' points;
# map_test: `ocmb map` cells against `ocmb scan` at their poses and the strokes;
# certify_cli_test: `ocmb certify`'s report, witnesses re-checked by `ocmb analyze`, bad command lines.
foreach(t plot_test draw_test map_test certify_cli_test)
  add_executable(${t} ${t}.cpp $<TARGET_OBJECTS:ocmb_test_main>)
  target_link_libraries(${t} PRIVATE Catch2::Catch2 nlohmann_json::nlohmann_json)
  target_compile_options(${t} PRIVATE ${OCMB_WARNINGS})
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(${t} ocmb)
  catch_discover_tests(${t} EXTRA_ARGS --warn NoTests)
endforeach()
file(GLOB ocmb_doc_svgs ${PROJECT_SOURCE_DIR}/docs/images/*.svg)
if(ocmb_doc_svgs)
  add_test(NAME svg_docs_render COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/svg_check.py ${ocmb_doc_svgs})
endif()
add_test(NAME docs_pictures_current
  COMMAND ${PROJECT_SOURCE_DIR}/tests/docs_pictures_current.sh $<TARGET_FILE:ocmb> ${OCMB_TEST_TMP}/docs
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# ocmb report: one self-contained HTML page, rendered by headless Chromium
# (Debian chromium, installed by scripts/setup --tests) to a screenshot that is
# not blank and a DOM that holds the verdict.
add_test(NAME html_report_renders_in_chromium
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/html_report_check.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR}
          ${OCMB_TEST_TMP}/html_report)

# The scan chart's panels and title, from reports with and without the tolerated sets' worst ratio.
add_executable(scan_svg_test scan_svg_test.cpp $<TARGET_OBJECTS:ocmb_test_main>)
target_link_libraries(scan_svg_test PRIVATE ocmb_io Catch2::Catch2)
target_compile_options(scan_svg_test PRIVATE ${OCMB_WARNINGS})
target_include_directories(scan_svg_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
catch_discover_tests(scan_svg_test EXTRA_ARGS --warn NoTests)

# ocmb scan --plot writes an SVG that parses and renders.
add_test(NAME scan_plot_renders
  COMMAND sh -c "'$<TARGET_FILE:ocmb>' scan '${PROJECT_SOURCE_DIR}/mechanisms/uw_hexapod.yaml' --kinds stuck --only '*-actuator' --max-faults 5 --plot '${OCMB_TEST_TMP}/scan.svg' > /dev/null && ${Python_EXECUTABLE} '${PROJECT_SOURCE_DIR}/tests/svg_check.py' '${OCMB_TEST_TMP}/scan.svg'")

add_test(NAME reliability_plot_renders
  COMMAND sh -c "'$<TARGET_FILE:ocmb>' reliability '${PROJECT_SOURCE_DIR}/mechanisms/mirror_octopod.yaml' --plot '${OCMB_TEST_TMP}/reliability.svg' > /dev/null && ${Python_EXECUTABLE} '${PROJECT_SOURCE_DIR}/tests/svg_check.py' '${OCMB_TEST_TMP}/reliability.svg'")

# The Python module (python/): pytest over tests/python, one test per file, on
# the module in the build tree and the real executable; and scripts/python itself.
if(TARGET ocmb_python)
  file(GLOB ocmb_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  if(NOT ocmb_python_tests)
    message(FATAL_ERROR "no tests in tests/python")
  endif()
  foreach(file ${ocmb_python_tests})
    get_filename_component(name ${file} NAME_WE)
    # A run that collects no test exits 5: ctest counts it as failed.
    add_test(NAME python.${name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=$<TARGET_FILE_DIR:ocmb_python>;OCMB_EXE=$<TARGET_FILE:ocmb>;OCMB_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
  endforeach()
  add_test(NAME python.scripts_python_prints_dof
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/python -c
            "import ocmb; print(ocmb.analyze(ocmb.load('mechanisms/uw_hexapod.yaml'), faults=['strut4-top']).dof)"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.scripts_python_prints_dof PROPERTIES
    ENVIRONMENT "OCMB_BUILD_DIR=${PROJECT_BINARY_DIR}" PASS_REGULAR_EXPRESSION "^4\n$")
endif()

add_subdirectory(bench)
add_subdirectory(docs)
